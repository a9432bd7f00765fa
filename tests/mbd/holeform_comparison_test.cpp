// The comparison over replicates (src/holeform/comparison): mean and sample sd, events that
// happened in only some replicates, and the study's orderings judged on the means and counted
// replicate by replicate, on metrics made up so that every number is known.
#include "holeform/comparison.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace clod {
namespace {

using nlohmann::json;

/// A device's metrics with the fields the comparison reads.
json device(double force, double speed, json opens) {
  return {
      {"force", {{"device", {{"max", force}, {"time", 0.44}}}}},
      {"jaw", {{"opens", opens}, {"closes", nullptr}, {"max_angle_deg", 0.0}}},
      {"velocity", {{"at_jaw_open", {{"max_speed", speed}}}, {"at_exit", {{"max_speed", speed}}}}},
      {"disturbance",
       {{"displaced", 100}, {"top_view", {{"area", 1e-3}}}, {"side_view", {{"area", 1e-3}}}}},
      {"layer_mixing", {{"upper_into_lower", 1}, {"middle_into_lower", 2}}},
      {"surface",
       {{"hole", {{"length", 0.05}, {"width", 0.04}, {"depth", 0.03}}},
        {"ridge", {{"height", 0.01}, {"length", 0.09}}}}},
      {"study", {{"max_force", 9.5}}}};
}

TEST(HoleformComparison, SpreadIsTheSampleMeanAndSdOfWhatHappened) {
  const Spread s = spread({1.0, 3.0, std::nan("")});
  EXPECT_EQ(s.count, 2);
  EXPECT_DOUBLE_EQ(s.mean, 2.0);
  EXPECT_DOUBLE_EQ(s.sd, std::sqrt(2.0));  // n - 1 in the denominator
  EXPECT_EQ(spread({5.0}).sd, 0.0);
  EXPECT_TRUE(std::isnan(spread({std::nan("")}).mean));
}

TEST(HoleformComparison, TableGivesMeanAndSdAndHowOftenAnEventHappened) {
  const json r1 = {{"square", device(9.0, 0.4, 0.41)}};
  const json r2 = {{"square", device(11.0, 0.4, nullptr)}};
  const std::string t = comparison_table({r1, r2});
  EXPECT_NE(t.find("| max resultant force on the device (N) | 10.00 ± 1.41 | 9.50 (x1.05) |"),
            std::string::npos)
      << t;
  EXPECT_NE(t.find("| jaw opens at (s) | 0.410 ± 0.000 (1 of 2) |"), std::string::npos) << t;
  EXPECT_NE(t.find("| jaw closes at (s) | never |"), std::string::npos) << t;
  EXPECT_NE(t.find("mean ± sd over 2 replicates"), std::string::npos) << t;
  // One replicate: plain values, no ±.
  const std::string one = comparison_table({r1});
  EXPECT_NE(one.find("| max resultant force on the device (N) | 9.00 | 9.50 (x0.95) |"),
            std::string::npos)
      << one;
  EXPECT_EQ(one.find("±"), std::string::npos);
}

TEST(HoleformComparison, OrderingsOnTheMeansAndReplicateByReplicate) {
  // Force: square > cone > bionic in replicate 1 only; the means keep the order (12 > 8 > 7.5)
  // but cone and bionic are within their sds. Speed: bionic fastest in both, never reproduced.
  const json r1 = {{"square", device(12.0, 0.2, 0.4)},
                   {"cone", device(9.0, 0.3, 0.4)},
                   {"bionic", device(6.0, 0.5, 0.4)}};
  const json r2 = {{"square", device(12.0, 0.2, 0.4)},
                   {"cone", device(7.0, 0.3, 0.4)},
                   {"bionic", device(9.0, 0.5, 0.4)}};
  const json o = study_orderings({r1, r2});
  ASSERT_EQ(o.size(), 7u);
  const json& force = o[0];
  EXPECT_EQ(force["metric"], "max resultant force on the device");
  EXPECT_TRUE(force["reproduced"].get<bool>());
  EXPECT_EQ(force["replicates_holding"].get<int>(), 1);
  EXPECT_FALSE(force["separated"].get<bool>());
  EXPECT_DOUBLE_EQ(force["devices"]["cone"]["mean"].get<double>(), 8.0);
  EXPECT_DOUBLE_EQ(force["devices"]["bionic"]["sd"].get<double>(), std::sqrt(4.5));
  const json& speed = o[1];
  EXPECT_FALSE(speed["reproduced"].get<bool>());
  EXPECT_EQ(speed["replicates_holding"].get<int>(), 0);
  // Layer mixing asks only square above each of the others: equal values fail it.
  EXPECT_EQ(o[5]["claim"], "square > cone, square > bionic");
  EXPECT_FALSE(o[5]["reproduced"].get<bool>());
  const std::vector<std::string> lines = orderings_lines(o);
  ASSERT_EQ(lines.size(), 7u);
  EXPECT_NE(lines[0].find("reproduced, holds in 1 of 2 replicates, means within their sds"),
            std::string::npos)
      << lines[0];
  EXPECT_NE(lines[1].find("NOT reproduced"), std::string::npos) << lines[1];
  // Without all three of the study's devices there is nothing to judge.
  EXPECT_TRUE(study_orderings({{{"square", device(1, 1, 0.4)}}}).empty());
}

}  // namespace
}  // namespace clod
