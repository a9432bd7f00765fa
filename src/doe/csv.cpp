#include "doe/csv.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <set>
#include <sstream>

#include "doe/error.hpp"

namespace clod::doe {
namespace {

std::string trim(std::string_view s) {
  std::size_t b = 0;
  std::size_t e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return std::string(s.substr(b, e - b));
}

std::string column_list(const CsvTable& t) {
  std::string out;
  for (std::size_t i = 0; i < t.header.size(); ++i) out += (i ? ", " : "") + t.header[i];
  return out;
}

// Splits one record starting at text[pos]; advances pos past the line end.
// Quoted fields may contain commas and newlines.
std::vector<std::string> read_record(std::string_view text, std::size_t& pos, int& line,
                                     const std::string& source) {
  std::vector<std::string> fields;
  std::string field;
  bool quoted_field = false;
  const int start_line = line;
  while (pos < text.size()) {
    const char c = text[pos];
    if (c == '"' && trim(field).empty() && !quoted_field) {
      // Quoted field.
      field.clear();
      quoted_field = true;
      ++pos;
      bool closed = false;
      while (pos < text.size()) {
        const char q = text[pos++];
        if (q == '"') {
          if (pos < text.size() && text[pos] == '"') {
            field += '"';
            ++pos;
          } else {
            closed = true;
            break;
          }
        } else {
          if (q == '\n') ++line;
          field += q;
        }
      }
      if (!closed) {
        throw Error(source + ": line " + std::to_string(start_line) +
                    ": a quoted field is not closed; add the closing '\"'");
      }
      continue;
    }
    if (c == ',') {
      fields.push_back(quoted_field ? field : trim(field));
      field.clear();
      quoted_field = false;
      ++pos;
      continue;
    }
    if (c == '\r' || c == '\n') {
      if (c == '\r' && pos + 1 < text.size() && text[pos + 1] == '\n') ++pos;
      ++pos;
      ++line;
      fields.push_back(quoted_field ? field : trim(field));
      return fields;
    }
    if (quoted_field) {
      if (!std::isspace(static_cast<unsigned char>(c))) {
        throw Error(source + ": line " + std::to_string(start_line) +
                    ": text after a closing quote; quote the whole field");
      }
    } else {
      field += c;
    }
    ++pos;
  }
  ++line;
  fields.push_back(quoted_field ? field : trim(field));
  return fields;
}

bool blank_record(const std::vector<std::string>& r) {
  for (const auto& f : r) {
    if (!f.empty()) return false;
  }
  return true;
}

// Replaces the UTF-8 minus sign (E2 88 92) by '-'.
std::string normalise_minus(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (i + 2 < s.size() && static_cast<unsigned char>(s[i]) == 0xE2 &&
        static_cast<unsigned char>(s[i + 1]) == 0x88 &&
        static_cast<unsigned char>(s[i + 2]) == 0x92) {
      out += '-';
      i += 2;
    } else {
      out += s[i];
    }
  }
  return out;
}

}  // namespace

CsvTable parse_csv(std::string_view text, const std::string& source) {
  CsvTable t;
  t.source = source;
  if (text.size() >= 3 && text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  std::size_t pos = 0;
  int line = 1;
  bool have_header = false;
  while (pos < text.size()) {
    const int record_line = line;
    auto record = read_record(text, pos, line, source);
    if (blank_record(record)) continue;
    if (!have_header) {
      std::set<std::string> seen;
      for (std::size_t i = 0; i < record.size(); ++i) {
        if (record[i].empty()) {
          throw Error(source + ": line " + std::to_string(record_line) + ": column " +
                      std::to_string(i + 1) + " of the header row has no name; name every column");
        }
        if (!seen.insert(record[i]).second) {
          throw Error(source + ": the header row names column '" + record[i] +
                      "' twice; give each column a distinct name");
        }
      }
      t.header = std::move(record);
      have_header = true;
      continue;
    }
    if (record.size() != t.header.size()) {
      std::ostringstream msg;
      msg << source << ": line " << record_line << " has " << record.size() << " fields but the "
          << "header has " << t.header.size() << " columns; every row needs one value per column";
      throw Error(msg.str());
    }
    t.rows.push_back(std::move(record));
    t.lines.push_back(record_line);
  }
  if (!have_header) {
    throw Error(source + ": the file is empty; expected a header row with the column names " +
                "followed by one row per run");
  }
  if (t.rows.empty()) {
    throw Error(source + ": the table has a header but no data rows; add one row per run");
  }
  return t;
}

bool has_column(const CsvTable& table, const std::string& name) {
  for (const auto& h : table.header) {
    if (h == name) return true;
  }
  return false;
}

std::size_t column_index(const CsvTable& table, const std::string& name, const std::string& role) {
  for (std::size_t i = 0; i < table.header.size(); ++i) {
    if (table.header[i] == name) return i;
  }
  throw Error(table.source + ": no " + role + " column '" + name + "' (the columns are: " +
              column_list(table) + "); check the name against the header row");
}

Eigen::VectorXd numeric_column(const CsvTable& table, const std::string& name,
                               const std::string& role) {
  const std::size_t c = column_index(table, name, role);
  Eigen::VectorXd v(static_cast<Eigen::Index>(table.rows.size()));
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const std::string cell = normalise_minus(table.rows[r][c]);
    std::ostringstream where;
    where << table.source << ": row " << r + 1 << " (line " << table.lines[r] << "), column '"
          << name << "': ";
    if (cell.empty()) {
      throw Error(where.str() + "the cell is empty; fill in the " + role + " value of that run");
    }
    double value = 0.0;
    const char* first = cell.data();
    const char* last = cell.data() + cell.size();
    if (*first == '+') ++first;
    auto [ptr, ec] = std::from_chars(first, last, value);
    if (ec != std::errc() || ptr != last || !std::isfinite(value)) {
      throw Error(where.str() + "'" + table.rows[r][c] + "' is not a number; write the " + role +
                  " value as a plain decimal number" +
                  (role == "factor" ? " (the factor's coded level)" : ""));
    }
    v[static_cast<Eigen::Index>(r)] = value;
  }
  return v;
}

Eigen::MatrixXd numeric_columns(const CsvTable& table, const std::vector<std::string>& names,
                                const std::string& role) {
  Eigen::MatrixXd m(static_cast<Eigen::Index>(table.rows.size()),
                    static_cast<Eigen::Index>(names.size()));
  for (std::size_t j = 0; j < names.size(); ++j) {
    m.col(static_cast<Eigen::Index>(j)) = numeric_column(table, names[j], role);
  }
  return m;
}

std::vector<std::string> split_list(std::string_view text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= text.size(); ++i) {
    if (i == text.size() || text[i] == ',') {
      std::string item = trim(text.substr(start, i - start));
      if (!item.empty()) out.push_back(std::move(item));
      start = i + 1;
    }
  }
  return out;
}

}  // namespace clod::doe
