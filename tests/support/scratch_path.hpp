#pragma once
// A path in the test scratch folder that no other test can be writing at the same time. ctest
// runs each test in its own process, two at a time, and testing::TempDir() is one folder for
// all of them: a fixed name there is a race (CI once read one test's MJCF half-written by
// another). The running test's suite and name and the process id keep names apart.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

namespace clod::test {

inline std::filesystem::path scratch_path(const std::string& name) {
  const testing::TestInfo* test = testing::UnitTest::GetInstance()->current_test_info();
  std::string owner = "clod_" + std::to_string(::getpid());
  if (test) owner += std::string("_") + test->test_suite_name() + "." + test->name();
  return std::filesystem::path(testing::TempDir()) / (owner + "_" + name);
}

}  // namespace clod::test
