// docs/scene.md, docs/holeform.md and docs/calibration.md give every key with the default the
// reader takes from its struct (io/key_table.hpp): a default changed in one place only, a key
// added to a reader and not to the page, or a stale row fails here.
#include <gtest/gtest.h>

#include "holeform/experiment_keys.hpp"
#include "io/scene_key_tables.hpp"
#include "support/doc_key_tables.hpp"
#ifdef CLOD_HAVE_CALIBRATE
#include "calibrate/config_keys.hpp"
#endif

namespace clod {
namespace {

const std::string kDocs = std::string(CLOD_SOURCE_DIR) + "/docs/";

TEST(DocsKeys, SceneMdListsEveryKeyWithTheStructDefault) {
  test::expect_docs_match(kDocs + "scene.md", scene_key_groups());
}

TEST(DocsKeys, HoleformMdListsEveryKeyWithTheStructDefault) {
  test::expect_docs_match(kDocs + "holeform.md", experiment_key_groups());
}

#ifdef CLOD_HAVE_CALIBRATE
TEST(DocsKeys, CalibrationMdListsEveryKeyWithTheStructDefault) {
  test::expect_docs_match(kDocs + "calibration.md", calibrate::calibration_key_groups());
}
#endif

// The comparison itself: what it accepts and what it refuses.
TEST(DocsKeys, DefaultsCompareAsNumbersOrLeadingWords) {
  EXPECT_TRUE(test::same_default("0.3", "0.30 m"));
  EXPECT_TRUE(test::same_default("0", "0 = adaptive"));
  EXPECT_TRUE(test::same_default("[0, 0, -9.81]", test::normalized("[0, 0, −9.81]")));
  EXPECT_TRUE(test::same_default("edem", "edem"));
  EXPECT_TRUE(test::same_default("none", "none (below)"));
  EXPECT_FALSE(test::same_default("0.5", "0"));
  EXPECT_FALSE(test::same_default("0", "0.3"));
  EXPECT_FALSE(test::same_default("[0, 0, 1]", "[0, 1, 0]"));
  EXPECT_FALSE(test::same_default("true", "false"));
  EXPECT_FALSE(test::same_default("none", "nonempty"));
}

}  // namespace
}  // namespace clod
