#include "calibrate/report.hpp"

#include <cmath>
#include <sstream>

#include "calibrate/scene_keys.hpp"
#include "doe/equation.hpp"
#include "doe/json_report.hpp"
#include "doe/report.hpp"
#include "doe/text_table.hpp"
#include "io/atomic_file.hpp"
#include "version.hpp"

using json = nlohmann::ordered_json;

namespace clod::calibrate {

namespace {

using doe::format_fixed;
using doe::TextTable;
using doe::to_markdown;

std::string join(const std::vector<std::string>& v, const char* sep = ", ") {
  std::string out;
  for (const std::string& s : v) out += (out.empty() ? "" : sep) + s;
  return out;
}

std::string fixed(double v, int decimals = 2) {
  return format_fixed(v, decimals);
}

// Coded and actual values of one design row.
json point_json(const StagePlan& plan, int row, const PointRecord& r) {
  json coded = json::object(), actual = json::object();
  for (std::size_t j = 0; j < plan.design.factors.size(); ++j) {
    coded[plan.design.factors[j]] = plan.design.coded(row, static_cast<Eigen::Index>(j));
  }
  for (const auto& [name, v] : r.values) actual[name] = v;
  return {{"number", r.number},
          {"coded", coded},
          {"actual", actual},
          {"status", r.ok ? "ok" : "failed"},
          {"angle", r.ok ? json(r.angle) : json()},
          {"failure", r.failure},
          {"seed", r.seed},
          {"attempts", r.attempts.size()},
          {"wall_seconds", r.wall_seconds},
          {"rank", r.rank},
          {"measurement", r.measurement}};
}

json model_json(const doe::Analysis& a) {
  json terms = json::array();
  const auto& spec = a.fit.spec;
  const auto& b = a.fit.ls.coefficients;
  for (std::size_t t = 0; t < spec.terms.size(); ++t) {
    json powers = json::object();
    for (std::size_t j = 0; j < spec.factors.size(); ++j) {
      if (spec.terms[t].powers[j] > 0) powers[spec.factors[j]] = spec.terms[t].powers[j];
    }
    terms.push_back({{"term", doe::term_name(spec.terms[t], spec.factors)},
                     {"powers", powers},
                     {"coefficient", b[static_cast<Eigen::Index>(t) + 1]}});
  }
  return {{"factors", spec.factors}, {"intercept", b[0]}, {"terms", terms}};
}

json coded_actual(const StagePlan& plan, const Eigen::VectorXd& x) {
  json coded = json::object(), actual = json::object();
  for (std::size_t j = 0; j < plan.factors.size(); ++j) {
    const double v = x[static_cast<Eigen::Index>(j)];
    coded[plan.factors[j]] = v;
    actual[plan.factors[j]] = plan.levels[j].to_actual(v);
  }
  return {{"coded", coded}, {"actual", actual}};
}

double predict_row(const doe::Analysis& a, const Eigen::MatrixXd& coded, int row) {
  return doe::predict(a.fit.spec, a.fit.ls.coefficients, coded.row(row));
}

}  // namespace

json calibration_json(const CalibrationState& s) {
  const CalibrationConfig& c = *s.config;
  json factors = json::array();
  for (const Factor& f : c.factors) {
    factors.push_back({{"name", f.name},
                       {"description", f.description},
                       {"keys", f.keys},
                       {"low", f.low},
                       {"high", f.high},
                       {"fixed", f.fixed}});
  }
  json j = {{"clod_version", kVersion},
            {"git_revision", kGitRevision},
            {"calibration_file", c.file},
            {"scene", c.scene},
            {"scene_digest", "fnv1a64:" + fnv1a_digest(c.scene_text)},
            {"run",
             {{"out", s.info.out},
              {"jobs", s.info.jobs},
              {"threads_per_run", s.info.threads_per_run},
              {"ranks", s.info.ranks},
              {"started", s.info.started},
              {"finished", s.info.finished},
              {"wall_seconds", s.info.wall_seconds}}},
            {"scale",
             {{"mass", c.scale.mass},
              {"radius", c.scale.radius},
              {"cohesion", c.scale.keep_bond_number ? "bond" : "none"},
              {"overrides", c.scale_set}}},
            {"set", c.set},
            {"seeds", c.vary_seeds ? "vary" : "same"},
            {"factors", factors},
            {"target", {{"angle", c.target.angle}, {"tolerance", c.target.tolerance}}},
            {"measure",
             {{"directions", c.measure.directions},
              {"fit_range", {c.measure.fit_low, c.measure.fit_high}},
              {"first_azimuth", c.measure.first_azimuth_deg},
              {"apex_fraction", c.measure.apex_fraction},
              {"min_pile_fraction", c.measure.min_pile_fraction}}},
            {"stopped", s.stopped.empty() ? json() : json(s.stopped)},
            {"figures", s.figures},
            {"notes", s.notes}};

  json screening = {{"runs", s.screening_plan.points.size()},
                    {"factors", s.screening_plan.factors},
                    {"dummies", s.screening_plan.dummies},
                    {"alpha", c.screening.alpha}};
  json points = json::array();
  for (std::size_t r = 0; r < s.screening.size(); ++r) {
    points.push_back(point_json(s.screening_plan, static_cast<int>(r), s.screening[r]));
  }
  screening["points"] = points;
  if (s.screening_result) {
    const ScreeningResult& sr = *s.screening_result;
    json effects = json::array();
    for (const doe::MainEffect& e : sr.screening.effects) {
      json row = {{"factor", e.factor},
                  {"dummy", e.dummy},
                  {"coefficient", e.coefficient},
                  {"effect", e.effect},
                  {"ss", e.ss},
                  {"percent_contribution", e.percent_contribution}};
      if (!e.dummy) row["p"] = sr.p_value(e.factor);
      effects.push_back(row);
    }
    screening["effects"] = effects;
    screening["error"] = {{"source", sr.dummy_error ? "dummy factors" : "residual"},
                          {"ss", sr.screening.dummy_error.ss},
                          {"df", sr.screening.dummy_error.df}};
    screening["anova"] = doe::analysis_json(sr.screening.analysis, s.screening_plan.levels);
    screening["notes"] = sr.notes;
  }
  if (s.selection) {
    screening["significant"] = s.selection->significant;
    screening["selected"] = s.selection->factors;
    screening["selection_notes"] = s.selection->notes;
  }
  j["screening"] = screening;

  if (s.surface_plan) {
    const StagePlan& plan = *s.surface_plan;
    json levels = json::array();
    for (const doe::FactorLevels& l : plan.levels) {
      levels.push_back({{"name", l.name}, {"centre", l.centre}, {"step", l.step}});
    }
    json rsm = {{"design", plan.design.kind},
                {"factors", plan.factors},
                {"extreme", surface_extreme(c, static_cast<int>(plan.factors.size()))},
                {"levels", levels},
                {"note", plan.note}};
    json rpoints = json::array();
    for (std::size_t r = 0; r < s.surface.size(); ++r) {
      json p = point_json(plan, static_cast<int>(r), s.surface[r]);
      if (s.surface_result) {
        p["predicted"] =
            predict_row(s.surface_result->final_model(), plan.design.coded, static_cast<int>(r));
      }
      rpoints.push_back(p);
    }
    rsm["points"] = rpoints;
    if (s.surface_result) {
      const SurfaceResult& sr = *s.surface_result;
      const doe::Analysis& m = sr.final_model();
      rsm["order"] = doe::model_order_name(sr.order);
      rsm["full"] = doe::analysis_json(sr.full, plan.levels);
      rsm["full_model"] = model_json(sr.full);
      json removed = json::array();
      if (sr.reduction) {
        for (const doe::RemovedTerm& t : sr.reduction->removed) {
          removed.push_back({{"term", t.term}, {"p", t.p}});
        }
      }
      rsm["removed"] = removed;
      rsm["final"] = doe::analysis_json(m, plan.levels, &sr.search.solutions);
      rsm["model"] = model_json(m);
      rsm["equation_coded"] = doe::format_equation(
          doe::coded_polynomial(m.fit.spec, m.fit.ls.coefficients), "angle", 4);
      rsm["equation_actual"] = doe::format_equation(
          doe::actual_polynomial(m.fit.spec, m.fit.ls.coefficients, plan.levels), "angle", -1);
      json chosen = coded_actual(plan, sr.chosen);
      chosen["predicted"] = sr.predicted;
      rsm["chosen"] = chosen;
      rsm["target_reached"] = sr.reached;
      rsm["notes"] = sr.notes;
    }
    j["rsm"] = rsm;
  }
  if (s.confirmation) {
    const PointRecord& r = *s.confirmation;
    json values = json::object();
    for (const auto& [name, v] : r.values) values[name] = v;
    json conf = {{"values", values},
                 {"status", r.ok ? "ok" : "failed"},
                 {"angle", r.ok ? json(r.angle) : json()},
                 {"failure", r.failure},
                 {"predicted", s.surface_result ? json(s.surface_result->predicted) : json()},
                 {"target", c.target.angle},
                 {"difference", r.ok ? json(r.angle - c.target.angle) : json()},
                 {"seed", r.seed},
                 {"wall_seconds", r.wall_seconds},
                 {"measurement", r.measurement}};
    j["confirmation"] = conf;
  }
  return j;
}

namespace {

// The run table of a stage: number, coded columns, actual values, response and status.
TextTable runs_table(const StagePlan& plan, const std::vector<PointRecord>& records,
                     const doe::Analysis* model) {
  TextTable t;
  t.header = {"Run"};
  for (const std::string& f : plan.design.factors) t.header.push_back(f);
  for (const std::string& f : plan.factors) t.header.push_back(f + " actual");
  t.header.push_back("Angle (deg)");
  if (model) t.header.push_back("Predicted");
  t.header.push_back("Status");
  for (std::size_t r = 0; r < records.size(); ++r) {
    std::vector<std::string> row = {std::to_string(records[r].number)};
    for (Eigen::Index j = 0; j < plan.design.coded.cols(); ++j) {
      row.push_back(doe::format_general(plan.design.coded(static_cast<Eigen::Index>(r), j), 4));
    }
    for (const std::string& f : plan.factors) {
      for (const auto& [name, v] : records[r].values) {
        if (name == f) row.push_back(doe::format_general(v, 4));
      }
    }
    row.push_back(records[r].ok ? fixed(records[r].angle) : "—");
    if (model) row.push_back(fixed(predict_row(*model, plan.design.coded, static_cast<int>(r))));
    std::string status = records[r].ok ? "ok" : "failed: " + records[r].failure;
    if (records[r].attempts.size() > 1 && records[r].ok) status = "ok (second attempt)";
    row.push_back(status);
    t.rows.push_back(row);
  }
  return t;
}

std::string figure(const CalibrationState& s, const std::string& name, const std::string& caption) {
  for (const std::string& f : s.figures) {
    if (f == name) return "![" + caption + "](figures/" + name + ")\n\n*" + caption + "*\n\n";
  }
  return "";
}

double total_wall(const std::vector<PointRecord>& records) {
  double w = 0.0;
  for (const PointRecord& r : records) w += r.wall_seconds;
  return w;
}

void model_section(std::ostringstream& md, const doe::Analysis& a, const StagePlan& plan) {
  md << to_markdown(doe::anova_table(a)) << '\n'
     << to_markdown(doe::fit_statistics_table(a)) << '\n'
     << to_markdown(doe::coefficient_table(a)) << '\n';
  const auto& b = a.fit.ls.coefficients;
  md << "In coded units:\n\n    "
     << doe::format_equation(doe::coded_polynomial(a.fit.spec, b), "angle", 4) << "\n\n"
     << "In actual units:\n\n    "
     << doe::format_equation(doe::actual_polynomial(a.fit.spec, b, plan.levels), "angle", -1)
     << "\n\n";
}

}  // namespace

std::string report_markdown(const CalibrationState& s) {
  const CalibrationConfig& c = *s.config;
  std::ostringstream md;
  md << "# Calibration report: " << c.file << "\n\n";
  md << "Base scene `" << c.scene << "` (digest fnv1a64:" << fnv1a_digest(c.scene_text)
     << "), Clod " << kVersion << " (" << kGitRevision << "). Started " << s.info.started
     << ", finished " << s.info.finished << "; " << fixed(s.info.wall_seconds / 60.0, 1)
     << " min wall with " << s.info.jobs << " point(s) at a time × " << s.info.threads_per_run
     << " thread(s) per run"
     << (s.info.ranks > 1 ? " on each of " + std::to_string(s.info.ranks) + " MPI ranks" : "")
     << ".\n\n";
  if (c.scale.mass == 1.0 && c.scale.radius == 1.0) {
    md << "**Scale: full** (the scene's poured mass and particle size).\n\n";
  } else {
    md << "**Scale: " << doe::format_general(c.scale.mass, 4) << " of the scene's poured mass, "
       << doe::format_general(c.scale.radius, 4) << " × its particle radius** (`"
       << join(c.scale_set, "`, `") << "`). "
       << (c.scale.keep_bond_number && c.scale.radius != 1.0
               ? "Surface energies (the scene's and the factors') are applied x " +
                     doe::format_general(c.scale.surface_energy_factor(), 4) +
                     " (radius^2), so that the JKR pull-off force keeps its ratio to the "
                     "weight; the factor levels reported are full-scale values. "
               : std::string("Surface energies are as given: cohesion matters less against "
                             "the weight of a larger particle. "))
       << "A smaller pile of larger particles is cheaper but not the study's test; how far its "
          "angle differs from the full-scale one is measured, not assumed "
          "(docs/results/repose-at-optimum.md).\n\n";
  }
  if (!c.set.empty()) md << "Every run also sets: `" << join(c.set, "`, `") << "`.\n\n";
  if (!s.stopped.empty())
    md << "**The calibration stopped before its end:** " << s.stopped << "\n\n";

  md << "## Factors\n\n";
  TextTable ft;
  ft.header = {"Factor",  "Description", "Scene entries", "Low (−1)",
               "Mid (0)", "High (+1)",   "Fixed value"};
  for (const Factor& f : c.factors) {
    ft.rows.push_back({f.name, f.description, "`" + join(f.keys, "`, `") + "`",
                       doe::format_general(f.low), doe::format_general(f.mid()),
                       doe::format_general(f.high), doe::format_general(f.fixed)});
  }
  md << to_markdown(ft) << '\n'
     << "A factor that is not in the response surface stays at its fixed value (the mid level "
        "unless the file says otherwise).\n\n";

  md << "## Screening (Plackett–Burman, " << s.screening_plan.points.size() << " runs)\n\n"
     << "Dummy columns for the error: " << join(s.screening_plan.dummies) << ". "
     << s.screening_counts.ran << " point(s) run now, " << s.screening_counts.skipped
     << " from an earlier invocation; " << fixed(total_wall(s.screening) / 60.0, 1)
     << " min of run time in all.\n\n";
  md << to_markdown(runs_table(s.screening_plan, s.screening, nullptr)) << '\n';
  if (s.screening_result) {
    const ScreeningResult& sr = *s.screening_result;
    for (const std::string& n : sr.notes) md << "Note: " << n << ".\n\n";
    md << "### Effects\n\n" << to_markdown(doe::effects_table(sr.screening)) << '\n';
    md << "### Significance (main-effects model; error: "
       << (sr.dummy_error ? "the dummy columns pooled" : "the residual") << ", SS "
       << format_fixed(sr.screening.dummy_error.ss) << ", df " << sr.screening.dummy_error.df
       << ")\n\n"
       << to_markdown(doe::anova_table(sr.screening.analysis)) << '\n';
    md << figure(s, "pareto.png", "Screening: effects, largest first (significant ones marked)");
  }
  if (s.selection) {
    if (s.screening_result) {
      md << "Significant at alpha = " << doe::format_general(c.screening.alpha) << ": "
         << (s.selection->significant.empty() ? "none" : join(s.selection->significant)) << ". ";
    } else {
      md << "Significance: not analysed. ";
    }
    md << "**Response surface over " << join(s.selection->factors) << ".**\n\n";
    for (const std::string& n : s.selection->notes) md << "Note: " << n << ".\n\n";
  }

  if (s.surface_plan) {
    const StagePlan& plan = *s.surface_plan;
    const double extreme = surface_extreme(c, static_cast<int>(plan.factors.size()));
    md << "## Response surface (" << plan.design.kind << ", " << plan.points.size() << " runs)\n\n";
    if (!plan.note.empty()) md << "Note: " << plan.note << ".\n\n";
    TextTable lt;
    lt.header = {"Coded"};
    for (const std::string& f : plan.factors) lt.header.push_back(f);
    const std::vector<double> codes = extreme == 1.0
                                          ? std::vector<double>{-1, 0, 1}
                                          : std::vector<double>{-extreme, -1, 0, 1, extreme};
    for (const double code : codes) {
      std::vector<std::string> row = {doe::format_general(code, 4)};
      for (const doe::FactorLevels& l : plan.levels) {
        row.push_back(doe::format_general(l.to_actual(code), 4));
      }
      lt.rows.push_back(row);
    }
    md << "Coding of the factors (the design's extremes are the screening's low and high):\n\n"
       << to_markdown(lt) << '\n';
    md << s.surface_counts.ran << " point(s) run now, " << s.surface_counts.skipped
       << " from an earlier invocation; " << fixed(total_wall(s.surface) / 60.0, 1)
       << " min of run time in all.\n\n";
    const doe::Analysis* model = s.surface_result ? &s.surface_result->final_model() : nullptr;
    md << to_markdown(runs_table(plan, s.surface, model)) << '\n';
    if (s.surface_result) {
      const SurfaceResult& sr = *s.surface_result;
      for (const std::string& n : sr.notes) md << "Note: " << n << ".\n\n";
      md << "### Full " << doe::model_order_name(sr.order)
         << " model (partial sums of squares, Type III)\n\n";
      model_section(md, sr.full, plan);
      if (sr.reduction) {
        md << "### Reduced model (backward elimination, alpha = "
           << doe::format_general(c.surface.reduce_alpha) << ", hierarchical)\n\n";
        if (sr.reduction->removed.empty()) {
          md << "No term was removed.\n\n";
        } else {
          md << to_markdown(doe::removed_terms_table(*sr.reduction)) << '\n';
        }
        model_section(md, sr.reduction->analysis, plan);
      }
      md << "### Settings for angle = " << doe::format_general(c.target.angle) << " deg\n\n";
      if (sr.reached) {
        md << to_markdown(doe::solutions_table(sr.search.solutions, plan.levels)) << '\n'
           << "Solutions within " << doe::format_general(c.target.tolerance)
           << " deg of the target, nearest the design centre first (the set of solutions is a "
              "surface; the first one is confirmed).\n\n";
      } else {
        md << "No setting within the design's range reaches the target; the closest prediction "
              "is "
           << fixed(sr.predicted, 4) << " deg.\n\n";
      }
      for (const char* name : {"contour", "predicted_vs_measured"}) {
        for (const std::string& f : s.figures) {
          if (f.rfind(name, 0) == 0) {
            md << "![" << f << "](figures/" << f << ")\n\n";
          }
        }
      }
    }
  }

  if (s.confirmation) {
    const PointRecord& r = *s.confirmation;
    md << "## Confirmation\n\n";
    TextTable ct;
    ct.header = {"Factor", "Value"};
    for (const auto& [name, v] : r.values) ct.rows.push_back({name, doe::format_general(v, 4)});
    md << to_markdown(ct) << '\n';
    if (r.ok) {
      md << "Measured **" << fixed(r.angle) << " deg** against the target "
         << doe::format_general(c.target.angle) << " deg (difference "
         << fixed(r.angle - c.target.angle) << " deg); the model predicted "
         << fixed(s.surface_result->predicted) << " deg.";
      if (r.measurement.contains("spread")) {
        md << " Spread over the " << c.measure.directions << " directions "
           << fixed(r.measurement["spread"].get<double>()) << " deg.";
      }
      md << "\n\n";
    } else {
      md << "The confirmation run failed: " << r.failure << "\n\n";
    }
    md << figure(s, "confirmation_pile.png", "The confirmed pile: profiles and fitted flanks");
  }

  md << "## Records\n\n"
     << "- calibration file as run: `calibration.yaml`; base scene: `base-scene.yaml`; design "
        "inputs: `plan.json`; every number: `calibration.json`\n"
     << "- each point: `<stage>/point-NN/` (a `clod run` folder: `run.json`, `scene.yaml`, "
        "`particles.csv`, `run.log`) with `point.json` (settings, attempts, measurement)\n";
  for (const std::string& n : s.notes) md << "- " << n << "\n";
  md << "\n";
  return md.str();
}

}  // namespace clod::calibrate
