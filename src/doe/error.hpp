// Error type of the design-of-experiments library.
//
// Every failure the library detects (bad input table, design that cannot
// estimate the requested model, invalid option) is reported with a
// clod::doe::Error whose message says what is wrong and what to do about it.
#pragma once

#include <stdexcept>
#include <string>

#include "core/error.hpp"

namespace clod::doe {

/// An InputError (exit 2): the table, the design or an option is wrong.
class Error : public InputError {
 public:
  explicit Error(const std::string& what) : InputError(what) {}
};

}  // namespace clod::doe
