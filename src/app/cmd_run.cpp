// clod run SCENE --out DIR: one simulation from a scene file.
// clod validate SCENE: the same checks without running (other kinds of file: validate_kinds).
#include <omp.h>

#include <yaml-cpp/yaml.h>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>

#include "app/clog_monitor.hpp"
#include "app/commands.hpp"
#include "app/creep_monitor.hpp"
#include "app/mechanism_run.hpp"
#include "app/process_memory.hpp"
#include "app/progress.hpp"
#include "app/validate_kinds.hpp"
#include "io/atomic_file.hpp"
#include "io/checkpoint.hpp"
#include "io/run_writer.hpp"
#include "io/scene_builder.hpp"
#include "io/scene_error.hpp"
#include "io/scene_spec.hpp"
#include "version.hpp"

namespace clod {

namespace {

struct RunOptions {
  std::string scene;
  std::string out;
  int threads = 0;
  std::vector<std::string> sets;
  long long warmup_steps = 0;
  std::string restart;
  bool overwrite = false;
  bool allow_scene_change = false;
  bool quiet = false;
};

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buffer;
}

nlohmann::json timers_json(const PhaseTimers& t) {
  return {{"neighbor", t.neighbor},   {"pair_forces", t.pair_forces}, {"reduce", t.reduce},
          {"integrate", t.integrate}, {"output", t.output},           {"insert", t.insert}};
}

nlohmann::json state_json(const Simulation& sim) {
  const double n = static_cast<double>(std::max<std::size_t>(1, sim.particles().size()));
  return {{"time", sim.time()},
          {"steps", sim.step_index()},
          {"particle_count", sim.particles().size()},
          {"lost_particles", sim.lost_particles()},
          {"pair_contacts", sim.active_pair_contacts()},
          {"wall_contacts", sim.active_wall_contacts()},
          {"mesh_contacts", sim.active_mesh_contacts()},
          {"contacts_per_particle", 2.0 * static_cast<double>(sim.active_pair_contacts()) / n},
          {"kinetic_energy", sim.kinetic_energy()},
          {"neighbor_pairs", sim.neighbors().pair_count()},
          {"neighbor_builds", sim.neighbors().builds()},
          {"tool_rebuilds", sim.tool_rebuilds()}};
}

RunWriterOptions section_options(const OutputSpec& out) {
  RunWriterOptions w{out.particles_csv,
                     out.vtk,
                     out.forces_csv,
                     out.forces_interval <= 0.0,
                     out.vtk_interval <= 0.0,
                     false,
                     {},
                     {}};
  if (out.section) {
    w.section = true;
    w.section_min = out.section->min;
    w.section_max = out.section->max;
  }
  return w;
}

std::string number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", x);
  return buffer;
}

// The run's step count, refused when it cannot be run: a time step that is not a positive
// finite number (materials whose Rayleigh time under- or overflows), a count that overflows or
// exceeds 10^12, and a run with no step at all.
long long planned_steps(const SceneSpec& scene, const BuiltScene& built) {
  if (!(built.time_step > 0.0) || !std::isfinite(built.time_step)) {
    throw SceneError(scene.file + ": the time step is " + number(built.time_step) +
                     " s, not a positive finite number (the Rayleigh time is " +
                     number(built.rayleigh_time) +
                     " s); check simulation.time_step and the materials' density and "
                     "shear_modulus");
  }
  const double planned = built.end_time / built.time_step;
  if (!std::isfinite(planned) || planned > 1e12) {
    throw SceneError(scene.file + ": simulation.end_time / time step = " + number(planned) +
                     " steps: too many to run; check end_time and the materials (the time step "
                     "is " +
                     number(built.time_step) + " s)");
  }
  const long long steps = std::llround(planned);
  if (steps < 1) {
    throw SceneError(scene.file + ": simulation.end_time: the run would have no step (end_time " +
                     number(built.end_time) + " s, time step " + number(built.time_step) +
                     " s); raise end_time");
  }
  return steps;
}

// Digest of the scene without what a restart may change (simulation.end_time, output).
std::string physics_digest(const std::string& resolved) {
  YAML::Node root = YAML::Load(resolved);
  if (root["simulation"]) root["simulation"].remove("end_time");
  root.remove("output");
  YAML::Emitter out;
  out << root;
  return "fnv1a64:" + fnv1a_digest(out.c_str());
}

