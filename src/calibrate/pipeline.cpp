#include "calibrate/pipeline.hpp"

#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>

#include "calibrate/batch.hpp"
#include "calibrate/figures.hpp"
#include "calibrate/html.hpp"
#include "calibrate/plan.hpp"
#include "calibrate/scene_keys.hpp"
#include "calibrate/stage_analysis.hpp"
#include "doe/error.hpp"
#include "doe/report.hpp"
#include "io/atomic_file.hpp"
#include "io/json_text.hpp"
#include "io/scene_error.hpp"

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

namespace clod::calibrate {

namespace {

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buffer;
}

json read_json(const fs::path& path) {
  std::ifstream in(path);
  if (!in) return json();
  try {
    return json::parse(in);
  } catch (const std::exception&) {
    return json();
  }
}

std::string bullet_list(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& l : lines) out += "\n  " + l;
  return out;
}

// All ranks read the folder's plan.json and compare it before rank 0 writes anything, so they
// refuse (or go on) together.
json check_folder(const CalibrationConfig& c, const fs::path& out) {
  const fs::path plan_file = out / "plan.json";
  const json recorded = read_json(plan_file);
  if (recorded.is_object()) {
    const auto diff = json_differences(recorded.value("screening", json()), screening_inputs(c));
    if (!diff.empty()) {
      throw RefusedError(c.file + ": " + out.string() +
                         " holds a calibration started with other inputs, which change its "
                         "screening runs:" +
                         bullet_list(diff) + "\nuse another --out, or delete " + out.string() +
                         " to start over");
    }
  } else if (fs::exists(plan_file)) {
    throw RefusedError(plan_file.string() + ": damaged (not JSON); delete " + out.string() +
                       " to start over");
  } else if (fs::exists(out) && !fs::is_empty(out)) {
    throw RefusedError(
        out.string() +
        ": holds files but no calibration (plan.json); give a new or empty folder as "
        "--out");
  }
  return recorded;
}

void write_stage_design(const fs::path& dir, const StagePlan& plan) {
  fs::create_directories(dir);
  write_file_atomically(dir / "design.csv",
                        doe::to_csv(doe::design_table(plan.design, plan.levels)));
}

bool any_record(const fs::path& stage_dir) {
  if (!fs::exists(stage_dir)) return false;
  for (const auto& entry : fs::directory_iterator(stage_dir)) {
    if (fs::exists(entry.path() / "point.json")) return true;
  }
  return false;
}

class Stages {
 public:
  Stages(const CalibrationConfig& c, const PipelineOptions& o, PointRunner& runner,
         const MpiContext& mpi, std::ostream& log)
      : c_(c), o_(o), runner_(runner), mpi_(mpi), log_(log) {}

  CalibrationState run();

 private:
  void say(const std::string& line) {
    if (mpi_.size() > 1) log_ << "[rank " << mpi_.rank() << "] ";
    log_ << line << std::endl;
  }
  void say0(const std::string& line) {
    if (mpi_.rank() == 0) log_ << line << std::endl;
  }
  BatchOptions batch_options(int jobs);
  StageCounts run_stage(const StagePlan& plan, const fs::path& dir,
                        std::vector<PointRecord>& records);
  void screening(CalibrationState& s);
  void surface(CalibrationState& s, json& recorded);
  void confirmation(CalibrationState& s);
  void finish(CalibrationState& s);

  const CalibrationConfig& c_;
  const PipelineOptions& o_;
  PointRunner& runner_;
  const MpiContext& mpi_;
  std::ostream& log_;
};

BatchOptions Stages::batch_options(int jobs) {
  BatchOptions b;
  b.jobs = jobs;
  b.retry = c_.retry;
  b.retry_failed = o_.retry_failed;
  b.rank = mpi_.rank();
  b.ranks = mpi_.size();
  b.measure = c_.measure;
  b.log = [this](const std::string& line) { say(line); };
  return b;
}

StageCounts Stages::run_stage(const StagePlan& plan, const fs::path& dir,
                              std::vector<PointRecord>& records) {
  if (mpi_.rank() == 0) write_stage_design(dir, plan);
  mpi_.barrier();
  const StageCounts counts = run_points(plan.points, dir, runner_, batch_options(o_.jobs));
  if (counts.skipped > 0) {
    say(plan.stage + ": " + std::to_string(counts.skipped) +
        " point(s) already done in an earlier invocation, not run again");
  }
  mpi_.barrier();
  records = load_records(plan.points, dir);
  return counts;
}

