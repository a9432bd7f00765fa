#pragma once
// Reads the key tables of a docs/*.md page (a table right after a line
// `<!-- keys: NAME -->`, with columns key, [unit,] default, ...) and compares them with the
// tables the readers read (KeyGroup): the same keys, units and defaults.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "io/key_table.hpp"

namespace clod::test {

struct DocRow {
  std::string unit;  ///< empty when the table has no unit column
  std::string default_text;
  int line = 0;
};

struct DocTable {
  int line = 0;                        ///< of the marker
  std::map<std::string, DocRow> rows;  ///< by key
};

inline std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

inline std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t") - a + 1);
}

/// As the docs write and the code writes: no backticks, ASCII minus, dash and powers.
inline std::string normalized(std::string s) {
  s = replace_all(s, "`", "");
  s = replace_all(s, "−", "-");
  s = replace_all(s, "–", "-");
  s = replace_all(s, "²", "^2");
  s = replace_all(s, "³", "^3");
  return trim(s);
}

// Cells of a table row; "\|" inside a cell is not a separator.
inline std::vector<std::string> cells(const std::string& row) {
  std::vector<std::string> out;
  std::string cell;
  for (std::size_t i = 1; i < row.size(); ++i) {
    if (row[i] == '\\' && i + 1 < row.size() && row[i + 1] == '|') {
      cell += '|';
      ++i;
    } else if (row[i] == '|') {
      out.push_back(trim(cell));
      cell.clear();
    } else {
      cell += row[i];
    }
  }
  return out;
}

// The keys a key cell names: "`min`, `max`" is two; "`seeder.lead_time`, `after_exit`" gives
// the second the first's section.
inline std::vector<std::string> cell_keys(const std::string& cell) {
  std::vector<std::string> names;
  std::stringstream parts(replace_all(cell, "`", ""));
  for (std::string part; std::getline(parts, part, ',');) {
    part = trim(part);
    if (part.empty()) continue;
    if (!names.empty() && part.find('.') == std::string::npos) {
      const std::string& first = names.front();
      const auto dot = first.rfind('.');
      if (dot != std::string::npos) part = first.substr(0, dot + 1) + part;
    }
    names.push_back(part);
  }
  return names;
}

inline std::map<std::string, DocTable> doc_key_tables(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << "cannot open " << path;
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  std::map<std::string, DocTable> tables;
  const std::string marker = "<!-- keys: ";
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].rfind(marker, 0) != 0) continue;
    const std::string name =
        trim(lines[i].substr(marker.size(), lines[i].find("-->") - marker.size()));
    EXPECT_FALSE(tables.count(name)) << path << ":" << i + 1 << ": table " << name << " twice";
    DocTable& t = tables[name];
    t.line = static_cast<int>(i + 1);
    if (i + 2 >= lines.size() || lines[i + 1].rfind("|", 0) != 0) {
      ADD_FAILURE() << path << ":" << i + 1 << ": no table after the marker";
      continue;
    }
    const std::vector<std::string> header = cells(lines[i + 1]);
    int unit = -1, fallback = -1;
    for (std::size_t c = 0; c < header.size(); ++c) {
      if (header[c] == "unit") unit = static_cast<int>(c);
      if (header[c] == "default") fallback = static_cast<int>(c);
    }
    EXPECT_EQ(header.empty() ? "" : header[0], "key") << path << ":" << i + 2;
    EXPECT_GE(fallback, 0) << path << ":" << i + 2 << ": no default column";
    for (std::size_t k = i + 3; k < lines.size() && lines[k].rfind("|", 0) == 0; ++k) {
      const std::vector<std::string> row = cells(lines[k]);
      if (fallback < 0 || row.size() <= static_cast<std::size_t>(fallback)) {
        ADD_FAILURE() << path << ":" << k + 1 << ": a row without a default";
        continue;
      }
      for (const std::string& key : cell_keys(row[0])) {
        DocRow r{unit >= 0 ? normalized(row[static_cast<std::size_t>(unit)]) : "",
                 normalized(row[static_cast<std::size_t>(fallback)]), static_cast<int>(k + 1)};
        EXPECT_FALSE(t.rows.count(key)) << path << ":" << k + 1 << ": " << key << " twice";
        t.rows[key] = r;
      }
    }
  }
  return tables;
}