// Everything that can refuse a run, checked before its output folder is touched, by `clod run`
// and `clod validate` alike: the scene (its memory and size limits included), the time step and
// the step count, the output folder (when one is given), the checkpoint of a restart and its
// compatibility with the scene, the mechanism's model, and at least one step left to run.
struct PreparedRun {
  PreparedRun(const std::string& scene_path, const std::vector<std::string>& sets,
              const std::string& out, bool overwrite, const std::string& restart,
              bool allow_scene_change)
      : scene(load_scene(scene_path, sets)), built(build_scene(scene)) {
    total_steps = planned_steps(scene, built);
    if (!out.empty()) check_output_folder(out, overwrite);
    Simulation& sim = *built.simulation;
    digest = "fnv1a64:" + fnv1a_digest(scene.resolved);
    physics = physics_digest(scene.resolved);
    std::optional<MechanismState> restored_mechanism;
    if (restart.empty()) {
      sim.initialize();
    } else {
      LoadedCheckpoint checkpoint = read_checkpoint(restart);
      if (checkpoint.physics_digest != physics && !allow_scene_change) {
        throw SceneError(restart + ": was written for a different scene (" +
                         checkpoint.physics_digest + ", this one " + physics +
                         "); a restart may change only simulation.end_time and output. Restart "
                         "with the scene that wrote it, or pass --allow-scene-change to continue "
                         "anyway");
      }
      check_mechanism_restart(scene.mechanism.has_value(), checkpoint.mechanism.has_value(),
                              restart);
      restored_mechanism = std::move(checkpoint.mechanism);
      sim.restore_state(std::move(checkpoint.state));
      if (sim.step_index() >= total_steps) {
        throw SceneError(scene.file + ": simulation.end_time: " + number(built.end_time) + " s (" +
                         std::to_string(total_steps) + " steps), but the checkpoint " + restart +
                         " is already at t = " + number(sim.time()) + " s (step " +
                         std::to_string(sim.step_index()) +
                         "): no step is left to run; raise end_time");
      }
      if (checkpoint.scene_digest != digest) {
        std::fprintf(stderr, "note: %s: continuing with changed %s\n", restart.c_str(),
                     checkpoint.physics_digest == physics ? "end_time or output settings"
                                                          : "scene (--allow-scene-change)");
      }
    }
    if (scene.mechanism) {
      mechanism.emplace(*scene.mechanism, scene.simulation.gravity, sim,
                        restored_mechanism ? &*restored_mechanism : nullptr);
    }
  }
  PreparedRun(const PreparedRun&) = delete;
  PreparedRun& operator=(const PreparedRun&) = delete;

  /// Steps still to run (from the checkpoint's step on a restart).
  long long steps_left() const { return total_steps - built.simulation->step_index(); }

  SceneSpec scene;
  BuiltScene built;
  long long total_steps = 0;  ///< from t = 0 to end_time
  std::string digest;         ///< of the resolved scene
  std::string physics;        ///< without end_time and output (physics_digest)
  std::optional<MechanismRun> mechanism;
};

