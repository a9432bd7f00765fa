#include "doe/text_table.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace clod::doe {
namespace {

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string md_cell(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

}  // namespace

std::string to_csv(const TextTable& table) {
  std::ostringstream s;
  auto line = [&](const std::vector<std::string>& r) {
    for (std::size_t i = 0; i < r.size(); ++i) s << (i ? "," : "") << csv_field(r[i]);
    s << '\n';
  };
  line(table.header);
  for (const auto& r : table.rows) line(r);
  return s.str();
}

std::string to_markdown(const TextTable& table) {
  std::ostringstream s;
  auto line = [&](const std::vector<std::string>& r) {
    s << '|';
    for (std::size_t i = 0; i < table.header.size(); ++i) {
      s << ' ' << (i < r.size() ? md_cell(r[i]) : std::string()) << " |";
    }
    s << '\n';
  };
  line(table.header);
  s << '|';
  for (std::size_t i = 0; i < table.header.size(); ++i) s << (i == 0 ? " --- |" : " ---: |");
  s << '\n';
  for (const auto& r : table.rows) line(r);
  return s.str();
}

std::string format_fixed(double v, int decimals) {
  if (!std::isfinite(v)) return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  // Avoid "-0.0000".
  bool all_zero = true;
  for (char c : s) all_zero = all_zero && (c == '-' || c == '0' || c == '.');
  if (all_zero && !s.empty() && s[0] == '-') s.erase(0, 1);
  return s;
}

std::string format_p(double p) {
  return p < 1e-4 ? "< 0.0001" : format_fixed(p, 4);
}

std::string format_data(double v) {
  if (v == 0.0) return "0";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return buf;
}

std::string format_general(double v, int digits) {
  if (v == 0.0) return "0";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

std::string significance_stars(double p) {
  if (p < 0.01) return "**";
  if (p < 0.05) return "*";
  return "";
}

}  // namespace clod::doe
