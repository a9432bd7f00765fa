// The fuzz targets' corpora (fuzz/corpus/<target>/: the seeds, and every input that once found
// a fault) replayed through the targets (fuzz/harness.hpp), in the normal suite and with
// whatever compiler built it: a reader that crashes on one of them, or throws anything but an
// InputError, fails here without clang or libFuzzer.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "harness.hpp"

namespace clod {
namespace fuzz {

// Names the target in GoogleTest's output (and ctest's test names), not its bytes.
void PrintTo(const Target& target, std::ostream* out) {
  *out << target.name;
}

}  // namespace fuzz

namespace {

namespace fs = std::filesystem;

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class CorpusReplay : public ::testing::TestWithParam<fuzz::Target> {};

TEST_P(CorpusReplay, EveryInputIsReadOrRefusedAsBadInput) {
  const fs::path dir = fs::path(CLOD_SOURCE_DIR) / "fuzz" / "corpus" / GetParam().name;
  ASSERT_TRUE(fs::is_directory(dir)) << dir;
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.is_regular_file()) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  ASSERT_FALSE(files.empty()) << dir << " holds no seed";
  for (const fs::path& file : files) {
    const std::string bytes = read_bytes(file);
    EXPECT_NO_THROW(GetParam().run(bytes)) << file;
  }
}

INSTANTIATE_TEST_SUITE_P(Fuzz, CorpusReplay,
                         ::testing::ValuesIn(fuzz::targets().begin(), fuzz::targets().end()),
                         [](const auto& p) { return std::string(p.param.name); });

}  // namespace
}  // namespace clod