void run_scene(const RunOptions& o) {
  if (o.threads > 0) omp_set_num_threads(o.threads);
  // Nothing is written before every check has passed.
  PreparedRun prepared(o.scene, o.sets, o.out, o.overwrite, o.restart, o.allow_scene_change);
  const SceneSpec& scene = prepared.scene;
  BuiltScene& built = prepared.built;
  std::optional<MechanismRun>& mechanism = prepared.mechanism;
  const std::string& digest = prepared.digest;
  const std::string& physics = prepared.physics;
  const long long total_steps = prepared.total_steps;
  Simulation& sim = *built.simulation;
  RunWriter writer(o.out, scene.resolved, section_options(scene.output), built.material_names,
                   o.overwrite);
  nlohmann::json record = {
      {"clod_version", kVersion},
      {"git_revision", kGitRevision},
      {"scene_file", scene.file},
      {"scene_digest", digest},
      {"restarted_from", o.restart},
      {"overrides", o.sets},
      {"started", utc_now()},
      {"status", "running"},
      {"threads", omp_get_max_threads()},
      {"time_step", built.time_step},
      {"rayleigh_time", built.rayleigh_time},
      {"time_step_fraction_of_rayleigh", built.time_step / built.rayleigh_time},
      {"end_time", built.end_time},
      {"planned_steps", total_steps},
      {"skin", sim.skin()},
      {"seed", scene.simulation.seed},
      {"initial", state_json(sim)},
  };
  writer.write_run_json(record);

  if (mechanism) mechanism->open_output(writer.dir().string());
  auto wall_start = std::chrono::steady_clock::now();
  auto timed_start = wall_start;
  auto frame = [&] {
    ScopedPhase phase(sim.timers().output);
    writer.write_frame(sim);
  };
  auto checkpoint = [&](const char* name) {
    ScopedPhase phase(sim.timers().output);
    const std::filesystem::path checkpoints = writer.dir() / "checkpoint";
    std::filesystem::create_directories(checkpoints);
    write_checkpoint((checkpoints / name).string(), sim.state_view(), digest, physics,
                     mechanism ? std::optional(mechanism->save()) : std::nullopt);
  };
  const double half_dt = 0.5 * built.time_step;
  // The first output time after t (frames and checkpoints fall on multiples of their interval).
  auto next_after = [&](double t, double interval) {
    return interval > 0.0 ? (std::floor((t + half_dt) / interval) + 1.0) * interval : INFINITY;
  };
  std::int64_t last_frame_step = -1;
  if (o.restart.empty()) {
    frame();
    last_frame_step = sim.step_index();
  }
  const double interval = scene.output.interval;
  double next_frame = next_after(sim.time(), interval);
  double next_checkpoint = next_after(sim.time(), scene.output.checkpoint_interval);
  const double section_interval = scene.output.section ? scene.output.section->interval : 0.0;
  double next_section = next_after(sim.time(), section_interval);
  if (scene.output.section && o.restart.empty()) writer.write_section(sim);
  const double forces_interval = scene.output.forces_interval;
  double next_forces = next_after(sim.time(), forces_interval);
  if (forces_interval > 0.0 && o.restart.empty()) writer.write_forces(sim);
  // VTK frames on a schedule of their own (an animation), besides the first and last state.
  const double vtk_interval = scene.output.vtk ? scene.output.vtk_interval : 0.0;
  double next_vtk = next_after(sim.time(), vtk_interval);
  std::int64_t last_vtk_step = -1;
  auto vtk_frame = [&] {
    ScopedPhase phase(sim.timers().output);
    writer.write_vtk_frame(sim);
    last_vtk_step = sim.step_index();
  };
  if (vtk_interval > 0.0 && o.restart.empty()) vtk_frame();
  // The run has started, its first state is written: with --overwrite it replaces the earlier
  // run now (until here, that run was untouched and a failure removed the new folder). Deleting
  // the earlier run is not part of this one's wall time.
  {
    const auto commit_start = std::chrono::steady_clock::now();
    writer.commit();
    const auto commit_time = std::chrono::steady_clock::now() - commit_start;
    wall_start += commit_time;
    timed_start += commit_time;
  }
  const std::int64_t first_step = sim.step_index();
  const std::optional<StopSpec>& stop = scene.simulation.stop;
  const double stop_interval =
      stop ? (stop->check_interval > 0.0 ? stop->check_interval : 0.01 * built.end_time) : 0.0;
  double next_stop_check = stop ? next_after(sim.time(), stop_interval) : INFINITY;
  std::optional<ClogMonitor> clog;
  CreepMonitor creep_monitor;
  if (stop && stop->clog) clog.emplace(*stop->clog, sim);
  std::string stop_reason = "end_time";
  Progress progress(built.end_time, o.quiet);
  try {
    while (sim.step_index() < total_steps) {
      if (sim.step_index() - first_step == o.warmup_steps)
        timed_start = std::chrono::steady_clock::now();
      sim.step();
      if (mechanism) mechanism->after_step();
      if (sim.time() >= next_frame - half_dt) {
        frame();
        last_frame_step = sim.step_index();
        next_frame = next_after(sim.time(), interval);
      }
      if (sim.time() >= next_vtk - half_dt) {
        vtk_frame();
        next_vtk = next_after(sim.time(), vtk_interval);
      }
      if (sim.time() >= next_forces - half_dt) {
        ScopedPhase phase(sim.timers().output);
        writer.write_forces(sim);
        next_forces = next_after(sim.time(), forces_interval);
      }
      if (sim.time() >= next_section - half_dt) {
        ScopedPhase phase(sim.timers().output);
        writer.write_section(sim);
        next_section = next_after(sim.time(), section_interval);
      }
      if (sim.time() >= next_checkpoint - half_dt) {
        checkpoint("latest.ckpt");
        next_checkpoint = next_after(sim.time(), scene.output.checkpoint_interval);
      }
      progress.update(sim.time(), sim.step_index(), sim.particles().size());
      if (sim.time() >= next_stop_check - half_dt) {
        next_stop_check = next_after(sim.time(), stop_interval);
        const double energy = sim.kinetic_energy();
        const double limit =
            stop->kinetic_energy > 0.0
                ? stop->kinetic_energy
                : stop->kinetic_energy_per_particle * static_cast<double>(sim.particles().size());
        if (clog && clog->check(sim)) {
          stop_reason = "clogged";
          break;
        }
        // The creep snapshot is taken at every check, so that its interval is one check.
        const double creep = stop->creep_speed > 0.0 ? creep_monitor.check(sim) : -1.0;
        const bool still = stop->creep_speed <= 0.0 || (creep >= 0.0 && creep < stop->creep_speed);
        if (sim.time() >= stop->after - half_dt && sim.factories_finished() && energy < limit &&
            still) {
          stop_reason = clog && clog->holds_mass_at_rest(sim) ? "clogged" : "settled";
          break;
        }
      }
    }
  } catch (const std::exception& e) {
    progress.finish();
    record["status"] = "failed";
    record["error"] = e.what();
    record["final"] = state_json(sim);
    writer.write_run_json(record);
    throw;
  }
  // The timing block covers the steps only, not the final frame and checkpoint.
  const auto steps_end = std::chrono::steady_clock::now();
  if (last_frame_step != sim.step_index()) frame();
  if (vtk_interval > 0.0 && last_vtk_step != sim.step_index()) vtk_frame();
  checkpoint("final.ckpt");
  progress.finish();
  const auto wall_end = std::chrono::steady_clock::now();
  const double wall = std::chrono::duration<double>(wall_end - wall_start).count();
  const double timed = std::chrono::duration<double>(steps_end - timed_start).count();
  const long long timed_steps =
      std::max<long long>(0, sim.step_index() - first_step - o.warmup_steps);
  const double n = static_cast<double>(sim.particles().size());

  record["status"] = "finished";
  record["stop_reason"] = stop_reason;
  if (clog) record["clog"] = clog->json();
  if (stop && stop->creep_speed > 0.0) {
    record["creep"] = {{"speed_limit", stop->creep_speed},
                       {"median_speed_at_last_check", creep_monitor.last_speed()}};
  }
  record["finished"] = utc_now();
  record["final"] = state_json(sim);
  record["frames"] = writer.frames();
  record["wall_seconds"] = wall;
  record["phase_seconds"] = timers_json(sim.timers());
  record["timing"] = {{"warmup_steps", o.warmup_steps},
                      {"timed_steps", timed_steps},
                      {"timed_seconds", timed},
                      {"particle_steps_per_second",
                       timed > 0 ? n * static_cast<double>(timed_steps) / timed : 0.0}};
  // Written after the final checkpoint, so the peak includes it.
  const std::uint64_t peak = peak_resident_bytes();
  record["memory"] = {{"peak_rss_bytes", peak},
                      {"peak_rss_bytes_per_particle", n > 0 ? static_cast<double>(peak) / n : 0.0}};
  writer.write_run_json(record);

  std::printf("clod run: %s\n", scene.file.c_str());
  const long long steps_run = sim.step_index() - first_step;
  std::printf(
      "  %zu particles, %zu walls, %lld steps of %.4g s (%.1f %% of Rayleigh time %.4g s) "
      "to t = %.4g s%s\n",
      sim.particles().size(), sim.walls().size(), steps_run, built.time_step,
      100.0 * built.time_step / built.rayleigh_time, built.rayleigh_time, sim.time(),
      stop_reason == "settled" ? " (settled: kinetic energy below the stop threshold)" : "");
  std::printf(
      "  %.2f s wall on %d threads: %.3g particle-steps/s; %.2f contacts per particle; "
      "kinetic energy %.4g J; %zu lost\n",
      wall, omp_get_max_threads(), n * static_cast<double>(steps_run) / std::max(wall, 1e-9),
      2.0 * static_cast<double>(sim.active_pair_contacts()) / std::max(n, 1.0),
      sim.kinetic_energy(), sim.lost_particles());
  if (clog && clog->clogged()) std::printf("  clogged: %s\n", clog->summary().c_str());
  std::printf("  output: %s/ (%zu frames: %s%srun.json, checkpoint/final.ckpt)\n", o.out.c_str(),
              writer.frames(), scene.output.particles_csv ? "particles.csv, " : "",
              scene.output.vtk ? "particles.pvd + particles/*.vtu, " : "");
}

