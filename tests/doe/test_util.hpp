// Helpers shared by the doe tests.
#pragma once

#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "doe/csv.hpp"

namespace clod::doe::test {

inline std::string data_path(const std::string& name) {
  return std::string(CLOD_DOE_TEST_DATA) + "/" + name;
}

inline CsvTable load_table(const std::string& name) {
  const std::string path = data_path(name);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open test data " + path);
  std::ostringstream s;
  s << in.rdbuf();
  return parse_csv(s.str(), path);
}

// True when `value` agrees with the number printed as `printed` to the
// printed precision: |value - printed| <= half a unit of the last printed
// decimal (ties accepted either way).
inline ::testing::AssertionResult matches_printed(double value, const std::string& printed) {
  const auto dot = printed.find('.');
  const int decimals = dot == std::string::npos ? 0 : static_cast<int>(printed.size() - dot - 1);
  const double p = std::stod(printed);
  const double half_unit = 0.5 * std::pow(10.0, -decimals);
  if (std::fabs(value - p) <= half_unit * (1.0 + 1e-9) + 1e-12) {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure() << "value " << std::setprecision(10) << value
                                       << " does not round to the printed " << printed;
}

}  // namespace clod::doe::test
