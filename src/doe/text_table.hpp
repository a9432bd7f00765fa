// Plain text tables and their CSV and Markdown renderings, plus the number
// formats used in reports (Design-Expert style: 4 decimals, p < 0.0001).
#pragma once

#include <string>
#include <vector>

namespace clod::doe {

struct TextTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

// RFC 4180 CSV: fields containing a comma, quote or newline are quoted.
std::string to_csv(const TextTable& table);

// GitHub-flavoured Markdown pipe table ('|' in cells escaped).
std::string to_markdown(const TextTable& table);

// Fixed notation with `decimals` decimals ("-0.0000" printed as "0.0000").
std::string format_fixed(double v, int decimals = 4);

// p-values: "< 0.0001" below 1e-4, else 4 decimals.
std::string format_p(double p);

// Round-trip notation for data tables: up to 12 significant digits, no
// trailing zeros ("-1", "1.41421356237").
std::string format_data(double v);

// `digits` significant digits, no trailing zeros (actual factor levels).
std::string format_general(double v, int digits = 6);

// "**" for p < 0.01, "*" for p < 0.05, "" otherwise (the study's notation).
std::string significance_stars(double p);

}  // namespace clod::doe
