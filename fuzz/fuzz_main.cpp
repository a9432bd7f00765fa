// libFuzzer's entry point for one target, chosen at compile time (CLOD_FUZZ_TARGET, its name
// in targets()): fuzz/CMakeLists.txt builds one executable per target from this file.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "harness.hpp"

namespace {

void (*target())(std::string_view) {
  for (const clod::fuzz::Target& t : clod::fuzz::targets()) {
    if (std::string_view(t.name) == CLOD_FUZZ_TARGET) return t.run;
  }
  std::fprintf(stderr, "no fuzz target named %s\n", CLOD_FUZZ_TARGET);
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static void (*const run)(std::string_view) = target();
  run(std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
