// The peak resident memory that run.json reports follows what the process really touched.
#include "app/process_memory.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <memory>

namespace clod {
namespace {

TEST(ProcessMemory, PeakGrowsByWhatIsTouched) {
  // Each test runs in its own process (gtest_discover_tests), so the peak so far is this
  // test's own.
  const std::uint64_t before = peak_resident_bytes();
  ASSERT_GT(before, 1u << 20);  // a running test binary holds more than 1 MB
  constexpr std::size_t kBytes = 96u << 20;
  auto block = std::make_unique<char[]>(kBytes);
  std::memset(block.get(), 1, kBytes);  // resident only once written
  const std::uint64_t after = peak_resident_bytes();
  EXPECT_GE(after, before + (kBytes * 9) / 10) << before << " -> " << after;
  EXPECT_LT(after, before + 2 * kBytes);
  EXPECT_EQ(block[kBytes - 1], 1);
}

}  // namespace
}  // namespace clod
