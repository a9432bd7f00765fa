#pragma once
// Checks that what a reader read for the keys a file left out is the default-constructed
// struct's (through the key table, so that a failure names the key).
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "io/key_table.hpp"

namespace clod::test {

template <class S>
void expect_table_defaults(const KeyTable<S>& table, const S& read,
                           const std::vector<std::string>& given, const std::string& where) {
  const S defaults{};
  for (const Key<S>& k : table) {
    if (!k.show || std::find(given.begin(), given.end(), k.name) != given.end()) continue;
    EXPECT_EQ(k.show(read), k.show(defaults)) << where << "." << k.name;
  }
}

}  // namespace clod::test
