#include "calibrate/plan.hpp"

#include <algorithm>

#include "calibrate/scene_keys.hpp"
#include "doe/box_behnken.hpp"
#include "doe/central_composite.hpp"
#include "doe/plackett_burman.hpp"
#include "io/atomic_file.hpp"
#include "io/json_text.hpp"

namespace clod::calibrate {

namespace {

// Seeds of the first attempts: stage offset + point number, so that replicated centre points
// differ (as the study's six centre runs do) while a rerun of the calibration repeats them.
constexpr std::uint64_t kStageSeedOffset[] = {0, 1000, 2000};

std::uint64_t point_seed(const CalibrationConfig& c, int stage, int number) {
  if (!c.vary_seeds) return c.base_seed;
  return c.base_seed + kStageSeedOffset[stage] + static_cast<std::uint64_t>(number);
}

PlannedPoint make_point(const CalibrationConfig& c, const std::string& stage, int stage_index,
                        int number, const std::vector<double>& values) {
  PlannedPoint p;
  p.stage = stage;
  p.number = number;
  p.overrides = c.set;
  p.overrides.insert(p.overrides.end(), c.scale_set.begin(), c.scale_set.end());
  for (std::size_t f = 0; f < c.factors.size(); ++f) {
    p.values.emplace_back(c.factors[f].name, values[f]);
    for (const std::string& key : c.factors[f].keys) {
      // Surface energies are full-scale values; a scaled test applies them x radius^2.
      const bool gamma = key.ends_with(".surface_energy");
      const double v = gamma ? values[f] * c.scale.surface_energy_factor() : values[f];
      p.overrides.push_back(key + "=" + format_value(v));
    }
  }
  p.seed = point_seed(c, stage_index, number);
  return p;
}

std::size_t factor_index(const CalibrationConfig& c, const std::string& name) {
  for (std::size_t f = 0; f < c.factors.size(); ++f) {
    if (c.factors[f].name == name) return f;
  }
  throw std::invalid_argument("unknown factor " + name);
}

std::vector<double> fixed_values(const CalibrationConfig& c) {
  std::vector<double> v;
  for (const Factor& f : c.factors) v.push_back(f.fixed);
  return v;
}

}  // namespace

StagePlan screening_plan(const CalibrationConfig& c) {
  StagePlan plan;
  plan.stage = "screening";
  const int k = static_cast<int>(c.factors.size());
  const int columns = c.screening.runs - 1;
  for (const Factor& f : c.factors) {
    plan.factors.push_back(f.name);
    plan.levels.push_back(doe::FactorLevels::from_low_high(f.name, f.low, f.high));
  }
  // Dummy columns continue the numbering when the factors are X1..Xk (the study's X8-X11
  // after X1-X7); otherwise they are D1, D2, ... (X6 as a dummy next to factors X2, X3, X5, X7
  // would read as the study's X6).
  std::vector<std::string> names = plan.factors;
  bool numbered = true;
  for (int f = 0; f < k; ++f) numbered = numbered && plan.factors[f] == "X" + std::to_string(f + 1);
  for (int d = 1; d <= columns - k; ++d) {
    std::string name = numbered ? "X" + std::to_string(k + d) : "D" + std::to_string(d);
    while (std::find(names.begin(), names.end(), name) != names.end()) name += "_dummy";
    plan.dummies.push_back(name);
    names.push_back(name);
  }
  plan.design = doe::plackett_burman(columns, c.screening.runs, names);
  for (int r = 0; r < plan.design.runs(); ++r) {
    std::vector<double> values;
    for (int f = 0; f < k; ++f) values.push_back(plan.levels[f].to_actual(plan.design.coded(r, f)));
    plan.points.push_back(make_point(c, plan.stage, 0, r + 1, values));
  }
  return plan;
}

double surface_extreme(const CalibrationConfig& c, int factors) {
  if (c.surface.design == "bbd" && factors >= 3) return 1.0;
  const int core = 1 << std::max(0, factors - c.surface.fraction);
  return doe::alpha_value(doe::parse_alpha(c.surface.alpha), core);
}

StagePlan surface_plan(const CalibrationConfig& c, const std::vector<std::string>& factors) {
  StagePlan plan;
  plan.stage = "rsm";
  plan.factors = factors;
  const int k = static_cast<int>(factors.size());
  const double extreme = surface_extreme(c, k);
  for (const std::string& name : factors) {
    const Factor& f = c.factors[factor_index(c, name)];
    // Table 6 of the study: the design's extreme levels (+-alpha) are the screening's low and
    // high, so no run leaves the range the screening validated.
    plan.levels.push_back(
        doe::FactorLevels::from_centre_step(name, f.mid(), (f.high - f.low) / (2.0 * extreme)));
  }
  if (c.surface.design == "bbd" && k >= 3) {
    plan.design = doe::box_behnken(k, c.surface.centre_points, factors);
  } else {
    if (c.surface.design == "bbd") {
      plan.note = "Box-Behnken designs need 3 factors or more; with " + std::to_string(k) +
                  " the response surface is a central composite design (alpha " + c.surface.alpha +
                  ")";
    }
    const int centre = c.surface.centre_points >= 0 ? c.surface.centre_points : 6;
    plan.design = doe::central_composite(k, doe::parse_alpha(c.surface.alpha), centre,
                                         std::min(c.surface.fraction, std::max(0, k - 1)), factors);
  }
  for (int r = 0; r < plan.design.runs(); ++r) {
    std::vector<double> values = fixed_values(c);
    for (int j = 0; j < k; ++j) {
      values[factor_index(c, factors[j])] = plan.levels[j].to_actual(plan.design.coded(r, j));
    }
    plan.points.push_back(make_point(c, plan.stage, 1, r + 1, values));
  }
  return plan;
}

PlannedPoint confirmation_point(const CalibrationConfig& c, const StagePlan& surface,
                                const Eigen::VectorXd& x) {
  std::vector<double> values = fixed_values(c);
  for (std::size_t j = 0; j < surface.factors.size(); ++j) {
    values[factor_index(c, surface.factors[j])] =
        surface.levels[j].to_actual(x[static_cast<Eigen::Index>(j)]);
  }
  return make_point(c, "confirmation", 2, 1, values);
}

namespace {

nlohmann::ordered_json factor_inputs(const CalibrationConfig& c) {
  nlohmann::ordered_json factors = nlohmann::ordered_json::array();
  for (const Factor& f : c.factors) {
    factors.push_back(
        {{"name", f.name}, {"keys", f.keys}, {"low", f.low}, {"high", f.high}, {"fixed", f.fixed}});
  }
  return factors;
}

}  // namespace

nlohmann::ordered_json screening_inputs(const CalibrationConfig& c) {
  return {{"scene_digest", "fnv1a64:" + fnv1a_digest(c.scene_text)},
          {"set", c.set},
          {"scale",
           {{"mass", c.scale.mass},
            {"radius", c.scale.radius},
            {"cohesion", c.scale.keep_bond_number ? "bond" : "none"}}},
          {"seeds", c.vary_seeds ? "vary" : "same"},
          {"factors", factor_inputs(c)},
          {"runs", c.screening.runs}};
}

nlohmann::ordered_json surface_inputs(const CalibrationConfig& c, const StagePlan& surface) {
  nlohmann::ordered_json levels = nlohmann::ordered_json::array();
  for (const doe::FactorLevels& l : surface.levels) {
    levels.push_back({{"name", l.name}, {"centre", l.centre}, {"step", l.step}});
  }
  return {{"factors", surface.factors},
          {"levels", levels},
          {"design", surface.design.kind},
          {"runs", surface.design.runs()},
          {"extreme", surface_extreme(c, static_cast<int>(surface.factors.size()))},
          {"fixed", factor_inputs(c)}};
}

std::vector<std::string> json_differences(const nlohmann::ordered_json& before,
                                          const nlohmann::ordered_json& now,
                                          const std::string& path) {
  std::vector<std::string> out;
  auto show = [](const nlohmann::ordered_json& j) {
    return j.is_null() ? std::string("(none)") : json_text(j);
  };
  if (before.is_object() && now.is_object()) {
    for (const auto& [key, value] : now.items()) {
      const std::string sub = path.empty() ? key : path + "." + key;
      const auto found = before.find(key);
      const auto diff =
          json_differences(found == before.end() ? nlohmann::ordered_json() : *found, value, sub);
      out.insert(out.end(), diff.begin(), diff.end());
    }
    for (const auto& [key, value] : before.items()) {
      if (!now.contains(key))
        out.push_back((path.empty() ? key : path + "." + key) + ": " + show(value) + " -> (none)");
    }
  } else if (before.is_array() && now.is_array() && before.size() == now.size()) {
    for (std::size_t i = 0; i < now.size(); ++i) {
      // Entries with a name (factors) are named in the path: factors.X2.high.
      const bool named = now[i].is_object() && now[i].contains("name") && before[i].is_object() &&
                         before[i].value("name", "") == now[i]["name"];
      const std::string sub = named ? path + "." + now[i]["name"].get<std::string>()
                                    : path + "[" + std::to_string(i) + "]";
      const auto diff = json_differences(before[i], now[i], sub);
      out.insert(out.end(), diff.begin(), diff.end());
    }
  } else if (before != now) {
    out.push_back(path + ": " + show(before) + " -> " + show(now));
  }
  return out;
}

}  // namespace clod::calibrate
