// Reading experiment tables from CSV text (the file itself is read by the
// caller; this is pure parsing).
//
// Format: a header row with the column names, then one row per run; fields
// separated by commas, optionally quoted with "..." ("" inside quotes is a
// quote); surrounding blanks are ignored, blank lines skipped, CRLF and a
// UTF-8 byte-order mark accepted. Numeric cells are plain decimal numbers;
// the Unicode minus sign U+2212 is read as '-'.
//
// Every error names the source (file name), the row or column and what to do.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace clod::doe {

struct CsvTable {
  std::string source;  // file name, used in error messages
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<int> lines;  // 1-based line number of each row in the text
};

CsvTable parse_csv(std::string_view text, const std::string& source);

// Index of the column `name`; `role` ("factor", "response", ...) is used in
// the error message when the column is missing.
std::size_t column_index(const CsvTable& table, const std::string& name, const std::string& role);

bool has_column(const CsvTable& table, const std::string& name);

// The column as numbers; throws naming row, line and column for a cell that
// is empty or not a number.
Eigen::VectorXd numeric_column(const CsvTable& table, const std::string& name,
                               const std::string& role);

// Several columns (runs x names.size()).
Eigen::MatrixXd numeric_columns(const CsvTable& table, const std::vector<std::string>& names,
                                const std::string& role);

// Splits "a,b,c" (blanks trimmed, empty items dropped).
std::vector<std::string> split_list(std::string_view text);

}  // namespace clod::doe
