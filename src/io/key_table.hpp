#pragma once
// A table per struct of the keys a YAML mapping may have: each key's name, the member it sets,
// its unit, its check and a one-line doc. A reader reads a mapping through its table, so a key
// left out keeps the member's value of a default-constructed struct: every default is written
// once, in the struct. The same table gives allow_only its keys and the documentation test the
// defaults that docs/*.md must state (describe).
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "io/yaml_reader.hpp"
#include "math/vec3.hpp"

namespace clod {

enum class KeyCheck { kAny, kPositive, kNonNegative };

/// One key as the documentation lists it.
struct KeyDoc {
  std::string key;           ///< as the docs write it: "end_time", or "scale.mass" with a prefix
  std::string unit;          ///< "-" for a pure number, a flag or a word
  std::string default_text;  ///< "0.2", "[0, 0, -9.81]", "edem", "required", "none", ...
  std::string doc;           ///< one line
};

template <class S>
struct Key {
  const char* name = "";
  const char* unit = "-";
  const char* doc = "";
  /// Reads the key, which the mapping has, into the struct. Empty: the section's reader reads
  /// it itself (a nested mapping, a choice between keys, a value checked against others).
  std::function<void(const YamlReader&, S&)> read;
  /// The member's value as the docs write it. Empty: `fixed_default` says it.
  std::function<std::string(const S&)> show;
  /// The default where there is no plain member value: "required", "none", "the name", ...
  std::string fixed_default;
};

template <class S>
using KeyTable = std::vector<Key<S>>;

namespace keys {

inline const std::string kRequired = "required";
/// The default of a key that is a mapping of keys with defaults of their own (the docs list
/// those, not the mapping: without_sections).
inline const std::string kSection = "the defaults of its keys";

/// The shortest text that reads back as `v` ("0.2", "1e-05"); "∞" from 1e300 up (never).
std::string format_number(double v);
std::string format_vec3(const Vec3& v);  ///< "[0, 0, -9.81]"
/// The number at `key` with its check, in the reader's own words ("must be positive, got -1").
double read_number(const YamlReader& r, const char* key, KeyCheck check);

template <class S>
Key<S> number(const char* name, double S::*m, const char* unit, KeyCheck check, const char* doc) {
  return {name,
          unit,
          doc,
          [=](const YamlReader& r, S& s) { s.*m = read_number(r, name, check); },
          [=](const S& s) { return format_number(s.*m); },
          ""};
}

/// An angle the file gives in degrees and the struct holds in radians (v pi / 180, the scene
/// reader's rounding of old).
template <class S>
Key<S> degrees(const char* name, double S::*m, KeyCheck check, const char* doc) {
  constexpr double kPi = 3.14159265358979323846;
  return {name,
          "deg",
          doc,
          [=](const YamlReader& r, S& s) { s.*m = read_number(r, name, check) * kPi / 180.0; },
          [=](const S& s) { return format_number(s.*m * 180.0 / kPi); },
          ""};
}

/// A number the struct holds as `factor` x the file's (an angle in degrees held in radians).
template <class S>
Key<S> scaled(const char* name, double S::*m, double factor, const char* unit, KeyCheck check,
              const char* doc) {
  return {name,
          unit,
          doc,
          [=](const YamlReader& r, S& s) { s.*m = read_number(r, name, check) * factor; },
          [=](const S& s) { return format_number(s.*m / factor); },
          ""};
}

/// A number that may stay unset (its default derives from elsewhere: `fixed`).
template <class S>
Key<S> optional_number(const char* name, std::optional<double> S::*m, const char* unit,
                       KeyCheck check, const std::string& fixed, const char* doc) {
  return {name, unit, doc, [=](const YamlReader& r, S& s) { s.*m = read_number(r, name, check); },
          {},   fixed};
}

/// A whole number in [min, max] (a bound keeps a typing mistake from allocating without end).
template <class S, class I>
Key<S> whole(const char* name, I S::*m, long long min, long long max, const char* unit,
             const char* doc) {
  return {name,
          unit,
          doc,
          [=](const YamlReader& r, S& s) {
            s.*m = static_cast<I>(r.integer(name, static_cast<long long>(s.*m), min, max));
          },
          [=](const S& s) { return std::to_string(s.*m); },
          ""};
}

/// A random generator's seed: a whole number, not negative.
template <class S>
Key<S> seed(const char* name, std::uint64_t S::*m, const char* doc) {
  return {name,
          "-",
          doc,
          [=](const YamlReader& r, S& s) {
            const long long v = r.integer(name, 0);
            if (v < 0) r.fail(name, "must not be negative");
            s.*m = static_cast<std::uint64_t>(v);
          },
          [=](const S& s) { return std::to_string(s.*m); },
          ""};
}

template <class S>
Key<S> flag(const char* name, bool S::*m, const char* doc) {
  return {name,
          "-",
          doc,
          [=](const YamlReader& r, S& s) { s.*m = r.boolean(name, s.*m); },
          [=](const S& s) { return std::string(s.*m ? "true" : "false"); },
          ""};
}

template <class S>
Key<S> text(const char* name, std::string S::*m, const char* doc) {
  return {name,
          "-",
          doc,
          [=](const YamlReader& r, S& s) { s.*m = r.text(name); },
          [=](const S& s) { return s.*m; },
          ""};
}

template <class S>
Key<S> vector(const char* name, Vec3 S::*m, const char* unit, const char* doc) {
  return {name,
          unit,
          doc,
          [=](const YamlReader& r, S& s) { s.*m = r.vec3(name); },
          [=](const S& s) { return format_vec3(s.*m); },
          ""};
}

/// "unknown WHAT 'word'; use HINT", or without a WHAT "'word': use HINT".
std::string unknown_word(const std::string& what, const std::string& word, const std::string& hint);

/// A word from a list (the first word of a value is how the docs name it; later ones are
/// aliases). An unknown word fails with unknown_word().
template <class S, class E>
Key<S> choice(const char* name, E S::*m, std::vector<std::pair<std::string, E>> words,
              const std::string& what, const std::string& hint, const char* doc) {
  return {name,
          "-",
          doc,
          [=](const YamlReader& r, S& s) {
            const std::string word = r.text(name);
            for (const auto& [w, value] : words) {
              if (w == word) {
                s.*m = value;
                return;
              }
            }
            r.fail(name, unknown_word(what, word, hint));
          },
          [=](const S& s) {
            for (const auto& [w, value] : words)
              if (value == s.*m) return w;
            return std::string("?");
          },
          ""};
}

/// The same for a member that may stay unset (its default derives from others: `fixed`).
template <class S, class E>
Key<S> choice(const char* name, std::optional<E> S::*m,
              std::vector<std::pair<std::string, E>> words, const std::string& what,
              const std::string& hint, const std::string& fixed, const char* doc) {
  return {name,
          "-",
          doc,
          [=](const YamlReader& r, S& s) {
            const std::string word = r.text(name);
            for (const auto& [w, value] : words) {
              if (w == word) {
                s.*m = value;
                return;
              }
            }
            r.fail(name, unknown_word(what, word, hint));
          },
          {},
          fixed};
}

/// The key must be given; the member's value is only what code that builds the struct itself
/// starts from.
template <class S>
Key<S> required(Key<S> k) {
  k.show = {};
  k.fixed_default = kRequired;
  return k;
}

/// Read through the table, but its default is not the member's plain value (it depends on the
/// kind of entry, or on other keys): `fixed` says it.
template <class S>
Key<S> derived(Key<S> k, const std::string& fixed) {
  k.show = {};
  k.fixed_default = fixed;
  return k;
}

/// Read by the section's own code; `fixed` is its default as the docs write it.
template <class S>
Key<S> by_hand(const char* name, const char* unit, const std::string& fixed, const char* doc) {
  return {name, unit, doc, {}, {}, fixed};
}

}  // namespace keys

template <class S>
std::vector<std::string> key_names(const KeyTable<S>& table) {
  std::vector<std::string> names;
  for (const Key<S>& k : table) names.emplace_back(k.name);
  return names;
}

/// Reads every key of the table that the mapping has into `s` (the others keep their values)
/// and fails on a missing required one. Keys read by hand are the caller's.
template <class S>
void read_keys(const YamlReader& r, const KeyTable<S>& table, S& s) {
  for (const Key<S>& k : table) {
    if (!k.read) continue;
    if (r.has(k.name)) {
      k.read(r, s);
    } else if (k.fixed_default == keys::kRequired) {
      r.child(k.name);  // throws: "required key is missing"
    }
  }
}

/// The table as the docs list it, defaults from a default-constructed S; keys as prefix + name.
template <class S>
std::vector<KeyDoc> describe(const KeyTable<S>& table, const std::string& prefix = "") {
  const S defaults{};
  std::vector<KeyDoc> out;
  for (const Key<S>& k : table) {
    out.push_back({prefix + k.name, k.unit, k.show ? k.show(defaults) : k.fixed_default, k.doc});
  }
  return out;
}

/// The rows without the mappings whose own keys the docs list instead.
inline std::vector<KeyDoc> without_sections(std::vector<KeyDoc> rows) {
  std::erase_if(rows, [](const KeyDoc& k) { return k.default_text == keys::kSection; });
  return rows;
}

/// A docs table's keys (<!-- keys: NAME --> in docs/*.md) from one or more struct tables.
struct KeyGroup {
  std::string name;
  std::vector<KeyDoc> keys;
};

}  // namespace clod
