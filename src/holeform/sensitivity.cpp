#include "holeform/sensitivity.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace clod {

namespace {

using nlohmann::json;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string format(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

/// The ordering's margin at one point: the smallest (a - b) / max(|a|, |b|) over its pairs, so
/// that it is positive exactly where every pair holds; NaN where a value is missing.
double margin(const json& ordering) {
  double m = INFINITY;
  for (const json& pair : ordering["pairs"]) {
    const json& a = ordering["devices"][pair[0].get<std::string>()]["mean"];
    const json& b = ordering["devices"][pair[1].get<std::string>()]["mean"];
    if (!a.is_number() || !b.is_number()) return kNaN;
    const double va = a.get<double>(), vb = b.get<double>();
    const double scale = std::max({std::fabs(va), std::fabs(vb), 1e-300});
    m = std::min(m, (va - vb) / scale);
  }
  return m;
}

}  // namespace

std::vector<SensitivityFactor> default_sensitivity_factors() {
  return {{"seeder.insertion_depth", 0.030, 0.050},
          {"seeder.tip_radius", 0.20, 0.30},
          {"seeder.forward_speed", 0.6, 1.1},
          {"seeder.slip", 0.0, 0.1},
          {"seeder.jaw.pretension", 0.004, 0.010}};
}

SensitivityFactor parse_sensitivity_factor(const std::string& text) {
  const auto eq = text.find('=');
  const auto colon = text.find(':', eq == std::string::npos ? 0 : eq);
  if (eq == std::string::npos || eq == 0 || colon == std::string::npos) {
    throw std::invalid_argument("'" + text + "': give a factor as KEY=LOW:HIGH, e.g. " +
                                "seeder.forward_speed=0.6:1.1");
  }
  SensitivityFactor f;
  f.key = text.substr(0, eq);
  try {
    std::size_t used_low = 0, used_high = 0;
    const std::string low = text.substr(eq + 1, colon - eq - 1), high = text.substr(colon + 1);
    f.low = std::stod(low, &used_low);
    f.high = std::stod(high, &used_high);
    if (used_low != low.size() || used_high != high.size()) throw std::invalid_argument("");
  } catch (const std::exception&) {
    throw std::invalid_argument("'" + text + "': LOW and HIGH must be numbers (KEY=LOW:HIGH)");
  }
  if (!(f.low < f.high)) {
    throw std::invalid_argument("'" + text + "': LOW must be below HIGH (KEY=LOW:HIGH)");
  }
  return f;
}

std::vector<std::string> point_overrides(const std::vector<SensitivityFactor>& factors,
                                         const std::vector<double>& coded) {
  std::vector<std::string> sets;
  for (std::size_t j = 0; j < factors.size(); ++j) {
    const double value = coded[j] > 0.0 ? factors[j].high : factors[j].low;
    sets.push_back(factors[j].key + "=" + format(value));
  }
  return sets;
}

json sensitivity_verdicts(const std::vector<SensitivityFactor>& factors,
                          const std::vector<std::vector<double>>& coded,
                          const std::vector<json>& orderings_by_point) {
  json verdicts = json::array();
  // The orderings of the first point that has them give the list.
  const json* first = nullptr;
  for (const json& o : orderings_by_point) {
    if (o.is_array() && !o.empty()) {
      first = &o;
      break;
    }
  }
  if (first == nullptr) return verdicts;
  for (std::size_t k = 0; k < first->size(); ++k) {
    const std::string metric = (*first)[k]["metric"];
    std::vector<double> margins(orderings_by_point.size(), kNaN);
    int holds = 0, points = 0;
    for (std::size_t p = 0; p < orderings_by_point.size(); ++p) {
      const json& o = orderings_by_point[p];
      if (!o.is_array() || o.size() <= k) continue;
      margins[p] = margin(o[k]);
      if (std::isnan(margins[p])) continue;
      ++points;
      holds += margins[p] > 0.0 ? 1 : 0;
    }
    json entry = {{"metric", metric}, {"claim", (*first)[k]["claim"]}, {"holds", holds},
                  {"points", points}, {"margins", json::array()},      {"factors", json::array()}};
    for (const double m : margins) entry["margins"].push_back(std::isnan(m) ? json() : json(m));
    double largest = -1.0;
    std::string decided_by;
    for (std::size_t j = 0; j < factors.size(); ++j) {
      double sum[2] = {0, 0};
      int count[2] = {0, 0}, held[2] = {0, 0};
      for (std::size_t p = 0; p < margins.size(); ++p) {
        if (std::isnan(margins[p])) continue;
        const int level = coded[p][j] > 0.0 ? 1 : 0;
        sum[level] += margins[p];
        ++count[level];
        held[level] += margins[p] > 0.0 ? 1 : 0;
      }
      const double effect =
          count[0] > 0 && count[1] > 0 ? sum[1] / count[1] - sum[0] / count[0] : kNaN;
      entry["factors"].push_back({{"key", factors[j].key},
                                  {"low", factors[j].low},
                                  {"high", factors[j].high},
                                  {"effect_on_margin", std::isnan(effect) ? json() : json(effect)},
                                  {"holds_at_low", held[0]},
                                  {"points_at_low", count[0]},
                                  {"holds_at_high", held[1]},
                                  {"points_at_high", count[1]}});
      if (!std::isnan(effect) && std::fabs(effect) > largest) {
        largest = std::fabs(effect);
        decided_by = factors[j].key;
      }
    }
    std::string verdict;
    if (points == 0) {
      verdict = "not measured";
    } else if (holds == points) {
      verdict = "holds at all " + std::to_string(points) + " points: robust to the unknowns";
    } else if (holds == 0) {
      verdict = "fails at all " + std::to_string(points) + " points, whatever the unknowns";
    } else {
      entry["decided_by"] = decided_by;
      const json* f = nullptr;
      for (const json& x : entry["factors"])
        if (x["key"] == decided_by) f = &x;
      verdict = "holds at " + std::to_string(holds) + " of " + std::to_string(points) +
                " points; decided most by " + decided_by + " (holds at " +
                format((*f)["low"].get<double>()) + " in " +
                std::to_string((*f)["holds_at_low"].get<int>()) + " of " +
                std::to_string((*f)["points_at_low"].get<int>()) + ", at " +
                format((*f)["high"].get<double>()) + " in " +
                std::to_string((*f)["holds_at_high"].get<int>()) + " of " +
                std::to_string((*f)["points_at_high"].get<int>()) + ")";
    }
    entry["verdict"] = verdict;
    verdicts.push_back(entry);
  }
  return verdicts;
}

}  // namespace clod
