#include "holeform/comparison.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

namespace clod {

namespace {

using nlohmann::json;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string fixed(double v, int digits) {
  char b[32];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

/// A number of metrics.json at a JSON pointer; NaN where it is null or missing (an event that
/// did not happen).
double number(const json& m, const std::string& pointer) {
  const json::json_pointer at(pointer);
  if (!m.contains(at)) return kNaN;
  const json& node = m.at(at);
  return node.is_number() ? node.get<double>() : kNaN;
}

struct Metric {
  std::string name;
  std::string unit;                   ///< as the table and the orderings print it
  std::vector<std::string> pointers;  ///< into a device's metrics; the value is their sum
  double scale;                       ///< from metrics.json's SI to `unit`
  const char* study_key;              ///< in the device's "study" object, or nullptr
  int digits;

  double value(const json& m) const {
    double sum = 0.0;
    for (const std::string& p : pointers) sum += number(m, p);
    return scale * sum;
  }
};

const std::vector<Metric>& table_metrics() {
  static const std::vector<Metric> metrics = {
      {"max resultant force on the device", "N", {"/force/device/max"}, 1.0, "max_force", 2},
      {"time of max force", "s", {"/force/device/time"}, 1.0, nullptr, 3},
      {"jaw opens at", "s", {"/jaw/opens"}, 1.0, nullptr, 3},
      {"jaw closes at", "s", {"/jaw/closes"}, 1.0, nullptr, 3},
      {"soil opening torque on the shut jaw, max",
       "N m",
       {"/jaw/soil_torque/max_while_shut"},
       1.0,
       nullptr,
       4},
      {"jaw pre-tension", "N m", {"/jaw/pretension"}, 1.0, nullptr, 4},
      {"max jaw angle", "deg", {"/jaw/max_angle_deg"}, 1.0, nullptr, 1},
      {"max particle speed at jaw opening",
       "m/s",
       {"/velocity/at_jaw_open/max_speed"},
       1.0,
       "max_speed_at_jaw_open",
       3},
      {"max particle speed as the punch leaves",
       "m/s",
       {"/velocity/at_exit/max_speed"},
       1.0,
       "max_speed_at_exit",
       3},
      {"max speed above the surface (on the tool, in flight) as the punch leaves",
       "m/s",
       {"/velocity/at_exit/above_surface/max_speed"},
       1.0,
       nullptr,
       3},
      {"displaced particles", "", {"/disturbance/displaced"}, 1.0, nullptr, 0},
      {"disturbed area, top view", "mm^2", {"/disturbance/top_view/area"}, 1e6, nullptr, 0},
      {"disturbed area, side view", "mm^2", {"/disturbance/side_view/area"}, 1e6, nullptr, 0},
      {"upper + middle particles in the lower layer",
       "",
       {"/layer_mixing/upper_into_lower", "/layer_mixing/middle_into_lower"},
       1.0,
       nullptr,
       0},
      {"hole length", "mm", {"/surface/hole/length"}, 1e3, nullptr, 1},
      {"hole width", "mm", {"/surface/hole/width"}, 1e3, nullptr, 1},
      {"hole depth", "mm", {"/surface/hole/depth"}, 1e3, nullptr, 1},
      {"ridge height behind the hole", "mm", {"/surface/ridge/height"}, 1e3, nullptr, 1},
      {"ridge length", "mm", {"/surface/ridge/length"}, 1e3, nullptr, 1},
  };
  return metrics;
}

const Metric& table_metric(const std::string& name) {
  for (const Metric& m : table_metrics())
    if (m.name == name) return m;
  throw std::logic_error("no comparison metric " + name);
}

/// One of the study's orderings (Section 3.2) and the metric it is about.
struct Ordering {
  std::string metric;  ///< a table_metrics() name
  std::string claim;
  std::vector<std::pair<std::string, std::string>> pairs;  ///< first above second
  std::string source;                                      ///< where the study says it
};

const std::vector<Ordering>& orderings() {
  using P = std::pair<std::string, std::string>;
  const std::vector<P> chain = {P{"square", "cone"}, P{"cone", "bionic"}};
  static const std::vector<Ordering> list = {
      {"max resultant force on the device", "square > cone > bionic", chain,
       "Fig. 16: 9.50 > 7.96 > 7.51 N"},
      {"max particle speed at jaw opening", "square > cone > bionic", chain,
       "Fig. 14: 0.386 > 0.301 > 0.298 m/s"},
      {"max particle speed as the punch leaves", "square > cone > bionic", chain,
       "Fig. 15: 0.402 > 0.349 > 0.306 m/s"},
      {"disturbed area, top view", "square > cone > bionic", chain,
       "Fig. 12: the bionic's disturbance range is the smallest, the cone's smaller than the "
       "square's"},
      {"disturbed area, side view", "square > cone > bionic", chain, "Fig. 13"},
      {"upper + middle particles in the lower layer",
       "square > cone, square > bionic",
       {P{"square", "cone"}, P{"square", "bionic"}},
       "Figs. 12-13: the square brings upper and middle soil into the lower layer, the others "
       "fewer"},
      {"ridge height behind the hole", "square > cone > bionic", chain,
       "Fig. 15: the square's ridge is larger than the cone's, the bionic hardly forms one"},
  };
  return list;
}

std::vector<std::string> table_devices(const json& by_device) {
  // The study's order first (square, cone, bionic), then any other.
  std::vector<std::string> devices;
  for (const char* d : {"square", "cone", "bionic"}) {
    if (by_device.contains(d)) devices.push_back(d);
  }
  for (auto it = by_device.begin(); it != by_device.end(); ++it) {
    if (std::find(devices.begin(), devices.end(), it.key()) == devices.end())
      devices.push_back(it.key());
  }
  return devices;
}

/// The metric's value for the device in every replicate that measured the device.
std::vector<double> values_of(const Metric& metric, const std::vector<ReplicateMetrics>& reps,
                              const std::string& device) {
  std::vector<double> v;
  for (const ReplicateMetrics& r : reps) {
    if (r.contains(device)) v.push_back(metric.value(r[device]));
  }
  return v;
}

/// "10.20", "10.20 ± 0.31", "0.405 ± 0.004 (2 of 3)" or "never".
std::string cell(const std::vector<double>& values, int digits) {
  const Spread s = spread(values);
  if (s.count == 0) return "never";
  std::string text = fixed(s.mean, digits);
  if (values.size() > 1) text += " ± " + fixed(s.sd, digits);
  if (static_cast<std::size_t>(s.count) < values.size()) {
    text += " (" + std::to_string(s.count) + " of " + std::to_string(values.size()) + ")";
  }
  return text;
}

}  // namespace

Spread spread(const std::vector<double>& values) {
  Spread s;
  double sum = 0.0;
  for (const double v : values) {
    if (std::isnan(v)) continue;
    sum += v;
    ++s.count;
  }
  if (s.count == 0) {
    s.mean = kNaN;
    return s;
  }
  s.mean = sum / s.count;
  if (s.count > 1) {
    double ss = 0.0;
    for (const double v : values)
      if (!std::isnan(v)) ss += (v - s.mean) * (v - s.mean);
    s.sd = std::sqrt(ss / (s.count - 1));
  }
  return s;
}

std::string comparison_table(const std::vector<ReplicateMetrics>& replicates) {
  if (replicates.empty()) return {};
  const std::vector<std::string> devices = table_devices(replicates.front());
  std::string t = "| metric |";
  for (const auto& d : devices) t += " " + d + " | study " + d + " |";
  t += "\n|---|";
  for (std::size_t k = 0; k < devices.size(); ++k) t += "---:|---:|";
  t += "\n";
  for (const Metric& metric : table_metrics()) {
    t += "| " + metric.name + (metric.unit.empty() ? "" : " (" + metric.unit + ")") + " |";
    for (const auto& d : devices) {
      const std::vector<double> values = values_of(metric, replicates, d);
      t += " " + cell(values, metric.digits) + " |";
      // The study's value for the device it stands for (metrics' "study"; 0 where none).
      const json& first = replicates.front()[d];
      const double s = metric.study_key != nullptr && first.contains("study")
                           ? first["study"].value(metric.study_key, 0.0)
                           : 0.0;
      const Spread v = spread(values);
      t += s > 0.0 && v.count > 0
               ? " " + fixed(s, metric.digits) + " (x" + fixed(v.mean / s, 2) + ") |"
           : s > 0.0 ? " " + fixed(s, metric.digits) + " |"
                     : " - |";
    }
    t += "\n";
  }
  if (replicates.size() > 1) {
    t += "\nmean ± sd over " + std::to_string(replicates.size()) +
         " replicates (beds of different seeds); \"(k of N)\": the event happened in k.\n";
  }
  return t;
}

json study_orderings(const std::vector<ReplicateMetrics>& replicates) {
  json list = json::array();
  if (replicates.empty()) return list;
  for (const char* d : {"square", "cone", "bionic"}) {
    for (const ReplicateMetrics& r : replicates)
      if (!r.contains(d)) return list;
  }
  for (const Ordering& o : orderings()) {
    const Metric& metric = table_metric(o.metric);
    json entry = {{"metric", o.metric},
                  {"unit", metric.unit},
                  {"claim", o.claim},
                  {"study", o.source},
                  {"pairs", json::array()},
                  {"devices", json::object()},
                  {"replicates", replicates.size()}};
    for (const auto& [a, b] : o.pairs) entry["pairs"].push_back({a, b});
    std::map<std::string, Spread> spreads;
    for (const char* d : {"square", "cone", "bionic"}) {
      const std::vector<double> values = values_of(metric, replicates, d);
      const Spread s = spread(values);
      spreads[d] = s;
      json v = json::array();
      for (const double x : values) v.push_back(std::isnan(x) ? json() : json(x));
      entry["devices"][d] = {{"mean", s.count > 0 ? json(s.mean) : json()},
                             {"sd", s.sd},
                             {"count", s.count},
                             {"values", v}};
    }
    bool on_means = true, separated = true;
    for (const auto& [a, b] : o.pairs) {
      const Spread &sa = spreads[a], &sb = spreads[b];
      const bool holds = sa.count > 0 && sb.count > 0 && sa.mean > sb.mean;
      on_means = on_means && holds;
      separated = separated && holds && sa.mean - sb.mean > sa.sd + sb.sd;
    }
    int holding = 0;
    for (const ReplicateMetrics& r : replicates) {
      bool all = true;
      for (const auto& [a, b] : o.pairs) {
        const double va = metric.value(r[a]), vb = metric.value(r[b]);
        all = all && !std::isnan(va) && !std::isnan(vb) && va > vb;
      }
      holding += all ? 1 : 0;
    }
    entry["reproduced"] = on_means;
    entry["replicates_holding"] = holding;
    entry["separated"] = replicates.size() > 1 && separated;
    list.push_back(entry);
  }
  return list;
}

std::vector<std::string> orderings_lines(const json& list) {
  std::vector<std::string> lines;
  for (const json& o : list) {
    const int n = o["replicates"].get<int>();
    const Metric& metric = table_metric(o["metric"].get<std::string>());
    std::string values;
    for (const char* d : {"square", "cone", "bionic"}) {
      const json& s = o["devices"][d];
      if (!values.empty()) values += ", ";
      values += std::string(d) + " ";
      if (s["mean"].is_null()) {
        values += "never";
        continue;
      }
      values += fixed(s["mean"].get<double>(), metric.digits);
      if (n > 1) values += " ± " + fixed(s["sd"].get<double>(), metric.digits);
      if (!metric.unit.empty()) values += " " + metric.unit;
    }
    std::string line =
        o["metric"].get<std::string>() + " (study: " + o["claim"].get<std::string>() + "): ";
    line += o["reproduced"].get<bool>() ? "reproduced" : "NOT reproduced";
    if (n > 1) {
      line += ", holds in " + std::to_string(o["replicates_holding"].get<int>()) + " of " +
              std::to_string(n) + " replicates";
      if (o["reproduced"].get<bool>()) {
        line += o["separated"].get<bool>() ? ", means apart by more than their sds"
                                           : ", means within their sds";
      }
    } else {
      line += " (one replicate: the scatter is not measured)";
    }
    lines.push_back(line + " [" + values + "]");
  }
  return lines;
}

}  // namespace clod