// clod validate: the checks of clod run (the output folder's with --out), without running.
void validate_scene(const RunOptions& o) {
  const PreparedRun prepared(o.scene, o.sets, o.out, o.overwrite, o.restart, o.allow_scene_change);
  const SceneSpec& scene = prepared.scene;
  const BuiltScene& built = prepared.built;
  const Simulation& sim = *built.simulation;
  std::string steps = std::to_string(prepared.steps_left()) + " steps";
  if (!o.restart.empty()) {
    steps += " (from the checkpoint's step " + std::to_string(sim.step_index()) +
             ", t = " + number(sim.time()) + " s, to step " + std::to_string(prepared.total_steps) +
             ")";
  }
  std::printf(
      "%s: valid; %zu particles, %zu materials, %zu walls; time step %.4g s "
      "(%.1f %% of the Rayleigh time %.4g s), %s\n",
      scene.file.c_str(), sim.particles().size(), scene.materials.size(), scene.walls.size(),
      built.time_step, 100.0 * built.time_step / built.rayleigh_time, built.rayleigh_time,
      steps.c_str());
}

}  // namespace

void register_run_command(CLI::App& app) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* run = app.add_subcommand("run", "Run one simulation from a scene file");
  run->add_option("scene", options->scene, "Scene file (YAML)")->required();
  run->add_option("--out,-o", options->out, "Output folder")->required();
  // Bounded: OpenMP would try to start every thread asked for (2e9 of them hang the machine).
  run->add_option("--threads,-j", options->threads, "OpenMP threads (default: all cores)")
      ->check(CLI::Range(0, 4096));
  run->add_option("--set", options->sets, "Override a scene entry: KEY.PATH=VALUE (repeatable)");
  run->add_option("--warmup-steps", options->warmup_steps,
                  "Exclude this many first steps from run.json's timing block")
      ->check(CLI::Validator(
          [](std::string& value) {
            return value.empty() || value[0] != '-' ? std::string() : "must not be negative";
          },
          "STEPS"));
  run->add_option("--restart", options->restart,
                  "Continue from a checkpoint (DIR/checkpoint/*.ckpt) of this scene");
  run->add_flag("--overwrite", options->overwrite,
                "Replace an earlier run in --out, once the new one has started");
  run->add_flag("--allow-scene-change", options->allow_scene_change,
                "With --restart: continue even if the scene differs from the checkpoint's in "
                "more than end_time and output");
  run->add_flag("--quiet,-q", options->quiet, "No progress output");
  run->callback([options] { run_scene(*options); });
}

void register_validate_command(CLI::App& app) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* validate = app.add_subcommand(
      "validate",
      "Check a scene (and a restart or an output folder), calibration or hole-forming experiment "
      "file without running it");
  validate->add_option("scene", options->scene, "Scene, calibration or experiment file (YAML)")
      ->required();
  validate->add_option("--set", options->sets, "Override an entry: KEY.PATH=VALUE (repeatable)");
  validate->add_option("--restart", options->restart,
                       "Check a restart from this checkpoint as clod run --restart would");
  validate->add_flag("--allow-scene-change", options->allow_scene_change,
                     "With --restart: as clod run --allow-scene-change");
  validate->add_option("--out,-o", options->out,
                       "Check this output folder as clod run --out would (nothing is written)");
  validate->add_flag("--overwrite", options->overwrite, "With --out: as clod run --overwrite");
  validate->callback([options] {
    if (!validate_other_kind(options->scene, options->sets)) validate_scene(*options);
  });
}

}  // namespace clod
