// Error type of the design-of-experiments library.
//
// Every failure the library detects (bad input table, design that cannot
// estimate the requested model, invalid option) is reported with a
// clod::doe::Error whose message says what is wrong and what to do about it.
#pragma once

#include <stdexcept>
#include <string>

namespace clod::doe {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace clod::doe