// The numbers of "0.3", "[0, 0, -9.81]" or "0.30 m" ("0 = adaptive"), from the start; empty
// when the text does not start with a number or a list of numbers.
inline std::vector<double> leading_numbers(const std::string& text) {
  std::vector<double> out;
  const char* p = text.c_str();
  const bool list = *p == '[';
  if (list) ++p;
  while (true) {
    while (*p == ' ') ++p;
    char* end = nullptr;
    const double v = std::strtod(p, &end);
    if (end == p) return list ? std::vector<double>{} : out;
    out.push_back(v);
    p = end;
    while (*p == ' ') ++p;
    if (!list) return out;
    if (*p == ']') return out;
    if (*p != ',') return {};
    ++p;
  }
}

/// Whether the docs' default says the code's: the same number(s), or the same words (the docs
/// may go on: "0 (off)", "0 = adaptive").
inline bool same_default(const std::string& expected, const std::string& documented) {
  char* end = nullptr;
  std::strtod(expected.c_str(), &end);
  const bool number = !expected.empty() && *end == '\0';
  if (number || (expected.front() == '[' && !leading_numbers(expected).empty())) {
    const std::vector<double> want = leading_numbers(expected), got = leading_numbers(documented);
    if (want.size() != got.size()) return false;
    for (std::size_t i = 0; i < want.size(); ++i) {
      if (!(std::abs(want[i] - got[i]) <= 1e-9 * std::max(1.0, std::abs(want[i])))) return false;
    }
    return true;
  }
  if (documented.rfind(expected, 0) != 0) return false;
  const std::string rest = documented.substr(expected.size());
  return rest.empty() || rest[0] == ' ' || rest[0] == '(' || rest[0] == ';' || rest[0] == ',';
}

/// Every group's table is on the page with the group's keys, units and defaults, and every
/// table of the page is a group's.
inline void expect_docs_match(const std::string& path, const std::vector<KeyGroup>& groups,
                              bool all_tables_are_groups = true) {
  const std::map<std::string, DocTable> tables = doc_key_tables(path);
  for (const KeyGroup& g : groups) {
    const auto t = tables.find(g.name);
    if (t == tables.end()) {
      ADD_FAILURE() << path << ": no table <!-- keys: " << g.name << " -->";
      continue;
    }
    std::map<std::string, DocRow> rows = t->second.rows;
    for (const KeyDoc& k : g.keys) {
      const auto r = rows.find(k.key);
      if (r == rows.end()) {
        ADD_FAILURE() << path << ":" << t->second.line << ": table " << g.name << " lacks the key "
                      << k.key << " (default " << k.default_text << ")";
        continue;
      }
      const std::string where =
          path + ":" + std::to_string(r->second.line) + ": " + g.name + "." + k.key;
      EXPECT_TRUE(same_default(normalized(k.default_text), r->second.default_text))
          << where << ": the docs say " << r->second.default_text << ", the code "
          << k.default_text;
      if (!r->second.unit.empty()) {
        EXPECT_EQ(r->second.unit, normalized(k.unit)) << where << ": unit";
      }
      rows.erase(r);
    }
    for (const auto& [key, r] : rows) {
      ADD_FAILURE() << path << ":" << r.line << ": " << g.name << "." << key
                    << " is documented but no key the reader reads";
    }
  }
  if (!all_tables_are_groups) return;
  for (const auto& [name, t] : tables) {
    bool known = false;
    for (const KeyGroup& g : groups) known = known || g.name == name;
    EXPECT_TRUE(known) << path << ":" << t.line << ": no key table named " << name;
  }
}

}  // namespace clod::test
