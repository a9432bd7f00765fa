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
  return {{"neighbor", t.neighbor},
          {"pair_forces", t.pair_forces},
          {"reduce", t.reduce},
          {"integrate", t.integrate},
          {"output", t.output}};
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
          {"neighbor_builds", sim.neighbors().builds()}};
}

RunWriterOptions section_options(const OutputSpec& out) {
  RunWriterOptions w{
      out.particles_csv, out.vtk, out.forces_csv, out.forces_interval <= 0.0, false, {}, {}};
  if (out.section) {
    w.section = true;
    w.section_min = out.section->min;
    w.section_max = out.section->max;
  }
  return w;
}

// The run's step count, refused when it cannot be run (overflow, or more than 10^12 steps).
long long planned_steps(const SceneSpec& scene, const BuiltScene& built) {
  const double planned = built.end_time / built.time_step;
  if (!std::isfinite(planned) || planned > 1e12) {
    throw SceneError(scene.file + ": simulation.end_time / time step = " + std::to_string(planned) +
                     " steps: too many to run; check end_time and the materials (the time step "
                     "is " +
                     std::to_string(built.time_step) + " s)");
  }
  return std::llround(planned);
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

void run_scene(const RunOptions& o) {
  const SceneSpec scene = load_scene(o.scene, o.sets);
  BuiltScene built = build_scene(scene);
  check_output_folder(o.out, o.overwrite);
  if (o.threads > 0) omp_set_num_threads(o.threads);
  Simulation& sim = *built.simulation;
  const std::string digest = "fnv1a64:" + fnv1a_digest(scene.resolved);
  const std::string physics = physics_digest(scene.resolved);
  // Everything that can refuse the run is checked before the output folder is touched.
  std::optional<MechanismState> restored_mechanism;
  if (o.restart.empty()) {
    sim.initialize();
  } else {
    LoadedCheckpoint checkpoint = read_checkpoint(o.restart);
    if (checkpoint.physics_digest != physics && !o.allow_scene_change) {
      throw SceneError(o.restart + ": was written for a different scene (" +
                       checkpoint.physics_digest + ", this one " + physics +
                       "); a restart may change only simulation.end_time and output. Restart "
                       "with the scene that wrote it, or pass --allow-scene-change to continue "
                       "anyway");
    }
    if (checkpoint.scene_digest != digest) {
      std::fprintf(stderr, "note: %s: continuing with changed %s\n", o.restart.c_str(),
                   checkpoint.physics_digest == physics ? "end_time or output settings"
                                                        : "scene (--allow-scene-change)");
    }
    check_mechanism_restart(scene.mechanism.has_value(), checkpoint.mechanism.has_value(),
                            o.restart);
    restored_mechanism = std::move(checkpoint.mechanism);
    sim.restore_state(std::move(checkpoint.state));
  }
  std::optional<MechanismRun> mechanism;
  if (scene.mechanism) {
    mechanism.emplace(*scene.mechanism, scene.simulation.gravity, sim,
                      restored_mechanism ? &*restored_mechanism : nullptr);
  }
  const long long total_steps = planned_steps(scene, built);
  if (sim.step_index() >= total_steps) {
    throw SceneError(scene.file + ": simulation.end_time: " +
                     (o.restart.empty() ? std::string("the run would have no step (end_time ") +
                                              std::to_string(built.end_time) + " s, time step " +
                                              std::to_string(built.time_step) + " s)"
                                        : "the checkpoint is already at t = " +
                                              std::to_string(sim.time()) + " s") +
                     "; raise end_time");
  }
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

  if (mechanism) mechanism->open_output(o.out);
  const auto wall_start = std::chrono::steady_clock::now();
  auto timed_start = wall_start;
  auto frame = [&] {
    ScopedPhase phase(sim.timers().output);
    writer.write_frame(sim);
  };
  const std::filesystem::path checkpoints = std::filesystem::path(o.out) / "checkpoint";
  auto checkpoint = [&](const char* name) {
    ScopedPhase phase(sim.timers().output);
    std::filesystem::create_directories(checkpoints);
    write_checkpoint((checkpoints / name).string(), sim.save_state(), digest, physics,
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

// clod validate: the checks of clod run, without running.
void validate_scene(const std::string& path, const std::vector<std::string>& sets) {
  const SceneSpec scene = load_scene(path, sets);
  BuiltScene built = build_scene(scene);
  built.simulation->initialize();
  const long long steps = planned_steps(scene, built);
  if (steps < 1) {
    throw SceneError(scene.file + ": simulation.end_time: the run would have no step (end_time " +
                     std::to_string(built.end_time) + " s, time step " +
                     std::to_string(built.time_step) + " s); raise end_time");
  }
  std::printf(
      "%s: valid; %zu particles, %zu materials, %zu walls; time step %.4g s "
      "(%.1f %% of the Rayleigh time %.4g s), %lld steps\n",
      scene.file.c_str(), built.simulation->particles().size(), scene.materials.size(),
      scene.walls.size(), built.time_step, 100.0 * built.time_step / built.rayleigh_time,
      built.rayleigh_time, steps);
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
  run->add_flag("--overwrite", options->overwrite, "Replace an earlier run in --out");
  run->add_flag("--allow-scene-change", options->allow_scene_change,
                "With --restart: continue even if the scene differs from the checkpoint's in "
                "more than end_time and output");
  run->add_flag("--quiet,-q", options->quiet, "No progress output");
  run->callback([options] { run_scene(*options); });
}

void register_validate_command(CLI::App& app) {
  auto scene_path = std::make_shared<std::string>();
  auto sets = std::make_shared<std::vector<std::string>>();
  CLI::App* validate = app.add_subcommand(
      "validate", "Check a scene, calibration or hole-forming experiment file without running it");
  validate->add_option("scene", *scene_path, "Scene, calibration or experiment file (YAML)")
      ->required();
  validate->add_option("--set", *sets, "Override an entry: KEY.PATH=VALUE (repeatable)");
  validate->callback([scene_path, sets] {
    if (!validate_other_kind(*scene_path, *sets)) validate_scene(*scene_path, *sets);
  });
}

}  // namespace clod
