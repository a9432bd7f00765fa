#include "io/yaml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

#include "io/scene_error.hpp"

namespace clod {

void throw_yaml_error(const YAML::Exception& e, const std::string& file) {
  std::string what = "this entry has the wrong form";
  if (dynamic_cast<const YAML::ParserException*>(&e)) {
    // The parser's own texts ("end of map flow not found") do describe the mistake.
    throw InputError(file, e.mark.line >= 0 ? e.mark.line + 1 : 0, "",
                     "YAML syntax error: " + e.msg);
  }
  if (e.msg.find("conversion") != std::string::npos) {
    what = "a list or mapping where a single value belongs (or the reverse)";
  } else if (e.msg.find("operator[]") != std::string::npos) {
    what = "a single value where a mapping (key: value) belongs";
  }
  throw InputError(file, e.mark.line >= 0 ? e.mark.line + 1 : 0, "",
                   what + "; compare it with the documented form (docs/scene.md)");
}

YamlReader::YamlReader(YAML::Node node, std::string path, const std::string& file)
    : node_(std::move(node)), path_(std::move(path)), file_(file) {}

int YamlReader::line() const {
  const YAML::Mark mark = node_.Mark();
  return mark.line >= 0 ? mark.line + 1 : 0;
}

std::string YamlReader::key_path(const char* key) const {
  return path_.empty() ? std::string(key) : path_ + "." + key;
}

std::string YamlReader::unique_key(const YAML::Node& key, std::vector<std::string>& seen) const {
  std::string text = key_text(key);
  // yaml-cpp keeps both entries of a repeated key and reads the first: the second, which a
  // reader expects to win, would be ignored without a word.
  if (std::find(seen.begin(), seen.end(), text) != seen.end()) {
    const YAML::Mark at = key.Mark();
    throw InputError(file_, at.line >= 0 ? at.line + 1 : line(), key_path(text.c_str()),
                     "key given twice; keep one of the two entries");
  }
  seen.push_back(text);
  return text;
}

std::string YamlReader::key_text(const YAML::Node& key) const {
  if (!key.IsScalar()) {
    const YAML::Mark mark = key.Mark();
    throw InputError(file_, mark.line >= 0 ? mark.line + 1 : line(), path_,
                     "a key must be a plain name, not a list or mapping");
  }
  return key.Scalar();
}

void YamlReader::fail(const std::string& message) const {
  throw InputError(file_, line(), path_, message);
}

void YamlReader::fail(const char* key, const std::string& message) const {
  int where = line();
  if (node_.IsMap() && node_[key].IsDefined()) {
    const YAML::Mark mark = node_[key].Mark();
    if (mark.line >= 0) where = mark.line + 1;
  }
  throw InputError(file_, where, key_path(key), message);
}

void YamlReader::expect_map() const {
  if (!node_.IsMap()) fail("expected a mapping of keys to values");
}

void YamlReader::expect_sequence() const {
  if (!node_.IsSequence()) fail("expected a list (YAML sequence)");
}

void YamlReader::allow_only(std::initializer_list<const char*> allowed) const {
  allow_only(std::vector<std::string>(allowed.begin(), allowed.end()));
}

void YamlReader::allow_only(const std::vector<std::string>& allowed) const {
  expect_map();
  std::vector<std::string> seen;
  for (const auto& entry : node_) {
    const std::string key = unique_key(entry.first, seen);
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    std::string message = "unknown key";
    const std::string suggestion = closest_word(key, allowed);
    if (!suggestion.empty()) {
      message += "; did you mean '" + suggestion + "'?";
    } else {
      message += "; allowed here:";
      for (const std::string& a : allowed) message += " " + a;
    }
    const YAML::Mark mark = entry.first.Mark();
    throw InputError(file_, mark.line >= 0 ? mark.line + 1 : line(), key_path(key.c_str()),
                     message);
  }
}

YamlReader YamlReader::child(const char* key) const {
  expect_map();
  if (!has(key)) fail(key, "required key is missing");
  return YamlReader(node_[key], key_path(key), file_);
}

YamlReader YamlReader::at(std::size_t index) const {
  if (!node_.IsSequence() || index >= node_.size()) {
    fail("expected a list with at least " + std::to_string(index + 1) + " entries");
  }
  return YamlReader(node_[index], path_ + "[" + std::to_string(index) + "]", file_);
}

std::vector<std::pair<std::string, YamlReader>> YamlReader::entries() const {
  expect_map();
  std::vector<std::pair<std::string, YamlReader>> out;
  std::vector<std::string> seen;
  for (const auto& entry : node_) {
    std::string key = unique_key(entry.first, seen);
    YamlReader value(entry.second, key_path(key.c_str()), file_);
    out.emplace_back(std::move(key), std::move(value));
  }
  return out;
}

std::string YamlReader::as_text() const {
  if (!node_.IsScalar()) fail("expected a single value, not a list or mapping");
  return node_.Scalar();
}

double YamlReader::as_number() const {
  if (!node_.IsScalar()) fail("expected a number");
  double value;
  if (!YAML::convert<double>::decode(node_, value) || !std::isfinite(value)) {
    fail("expected a finite number, got '" + node_.Scalar() + "'");
  }
  return value;
}

double YamlReader::number(const char* key) const {
  return child(key).as_number();
}

double YamlReader::number(const char* key, double fallback) const {
  return has(key) ? number(key) : fallback;
}

double YamlReader::positive(const char* key) const {
  const double v = number(key);
  if (!(v > 0.0)) fail(key, "must be positive, got " + node_[key].Scalar());
  return v;
}

double YamlReader::positive(const char* key, double fallback) const {
  return has(key) ? positive(key) : fallback;
}

double YamlReader::non_negative(const char* key, double fallback) const {
  if (!has(key)) return fallback;
  const double v = number(key);
  if (v < 0.0) fail(key, "must not be negative, got " + node_[key].Scalar());
  return v;
}

long long YamlReader::integer(const char* key, long long fallback) const {
  if (!has(key)) return fallback;
  const YamlReader c = child(key);
  long long value;
  if (!c.node_.IsScalar() || !YAML::convert<long long>::decode(c.node_, value)) {
    c.fail("expected a whole number");
  }
  return value;
}

long long YamlReader::integer(const char* key, long long fallback, long long min,
                              long long max) const {
  const long long value = integer(key, fallback);
  if (value < min || value > max) {
    child(key).fail("must be between " + std::to_string(min) + " and " + std::to_string(max) +
                    ", got " + std::to_string(value));
  }
  return value;
}

bool YamlReader::boolean(const char* key, bool fallback) const {
  if (!has(key)) return fallback;
  const YamlReader c = child(key);
  bool value;
  if (!c.node_.IsScalar() || !YAML::convert<bool>::decode(c.node_, value)) {
    c.fail("expected true or false");
  }
  return value;
}

std::string YamlReader::text(const char* key) const {
  const YamlReader c = child(key);
  if (!c.node_.IsScalar()) c.fail("expected a single value");
  return c.node_.Scalar();
}

std::string YamlReader::text(const char* key, const std::string& fallback) const {
  return has(key) ? text(key) : fallback;
}

Vec3 YamlReader::vec3(const char* key) const {
  const YamlReader c = child(key);
  if (!c.node_.IsSequence() || c.node_.size() != 3) c.fail("expected three numbers [x, y, z]");
  return {c.at(0).as_number(), c.at(1).as_number(), c.at(2).as_number()};
}

Vec3 YamlReader::vec3(const char* key, const Vec3& fallback) const {
  return has(key) ? vec3(key) : fallback;
}

}  // namespace clod
