#pragma once
// The hole-forming comparison over devices and replicates: the table of comparison.md (mean ±
// sd where there are several replicates) and the study's orderings (Section 3.2: square > cone
// > bionic in force, particle speed, disturbance and ridge), each judged on the replicates'
// means and counted replicate by replicate. Plain functions of metrics.json objects.
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace clod {

/// One replicate: the "devices" object of its metrics.json (device name -> measure_pass()).
using ReplicateMetrics = nlohmann::json;

/// Mean and sample standard deviation of the values that are not NaN (NaN: an event that did
/// not happen); `count` of those, `sd` 0 for one value, `mean` NaN for none.
struct Spread {
  double mean = 0.0, sd = 0.0;
  int count = 0;
};
Spread spread(const std::vector<double>& values);

/// The Markdown table of the devices found in the first replicate (the study's three first):
/// each metric's value, or mean ± sd over the replicates, beside the study's value.
std::string comparison_table(const std::vector<ReplicateMetrics>& replicates);

/// The study's orderings, one entry per metric: {metric, unit, claim ("square > cone > bionic"),
/// pairs [[a, b], ...] that must hold (a's value above b's), devices {name: {mean, sd, count,
/// values}}, reproduced (every pair holds on the means), replicates_holding (in how many
/// replicates every pair holds), replicates, separated (every pair's means differ by more than
/// the sum of their sds)}. Empty when a device of the study is missing.
nlohmann::json study_orderings(const std::vector<ReplicateMetrics>& replicates);

/// The orderings as text lines, e.g. "max force: reproduced in 3 of 3 replicates (square
/// 10.2 ± 0.3 N > cone 3.5 ± 0.2 N > bionic 3.4 ± 0.1 N; not separated by their spread)".
std::vector<std::string> orderings_lines(const nlohmann::json& orderings);

}  // namespace clod