void Stages::screening(CalibrationState& s) {
  s.screening_plan = screening_plan(c_);
  say0("screening: Plackett-Burman, " + std::to_string(s.screening_plan.points.size()) + " runs, " +
       std::to_string(c_.factors.size()) + " factors and " +
       std::to_string(s.screening_plan.dummies.size()) + " dummy columns");
  s.screening_counts = run_stage(s.screening_plan, o_.out / "screening", s.screening);
  try {
    s.screening_result = analyze_screening_stage(s.screening_plan, s.screening);
    s.selection = select_factors(c_, *s.screening_result);
  } catch (const ResultError& e) {
    // The file names the response surface's factors itself, so the loop does not need the
    // screening's verdict to go on; without selection.factors there is nothing to go on with.
    if (c_.selection.factors.empty()) throw;
    s.selection = named_factors_without_screening(c_, e.what());
    say0("screening: not analysed (" + std::string(e.what()) + ")");
  }
  std::string chosen;
  for (const std::string& f : s.selection->factors) chosen += (chosen.empty() ? "" : ", ") + f;
  say0("screening: response surface over " + chosen);
}

void Stages::surface(CalibrationState& s, json& recorded) {
  s.surface_plan = surface_plan(c_, s.selection->factors);
  const json inputs = surface_inputs(c_, *s.surface_plan);
  const fs::path dir = o_.out / "rsm";
  if (recorded.contains("rsm") && any_record(dir)) {
    const auto diff = json_differences(recorded["rsm"], inputs);
    if (!diff.empty()) {
      throw RefusedError(c_.file + ": the response-surface runs in " + dir.string() +
                         " were planned differently (they follow from the screening responses and "
                         "the selection rules):" +
                         bullet_list(diff) + "\ndelete " + dir.string() +
                         " to run the new response surface, or use another --out");
    }
  }
  mpi_.barrier();
  if (mpi_.rank() == 0) {
    recorded["rsm"] = inputs;
    write_file_atomically(o_.out / "plan.json", json_text(recorded, 2) + "\n");
  }
  say0("response surface: " + s.surface_plan->design.kind + ", " +
       std::to_string(s.surface_plan->points.size()) + " runs");
  s.surface_counts = run_stage(*s.surface_plan, dir, s.surface);
  s.surface_result = analyze_surface_stage(c_, *s.surface_plan, s.surface);
}

void Stages::confirmation(CalibrationState& s) {
  s.confirmation_plan = confirmation_point(c_, *s.surface_plan, s.surface_result->chosen);
  say0("confirmation: one run at the chosen settings (predicted " +
       format_value(std::round(s.surface_result->predicted * 100) / 100) + " deg)");
  const std::vector<PlannedPoint> points = {*s.confirmation_plan};
  const StageCounts counts = run_points(points, o_.out / "confirmation", runner_, batch_options(1));
  if (counts.skipped > 0) say("confirmation: already done in an earlier invocation, not run again");
  mpi_.barrier();
  s.confirmation = load_records(points, o_.out / "confirmation").front();
}

void Stages::finish(CalibrationState& s) {
  s.info.finished = utc_now();
  if (mpi_.rank() != 0) return;
  write_file_atomically(o_.out / "calibration.json", json_text(calibration_json(s), 2) + "\n");
  if (o_.figures) {
    s.figures =
        draw_figures(o_.out, o_.exe, c_.measure, s.confirmation && s.confirmation->ok, s.notes);
    // The figures are part of the record too.
    write_file_atomically(o_.out / "calibration.json", json_text(calibration_json(s), 2) + "\n");
  }
  const std::string md = report_markdown(s);
  write_file_atomically(o_.out / "report.md", md);
  write_file_atomically(o_.out / "report.html", markdown_to_html(md, "Calibration report"));
}

CalibrationState Stages::run() {
  const auto start = std::chrono::steady_clock::now();
  CalibrationState s;
  s.config = &c_;
  s.info.jobs = o_.jobs;
  s.info.threads_per_run = o_.threads_per_run;
  s.info.ranks = mpi_.size();
  s.info.started = utc_now();
  s.info.out = o_.out.string();
  json recorded = check_folder(c_, o_.out);
  mpi_.barrier();
  if (mpi_.rank() == 0) {
    fs::create_directories(o_.out);
    recorded["screening"] = screening_inputs(c_);
    write_file_atomically(o_.out / "plan.json", json_text(recorded, 2) + "\n");
    write_file_atomically(o_.out / "calibration.yaml", c_.text);
    write_file_atomically(o_.out / "base-scene.yaml", c_.scene_text);
  }
  mpi_.barrier();
  // A stage whose points cannot be analysed ends the calibration with a report of what there
  // is; the reason is the same on every rank (same records, same arithmetic).
  try {
    screening(s);
    surface(s, recorded);
    confirmation(s);
  } catch (const RefusedError&) {
    throw;
  } catch (const doe::Error& e) {  // the analysis of the measured points failed: a result
    s.stopped = e.what();
    say0("calibration stopped: " + s.stopped);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    s.stopped = e.what();
    say0("calibration stopped: " + s.stopped);
  }
  s.info.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  finish(s);
  return s;
}

}  // namespace

CalibrationState run_calibration(const CalibrationConfig& config, const PipelineOptions& options,
                                 PointRunner& runner, const MpiContext& mpi, std::ostream& log) {
  return Stages(config, options, runner, mpi, log).run();
}

}  // namespace clod::calibrate
