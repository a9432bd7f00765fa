// The sensitivity verdicts (src/holeform/sensitivity) on made-up design points whose answer is
// known: an ordering that holds only at one level of a factor is decided by that factor, one
// that holds everywhere is robust; and the factor syntax KEY=LOW:HIGH.
#include "holeform/sensitivity.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace clod {
namespace {

using nlohmann::json;

/// One ordering "square > cone" at a point, with the two values.
json ordering(double square, double cone) {
  return json::array({{{"metric", "force"},
                       {"claim", "square > cone"},
                       {"pairs", json::array({json::array({"square", "cone"})})},
                       {"devices", {{"square", {{"mean", square}}}, {"cone", {{"mean", cone}}}}}}});
}

TEST(HoleformSensitivity, TheFactorThatFlipsAnOrderingDecidesIt) {
  const std::vector<SensitivityFactor> factors = {{"seeder.forward_speed", 0.6, 1.1},
                                                  {"seeder.slip", 0.0, 0.1}};
  // A 2^2 design: the ordering holds at low speed and fails at high speed, whatever the slip.
  const std::vector<std::vector<double>> coded = {{-1, -1}, {1, -1}, {-1, 1}, {1, 1}};
  const std::vector<json> points = {ordering(10, 8), ordering(6, 8), ordering(10, 9),
                                    ordering(7, 8)};
  const json v = sensitivity_verdicts(factors, coded, points);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0]["holds"].get<int>(), 2);
  EXPECT_EQ(v[0]["points"].get<int>(), 4);
  EXPECT_EQ(v[0]["decided_by"], "seeder.forward_speed");
  // Margins (a - b) / max(|a|, |b|): 0.2, -0.25, 0.1, -0.125.
  EXPECT_DOUBLE_EQ(v[0]["margins"][1].get<double>(), -0.25);
  const json& speed = v[0]["factors"][0];
  EXPECT_DOUBLE_EQ(speed["effect_on_margin"].get<double>(), (-0.25 - 0.125) / 2 - (0.2 + 0.1) / 2);
  EXPECT_EQ(speed["holds_at_low"].get<int>(), 2);
  EXPECT_EQ(speed["holds_at_high"].get<int>(), 0);
  EXPECT_NE(v[0]["verdict"].get<std::string>().find(
                "holds at 2 of 4 points; decided most by seeder.forward_speed (holds at 0.6 in 2 "
                "of 2, at 1.1 in 0 of 2)"),
            std::string::npos)
      << v[0]["verdict"];
  // Everywhere, nowhere, and a failed point left out.
  const json all = sensitivity_verdicts(
      factors, coded, {ordering(2, 1), ordering(2, 1), json(nullptr), ordering(3, 1)});
  EXPECT_EQ(all[0]["points"].get<int>(), 3);
  EXPECT_NE(all[0]["verdict"].get<std::string>().find("holds at all 3 points"), std::string::npos);
  EXPECT_FALSE(all[0].contains("decided_by"));
  const json none = sensitivity_verdicts(
      factors, coded, {ordering(1, 2), ordering(1, 2), ordering(1, 2), ordering(1, 2)});
  EXPECT_NE(none[0]["verdict"].get<std::string>().find("fails at all 4 points"), std::string::npos);
}

TEST(HoleformSensitivity, FactorsAreKeyLowHigh) {
  const SensitivityFactor f = parse_sensitivity_factor("seeder.slip=0:0.1");
  EXPECT_EQ(f.key, "seeder.slip");
  EXPECT_EQ(f.low, 0.0);
  EXPECT_EQ(f.high, 0.1);
  EXPECT_THROW(parse_sensitivity_factor("seeder.slip"), std::invalid_argument);
  EXPECT_THROW(parse_sensitivity_factor("seeder.slip=0.1:0"), std::invalid_argument);
  EXPECT_THROW(parse_sensitivity_factor("seeder.slip=a:1"), std::invalid_argument);
  EXPECT_THROW(parse_sensitivity_factor("seeder.slip=0:1x"), std::invalid_argument);
  EXPECT_EQ(point_overrides({f, {"seeder.tip_radius", 0.2, 0.3}}, {1, -1}),
            (std::vector<std::string>{"seeder.slip=0.1", "seeder.tip_radius=0.2"}));
  EXPECT_EQ(default_sensitivity_factors().size(), 5u);
}

}  // namespace
}  // namespace clod
