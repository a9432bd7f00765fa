// clod calibrate: the command line around calibrate/pipeline (options, the real runner, MPI,
// exit status and the closing summary).
#include "app/cmd_calibrate.hpp"

#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
#include <thread>

#include "calibrate/config.hpp"
#include "calibrate/mpi_context.hpp"
#include "calibrate/pipeline.hpp"
#include "calibrate/scene_keys.hpp"
#include "calibrate/subprocess_runner.hpp"
#include "core/error.hpp"
#include "doe/text_table.hpp"
#include "io/scene_error.hpp"

namespace clod {

namespace {

struct CalibrateArgs {
  std::string file;
  std::string out;
  int jobs = 0;
  int threads_per_run = 1;
  std::optional<double> scale;
  bool retry_failed = false;
  bool no_figures = false;
};

std::string rounded(double v) {
  return calibrate::format_value(std::round(v * 100.0) / 100.0);
}

void print_summary(const calibrate::CalibrationState& s, const std::string& out) {
  if (s.surface_result && s.confirmation_plan) {
    std::cout << "clod calibrate: settings";
    for (const std::string& f : s.surface_plan->factors) {
      for (const auto& [name, v] : s.confirmation_plan->values) {
        if (name == f) std::cout << ' ' << name << " = " << doe::format_general(v, 4);
      }
    }
    std::cout << " (the others at their fixed values)\n";
  }
  if (s.confirmation && s.confirmation->ok) {
    std::cout << "  confirmation: measured " << rounded(s.confirmation->angle) << " deg, target "
              << calibrate::format_value(s.config->target.angle) << ", predicted "
              << rounded(s.surface_result->predicted) << "\n";
  } else if (s.confirmation) {
    std::cout << "  confirmation failed: " << s.confirmation->failure << "\n";
  }
  if (!s.stopped.empty()) std::cout << "  stopped: " << s.stopped << "\n";
  std::cout << "  report: " << out << "/report.md (and report.html, calibration.json)\n";
}

void run(const CalibrateArgs& a, const calibrate::MpiContext& mpi) {
  const calibrate::CalibrationConfig config = calibrate::load_calibration(a.file, a.scale);
  if (a.threads_per_run < 1) throw SceneError("--threads-per-run must be at least 1");
  calibrate::PipelineOptions o;
  o.out = a.out;
  o.threads_per_run = a.threads_per_run;
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  o.jobs = a.jobs > 0 ? a.jobs : std::max(1, cores / (a.threads_per_run * mpi.local_size()));
  o.retry_failed = a.retry_failed;
  o.figures = !a.no_figures;
  o.exe = calibrate::self_executable();
  calibrate::SubprocessRunner runner(o.exe, config.scene, a.threads_per_run);
  const calibrate::CalibrationState s =
      calibrate::run_calibration(config, o, runner, mpi, std::cout);
  if (mpi.rank() == 0) print_summary(s, a.out);
  if (!s.stopped.empty()) throw ResultError("the calibration stopped: " + s.stopped);
  if (!s.confirmation || !s.confirmation->ok) {
    throw ResultError("the confirmation failed" +
                      (s.confirmation ? ": " + s.confirmation->failure : std::string()));
  }
}

}  // namespace

void register_calibrate_command(CLI::App& app) {
  auto a = std::make_shared<CalibrateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "calibrate",
      "Calibrate contact parameters to a measured angle of repose: screening, response surface, "
      "target, confirmation (docs/calibration.md)");
  cmd->add_option("calibration", a->file, "Calibration file (YAML)")->required();
  cmd->add_option("--out,-o", a->out, "Calibration folder (an earlier one is resumed)")->required();
  // Bounded: each job is a process, each thread an OpenMP thread; far more than any machine
  // has cores is a typing mistake that would fork or spawn without end.
  cmd->add_option("--jobs", a->jobs,
                  "Runs at a time (per MPI rank); default: cores / threads-per-run")
      ->check(CLI::Range(0, 4096));
  cmd->add_option("--threads-per-run", a->threads_per_run, "OpenMP threads of each run")
      ->capture_default_str()
      ->check(CLI::Range(1, 4096));
  cmd->add_option("--scale", a->scale,
                  "Fraction of the scene's poured mass, in (0, 1]; replaces scale.mass");
  cmd->add_flag("--retry-failed", a->retry_failed,
                "Run again the points that failed in an earlier invocation");
  cmd->add_flag("--no-figures", a->no_figures, "Write the report without the pictures");
  cmd->callback([a] {
    std::optional<calibrate::MpiContext> mpi;
    try {
      mpi.emplace();
      run(*a, *mpi);
    } catch (const InputError&) {
      // Every rank reads the same files and meets the same error: rank 0 says it, all end.
      if (mpi && mpi->rank() != 0) throw QuietExit{kExitBadInput};
      throw;
    } catch (const RefusedError&) {
      if (mpi && mpi->rank() != 0) throw QuietExit{kExitRefused};
      throw;
    } catch (const ResultError&) {
      if (mpi && mpi->rank() != 0) throw QuietExit{kExitResultFailed};
      throw;
    } catch (const std::exception& e) {
      if (!mpi || mpi->size() == 1) throw;
      // An error of one rank alone must not leave the others waiting at a barrier: this rank
      // says it and ends them all (MPI_Abort does not return to main's report).
      std::cerr << "clod calibrate: internal error on rank " << mpi->rank() << ": " << e.what()
                << std::endl;
      mpi->abort(kExitInternal);
    }
  });
}

}  // namespace clod
