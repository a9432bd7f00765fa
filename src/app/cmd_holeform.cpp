// clod holeform EXPERIMENT.yaml --out DIR [--device NAME|all]: the study's
// hole-forming comparison. Builds the layered bed once (DIR/bed, reused while it is there),
// then per device writes the seeder's MJCF model and the pass scene (DIR/DEVICE/seeder.xml,
// pass.yaml), runs the pass with `clod run` (DIR/DEVICE/), measures it (metrics.json) and
// writes the comparison (DIR/metrics.json, DIR/comparison.md) and the report (clod report).
// A pass whose run finished with the same pass scene is not run again.
#include "app/cmd_holeform.hpp"

#include <omp.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "analysis/bulk_density.hpp"
#include "analysis/hole_metrics.hpp"
#include "app/cmd_report.hpp"
#include "core/error.hpp"
#include "geometry/stl.hpp"
#include "holeform/bed_scene.hpp"
#include "holeform/comparison.hpp"
#include "holeform/duckbill.hpp"
#include "holeform/experiment.hpp"
#include "holeform/pass_metrics.hpp"
#include "holeform/pass_scene.hpp"
#include "holeform/sensitivity.hpp"
#include "io/atomic_file.hpp"
#include "io/json_text.hpp"
#include "io/particle_csv.hpp"
#include "io/scene_error.hpp"
#include "io/scene_spec.hpp"
#include "io/tool_scripts.hpp"
#include "version.hpp"

#ifdef CLOD_HAVE_DOE
#include "doe/factorial.hpp"
#include "doe/plackett_burman.hpp"
#endif

namespace fs = std::filesystem;

namespace clod {

namespace {

struct HoleformArgs {
  std::string experiment;
  std::string out;
  std::string device = "all";
  std::vector<std::string> sets;
  std::string bed;
  int threads = 0;
  bool report = true;
  bool bed_only = false;
  int replicates = 0;  ///< 0: the experiment's `replicates`
  bool sensitivity = false;
  std::vector<std::string> factors;  ///< KEY=LOW:HIGH; empty: the default unknowns
};

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool finished_run(const fs::path& dir) {
  if (!fs::exists(dir / "run.json")) return false;
  try {
    const auto j = nlohmann::json::parse(read_text(dir / "run.json"));
    return j.value("status", "") == "finished";
  } catch (const std::exception&) {
    return false;
  }
}

void run_clod(const std::string& scene, const fs::path& out, int threads, const fs::path& log,
              const fs::path& restart = {}, const std::vector<std::string>& sets = {}) {
  std::string command = shell_quote(clod_executable()) + " run " + shell_quote(scene) + " --out " +
                        shell_quote(out.string()) + " --overwrite -q";
  if (threads > 0) command += " -j " + std::to_string(threads);
  if (!restart.empty()) command += " --restart " + shell_quote(restart.string());
  for (const std::string& set : sets) command += " --set " + shell_quote(set);
  command += " > " + shell_quote(log.string()) + " 2>&1";
  const auto start = std::chrono::steady_clock::now();
  const int status = std::system(command.c_str());
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (status != 0) {
    // The pass ends the way its run did: a failed result, a bad scene, a fault.
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : kExitInternal;
    const std::string message = "clod run " + scene + " failed (exit " + std::to_string(code) +
                                "); see " + log.string() + ":\n" + read_text(log);
    if (code == kExitResultFailed) throw ResultError(message);
    if (code == kExitBadInput) throw InputError(message);
    if (code == kExitRefused) throw RefusedError(message);
    throw InternalError(message);
  }
  std::printf("  done in %.0f s (%s)\n", seconds, out.c_str());
  std::fflush(stdout);
}

// Builds the bed in OUT/bed. A full-size bed takes hours, so a build that was interrupted
// (`may_resume`: the bed scene is the one it was started with) continues from its latest
// checkpoint. That checkpoint is first copied to OUT/bed-resume.ckpt, because the restarted run
// replaces the folder it lies in as soon as it starts, before it has written a checkpoint of its
// own; the copy is the one to resume from if the restart is interrupted in between.
void build_bed(const std::string& bed_scene, const fs::path& out, int threads, bool may_resume,
               const std::vector<std::string>& sets) {
  const fs::path bed_dir = out / "bed";
  const fs::path resume = out / "bed-resume.ckpt";
  const fs::path latest = bed_dir / "checkpoint" / "latest.ckpt";
  if (!may_resume) {
    fs::remove(resume);
  } else if (fs::is_regular_file(latest)) {
    const fs::path partial = out / "bed-resume.ckpt.part";
    fs::copy_file(latest, partial, fs::copy_options::overwrite_existing);
    fs::rename(partial, resume);
  }
  fs::create_directories(bed_dir);
  if (fs::is_regular_file(resume)) {
    std::printf("clod holeform: resuming the bed (%s) from its checkpoint %s ...\n",
                bed_scene.c_str(), resume.c_str());
    std::fflush(stdout);
    try {
      run_clod(bed_scene, bed_dir, threads, out / "bed.log", resume, sets);
    } catch (const std::exception&) {
      std::fprintf(stderr,
                   "clod holeform: the bed was being resumed from %s; to build it anew "
                   "instead, remove that file and %s\n",
                   resume.c_str(), bed_dir.c_str());
      throw;
    }
  } else {
    std::printf("clod holeform: building the bed (%s) ...\n", bed_scene.c_str());
    std::fflush(stdout);
    run_clod(bed_scene, bed_dir, threads, out / "bed.log", {}, sets);
  }
  fs::remove(resume);
}

// The bed's bulk density, with each particle's density from the bed scene's materials.
BulkDensity bed_bulk_density(const std::string& bed_scene, const std::vector<CsvParticle>& rows) {
  std::map<std::string, double> density_of;
  for (const Material& m : load_scene(bed_scene).materials) density_of[m.name] = m.density;
  std::vector<DensitySphere> spheres;
  spheres.reserve(rows.size());
  for (const CsvParticle& r : rows) {
    const auto it = density_of.find(r.material);
    spheres.push_back({r.position, r.radius, it == density_of.end() ? 0.0 : it->second});
  }
  return measure_bulk_density(spheres);
}

std::vector<BedParticle> to_bed(const std::vector<CsvParticle>& rows) {
  std::vector<BedParticle> bed;
  bed.reserve(rows.size());
  for (const CsvParticle& r : rows) bed.push_back({r.id, r.position, r.velocity, r.radius, r.tag});
  return bed;
}

// One replicate in OUT: its bed (the bed scene with `bed_sets`, e.g. another seed) and a pass per
// device; writes OUT/metrics.json and OUT/comparison.md and returns the metrics. Nothing of it
// is run again that has finished with the same inputs.
nlohmann::json run_replicate(const HoleformArgs& a, const HoleformExperiment& x,
                             const std::vector<const HoleformDevice*>& devices, int threads,
                             const fs::path& out, const std::vector<std::string>& bed_sets) {
  fs::create_directories(out);

  // The bed scene: the experiment's, or that scene resized to the experiment's bin (written
  // beside the bed, so that a changed bin builds a new bed).
  std::string bed_scene = x.bed_scene;
  bool bed_scene_changed = false;
  const fs::path resized = out / "bed.yaml";
  if (x.bin.resizes()) {
    const std::string text = resized_bed_scene(x.bed_scene, x.bin, x.file);
    bed_scene = resized.string();
    bed_scene_changed = !fs::exists(resized) || read_text(resized) != text;
    if (bed_scene_changed) write_file_atomically(resized, text);
  } else if (fs::exists(resized)) {
    // The bed there was built in a bin the experiment no longer asks for.
    fs::remove(resized);
    bed_scene_changed = true;
  }

  // The bed, built once and shared by every device.
  std::string bed_csv = a.bed;
  if (bed_csv.empty()) {
    const fs::path bed_dir = out / "bed";
    bed_csv = (bed_dir / "particles.csv").string();
    if (finished_run(bed_dir) && !bed_scene_changed) {
      std::printf("clod holeform: reusing the bed in %s\n", bed_dir.c_str());
    } else {
      build_bed(bed_scene, out, threads, !bed_scene_changed, bed_sets);
    }
  }
  if (a.bed_only) {
    std::printf("clod holeform: the bed is in %s (--bed-only: no passes)\n", bed_csv.c_str());
    return {};
  }
  BedInfo bed = describe_bed(bed_scene, bed_csv);
  const std::vector<CsvParticle> bed_rows = read_particle_csv_last_time(bed.csv);
  const std::vector<BedParticle> settled = to_bed(bed_rows);
  bed.surface = bed_surface_height(settled);
  const BulkDensity density = bed_bulk_density(bed_scene, bed_rows);
  const Vec3 hole{0.5 * (bed.bin_min.x + bed.bin_max.x), 0.5 * (bed.bin_min.y + bed.bin_max.y),
                  bed.surface};
  SeederLayout layout;
  try {
    layout = layout_seeder(x.seeder, bed.surface, hole);
  } catch (const std::invalid_argument& e) {
    throw SceneError(x.file + ": " + e.what());
  }
  // Per device: the seeder with its own envelope and when the whole punch (not only the axis
  // point at its tip) meets the soil. All passes share one span, from the earliest contact to
  // the latest, so that every device's times sit on one clock and none starts in the soil;
  // over all the experiment's devices, so that running one (--device) gives it the same pass.
  struct DevicePass {
    const HoleformDevice* device;
    SeederParams seeder;
    SeederLayout layout;
  };
  std::vector<DevicePass> passes;
  double first = layout.enter_time, last = layout.exit_time;
  for (const HoleformDevice& d : x.devices) {
    const HoleformDevice* device = &d;
    DevicePass pass{device, seeder_for_device(x.seeder, *device), {}};
    try {
      pass.layout = layout_seeder(pass.seeder, bed.surface, hole);
    } catch (const std::invalid_argument& e) {
      throw SceneError(x.file + ": devices: " + device->name + ": " + e.what());
    }
    const SoilContact contact = punch_soil_contact(pass.seeder, pass.layout, device->mesh.vertices);
    pass.layout.contact_enter_time = contact.enter;
    pass.layout.contact_exit_time = contact.exit;
    first = std::min(first, contact.enter);
    last = std::max(last, contact.exit);
    passes.push_back(pass);
  }
  const double start = std::max(0.0, first - x.seeder.lead_time);
  const double end = last + x.seeder.after_exit;
  set_span(x.seeder, layout, start, end);
  for (DevicePass& pass : passes) set_span(pass.seeder, pass.layout, start, end);
  std::printf(
      "  bed: %zu particles, surface at %.1f mm; the tip enters the soil at %.3f s, is lowest at "
      "%.3f s, leaves at %.3f s (simulated %.3f-%.3f s)\n",
      settled.size(), 1e3 * bed.surface, layout.enter_time, x.seeder.bottom_time, layout.exit_time,
      layout.start_time, layout.end_time);

  // The blank pass: the bed run as long without the seeder, once per bed. Its end state is where
  // the soil would be without a tool; a bed that is not quite at rest creeps meanwhile, and the
  // disturbance is measured from there (docs/holeform.md).
  const fs::path blank_dir = out / "blank";
  {
    const DevicePass& first_pass = passes.front();
    const std::string blank =
        blank_scene_yaml(pass_scene_yaml(x, bed, *first_pass.device, first_pass.seeder,
                                         first_pass.layout, "seeder.xml", blank_dir.string()));
    const bool same = fs::exists(blank_dir / "blank.yaml") &&
                      read_text(blank_dir / "blank.yaml") == blank && finished_run(blank_dir);
    if (same) {
      std::printf("clod holeform: blank pass already done\n");
    } else {
      fs::create_directories(blank_dir);
      write_file_atomically(blank_dir / "blank.yaml", blank);
      std::printf("clod holeform: the blank pass (the bed without the seeder) ...\n");
      std::fflush(stdout);
      run_clod((blank_dir / "blank.yaml").string(), blank_dir, threads, out / "blank.log");
    }
  }
  // Over the blank's own frames: a pass numbers the bed's particles afresh.
  const BedCreep creep = measure_blank_creep(blank_dir.string(), x.analysis.displacement_threshold);
  std::printf(
      "  the bed's own creep over the pass: median %.2f mm, 90th percentile %.2f mm; %.1f %% of "
      "the particles move more than the %.1f mm disturbance threshold without any tool\n",
      1e3 * creep.median, 1e3 * creep.p90, 100.0 * creep.fraction_over,
      1e3 * x.analysis.displacement_threshold);
  if (creep.fraction_over > 0.01) {
    std::printf(
        "warning: the bed is not at rest: without any tool %.0f %% of it moves more than the "
        "disturbance threshold during a pass, so the disturbed zone and the layer mixing "
        "measure that creep as much as the device (docs/holeform.md, \"A bed that creeps\")\n",
        100.0 * creep.fraction_over);
  }

  nlohmann::json all;
  all["clod_version"] = kVersion;
  all["git_revision"] = kGitRevision;
  all["experiment"] = x.file;
  all["bed"] = {{"scene", bed_scene},
                {"bin",
                 {{"min", {bed.bin_min.x, bed.bin_min.y, bed.bin_min.z}},
                  {"max", {bed.bin_max.x, bed.bin_max.y, bed.bin_max.z}}}},
                {"csv", bed.csv},
                {"particles", settled.size()},
                {"surface", bed.surface},
                {"bulk_density", density.bulk_density},
                {"solid_fraction", density.solid_fraction},
                {"particle_density", density.particle_density},
                {"study_field_density", 1370.0},
                {"creep",
                 {{"median", creep.median},
                  {"p90", creep.p90},
                  {"fraction_over_threshold", creep.fraction_over},
                  {"blank", "blank"}}}};
  std::printf(
      "  bed bulk density %.0f kg/m^3 (solid fraction %.3f of %.0f kg/m^3 particles; the study's "
      "field soil: 1370 kg/m^3)\n",
      density.bulk_density, density.solid_fraction, density.particle_density);
  all["layout"] = {{"root_radius", layout.root_radius},
                   {"rolling_radius", layout.rolling_radius},
                   {"omega", layout.omega},
                   {"hole_centre", {hole.x, hole.y, hole.z}},
                   {"enter_time", layout.enter_time},
                   {"exit_time", layout.exit_time},
                   {"start_time", layout.start_time},
                   {"end_time", layout.end_time}};
  if (fs::exists(out / "metrics.json")) {  // keep the devices measured before
    try {
      const auto before = nlohmann::json::parse(read_text(out / "metrics.json"));
      if (before.contains("devices")) all["devices"] = before["devices"];
    } catch (const std::exception&) {
    }
  }
  for (const DevicePass& pass : passes) {
    if (std::find(devices.begin(), devices.end(), pass.device) == devices.end()) continue;
    const HoleformDevice* device = pass.device;
    const SeederParams& seeder = pass.seeder;
    const SeederLayout& device_layout = pass.layout;
    const fs::path dir = out / device->name;
    fs::create_directories(dir);
    // The files a pass reads besides its scene: an STL device's punch (in the punch frame,
    // exact ASCII), or the duckbill's two halves, so that the folder records what ran and a
    // changed shape counts as a changed input.
    std::map<std::string, std::string> meshes;
    std::optional<MassProperties> jaw_inertia;
    if (seeder.jaw.model == JawModel::half) {
      const DuckbillHalves halves = split_duckbill(device->mesh, seeder);
      meshes[kPassFixedHalfStl] =
          format_stl(halves.fixed, {StlFormat::ascii, 1.0, device->name + " fixed half"});
      meshes[kPassJawHalfStl] =
          format_stl(halves.jaw, {StlFormat::ascii, 1.0, device->name + " jaw"});
      jaw_inertia = halves.inertia;
    } else if (!device->punch) {
      meshes[kPassPunchStl] = format_stl(device->mesh, {StlFormat::ascii, 1.0, device->name});
    }
    const std::string mjcf =
        seeder_mjcf(seeder, device_layout, jaw_inertia ? &*jaw_inertia : nullptr);
    const std::string scene =
        pass_scene_yaml(x, bed, *device, seeder, device_layout, "seeder.xml", dir.string());
    bool same_inputs = fs::exists(dir / "pass.yaml") && read_text(dir / "pass.yaml") == scene &&
                       read_text(dir / "seeder.xml") == mjcf;
    for (const auto& [file, text] : meshes) {
      same_inputs = same_inputs && fs::exists(dir / file) && read_text(dir / file) == text;
    }
    if (same_inputs && finished_run(dir)) {
      std::printf("clod holeform: %s: pass already done, measuring it again\n",
                  device->name.c_str());
    } else {
      write_file_atomically(dir / "seeder.xml", mjcf);
      for (const auto& [file, text] : meshes) write_file_atomically(dir / file, text);
      write_file_atomically(dir / "pass.yaml", scene);
      std::printf("clod holeform: %s: running the pass ...\n", device->name.c_str());
      std::fflush(stdout);
      run_clod((dir / "pass.yaml").string(), dir, threads, dir / "run.log");
    }
    nlohmann::json m = measure_pass(dir.string(), *device, x, device_layout, blank_dir.string());
    for (const auto& [what, key] : {std::pair{"disturbed zone", m["disturbance"]["reaches"]},
                                    std::pair{"hole", m["surface"]["hole"]["reaches"]}}) {
      if (key.empty()) continue;
      std::string walls;
      for (const auto& w : key) walls += (walls.empty() ? "" : ", ") + w.get<std::string>();
      std::printf(
          "warning: %s: the %s reaches the bin's %s: the bin confines it there, so its measures "
          "are the bin's as much as the device's (a deeper or larger bin: bin: in the "
          "experiment)\n",
          device->name.c_str(), what, walls.c_str());
    }
    write_file_atomically(dir / "metrics.json", json_text(m, 2) + "\n");
    all["devices"][device->name] = m;
  }
  write_file_atomically(out / "metrics.json", json_text(all, 2) + "\n");
  write_file_atomically(out / "comparison.md", comparison_table({all["devices"]}));
  return all;
}

std::vector<const HoleformDevice*> chosen_devices(const HoleformExperiment& x,
                                                  const std::string& device) {
  std::vector<const HoleformDevice*> devices;
  for (const HoleformDevice& d : x.devices)
    if (device == "all" || device == d.name) devices.push_back(&d);
  if (devices.empty()) find_device(x, device, "--device");  // throws, listing the names
  return devices;
}

// The sensitivity verdicts of OUT/sensitivity (null if it has none yet).
nlohmann::json sensitivity_of(const fs::path& out) {
  const fs::path file = out / "sensitivity" / "sensitivity.json";
  if (!fs::exists(file)) return nullptr;
  try {
    return nlohmann::json::parse(read_text(file)).at("verdicts");
  } catch (const std::exception&) {
    return nullptr;
  }
}

void print_sensitivity(const nlohmann::json& verdicts, const std::string& where) {
  std::printf("Sensitivity to the unknowns (%s):\n", where.c_str());
  for (const auto& v : verdicts) {
    std::printf("- %s (%s): %s\n", v["metric"].get<std::string>().c_str(),
                v["claim"].get<std::string>().c_str(), v["verdict"].get<std::string>().c_str());
  }
}

// --sensitivity: a two-level screening design over the unknowns, every point one comparison of
// the devices over the experiment's bed (OUT/bed), in OUT/sensitivity/point-K; the verdicts in
// OUT/sensitivity/sensitivity.json and .md. Finished points are not run again.
void run_sensitivity(const HoleformArgs& a, const HoleformExperiment& x, int threads) {
#ifndef CLOD_HAVE_DOE
  (void)a, (void)x, (void)threads;
  throw InputError("--sensitivity: this clod was built without the design module (CLOD_WITH_DOE)");
#else
  std::vector<SensitivityFactor> factors;
  for (const std::string& f : a.factors) {
    try {
      factors.push_back(parse_sensitivity_factor(f));
    } catch (const std::invalid_argument& e) {
      throw InputError(std::string("--factor ") + e.what());
    }
  }
  if (factors.empty()) factors = default_sensitivity_factors();
  const fs::path out(a.out);
  std::string bed_csv = a.bed;
  if (bed_csv.empty()) {  // the experiment's own bed, built or reused as a plain run would
    HoleformArgs bed_only = a;
    bed_only.bed_only = true;
    run_replicate(bed_only, x, chosen_devices(x, a.device), threads, out, {});
    bed_csv = (out / "bed" / "particles.csv").string();
  }
  std::vector<std::string> names;
  for (const SensitivityFactor& f : factors) names.push_back(f.key);
  // The smallest two-level design that gives every main effect: a full factorial for up to two
  // unknowns, else Plackett-Burman (8 runs for the default five).
  const int k = static_cast<int>(factors.size());
  const doe::Design design =
      k <= 2 ? doe::full_factorial(k, names) : doe::plackett_burman(k, 0, names);
  const fs::path dir = out / "sensitivity";
  fs::create_directories(dir);
  std::vector<std::vector<double> > coded;
  std::vector<nlohmann::json> orderings;
  nlohmann::json points = nlohmann::json::array();
  std::printf("clod holeform: sensitivity, a %d-run %s design over %zu unknowns\n", design.runs(),
              design.kind.c_str(), factors.size());
  for (int p = 0; p < design.runs(); ++p) {
    std::vector<double> row;
    for (int j = 0; j < design.factor_count(); ++j) row.push_back(design.coded(p, j));
    coded.push_back(row);
    const std::vector<std::string> overrides = point_overrides(factors, row);
    const std::string folder = "point-" + std::to_string(p + 1);
    nlohmann::json point = {{"folder", folder}, {"overrides", overrides}};
    std::string text;
    for (const std::string& o : overrides) text += " " + o;
    std::printf("clod holeform: sensitivity point %d of %d:%s\n", p + 1, design.runs(),
                text.c_str());
    std::fflush(stdout);
    try {
      std::vector<std::string> sets = a.sets;
      sets.insert(sets.end(), overrides.begin(), overrides.end());
      const HoleformExperiment xp = load_holeform_experiment(a.experiment, sets);
      HoleformArgs pa = a;
      pa.bed = bed_csv;
      const nlohmann::json all =
          run_replicate(pa, xp, chosen_devices(xp, a.device), threads, dir / folder, {});
      orderings.push_back(study_orderings({all["devices"]}));
      point["orderings"] = orderings.back();
    } catch (const std::exception& e) {
      // A point the set-up cannot make (a layout out of range, a failed pass) is reported and
      // left out of the verdicts, not fatal to the others.
      std::fprintf(stderr, "clod holeform: sensitivity point %d failed: %s\n", p + 1, e.what());
      orderings.emplace_back(nullptr);
      point["error"] = e.what();
    }
    points.push_back(point);
  }
  nlohmann::json f = nlohmann::json::array();
  for (const SensitivityFactor& x_f : factors)
    f.push_back({{"key", x_f.key}, {"low", x_f.low}, {"high", x_f.high}});
  const nlohmann::json verdicts = sensitivity_verdicts(factors, coded, orderings);
  const nlohmann::json record = {{"clod_version", kVersion},
                                 {"git_revision", kGitRevision},
                                 {"experiment", x.file},
                                 {"design", design.kind},
                                 {"factors", f},
                                 {"coded", coded},
                                 {"points", points},
                                 {"verdicts", verdicts}};
  write_file_atomically(dir / "sensitivity.json", json_text(record, 2) + "\n");
  std::string md = "# Sensitivity of the study's orderings to the unknowns\n\n" +
                   std::to_string(design.runs()) + "-run " + design.kind +
                   " design; every point "
                   "one pass per device over the bed " +
                   bed_csv + ".\n\n| point |";
  for (const SensitivityFactor& x_f : factors) md += " " + x_f.key + " |";
  md += "\n|---|";
  for (std::size_t j = 0; j < factors.size(); ++j) md += "---:|";
  md += "\n";
  for (int p = 0; p < design.runs(); ++p) {
    md += "| " + std::to_string(p + 1) + (points[p].contains("error") ? " (failed)" : "") + " |";
    for (const auto& o : points[p]["overrides"]) {
      const std::string text = o.get<std::string>();
      md += " " + text.substr(text.find('=') + 1) + " |";
    }
    md += "\n";
  }
  md += "\n## Verdicts\n\n";
  for (const auto& v : verdicts) {
    md += "- " + v["metric"].get<std::string>() + " (" + v["claim"].get<std::string>() +
          "): " + v["verdict"].get<std::string>() + "\n";
  }
  write_file_atomically(dir / "sensitivity.md", md);
  print_sensitivity(verdicts, (dir / "sensitivity.md").string());
#endif
}

void run_holeform(const HoleformArgs& a) {
  const HoleformExperiment x = load_holeform_experiment(a.experiment, a.sets);
  const std::vector<const HoleformDevice*> devices = chosen_devices(x, a.device);
  const int threads = a.threads > 0 ? a.threads : x.threads;
  if (a.sensitivity) {
    run_sensitivity(a, x, threads);
    return;
  }
  const int replicates = a.replicates > 0 ? a.replicates : x.replicates;
  if (replicates > 1 && !a.bed.empty()) {
    throw InputError("--bed " + a.bed + " with " + std::to_string(replicates) +
                     " replicates: each replicate is a bed of its own seed; give --bed or "
                     "--replicates, not both");
  }
  const fs::path out(a.out);
  // Replicate 1 is the experiment folder itself, with the bed scene's seed, so that a single
  // run is the first replicate of a later --replicates N; replicate K (K > 1) is
  // OUT/replicate-K, with its bed's seed K - 1 above the bed scene's.
  std::vector<nlohmann::json> all;
  std::vector<ReplicateMetrics> by_replicate;
  nlohmann::json folders = nlohmann::json::array(), seeds = nlohmann::json::array();
  std::uint64_t seed = 0;  // the bed scene's, read once replicate 1 has checked that scene
  for (int k = 1; k <= replicates; ++k) {
    const std::string folder = k == 1 ? "." : "replicate-" + std::to_string(k);
    std::vector<std::string> bed_sets;
    if (k > 1) bed_sets.push_back("simulation.seed=" + std::to_string(seed + k - 1));
    if (replicates > 1) {
      std::printf("clod holeform: replicate %d of %d (%s)\n", k, replicates,
                  (out / folder).c_str());
      std::fflush(stdout);
    }
    all.push_back(run_replicate(a, x, devices, threads, k == 1 ? out : out / folder, bed_sets));
    if (k == 1) seed = load_scene(x.bed_scene).simulation.seed;
    if (a.bed_only) continue;
    by_replicate.push_back(all.back()["devices"]);
    folders.push_back(folder);
    seeds.push_back(seed + k - 1);
  }
  if (a.bed_only) return;
  nlohmann::json& summary = all.front();
  summary["replicates"] = {{"count", replicates}, {"folders", folders}, {"bed_seeds", seeds}};
  summary["orderings"] = study_orderings(by_replicate);
  const nlohmann::json sensitivity = sensitivity_of(out);
  if (!sensitivity.is_null()) summary["sensitivity"] = sensitivity;
  write_file_atomically(out / "metrics.json", json_text(summary, 2) + "\n");
  const std::string table = comparison_table(by_replicate);
  write_file_atomically(out / "comparison.md", table);
  std::printf("\n%s\n", table.c_str());
  const std::vector<std::string> lines = orderings_lines(summary["orderings"]);
  if (!lines.empty()) std::printf("The study's orderings:\n");
  for (const std::string& line : lines) std::printf("- %s\n", line.c_str());
  if (!sensitivity.is_null()) {
    print_sensitivity(sensitivity, (out / "sensitivity" / "sensitivity.md").string());
  } else if (!lines.empty()) {
    std::printf(
        "Sensitivity to the unknowns: not run yet (clod holeform %s --out %s "
        "--sensitivity)\n",
        a.experiment.c_str(), a.out.c_str());
  }
  if (a.report) {
    write_holeform_report(out.string());
    std::printf("report: %s\n", (out / "report.md").c_str());
  }
}

}  // namespace

void register_holeform_command(CLI::App& app) {
  auto a = std::make_shared<HoleformArgs>();
  CLI::App* c = app.add_subcommand(
      "holeform", "Hole-forming comparison: seeder with jaw over a layered soil bed (MuJoCo)");
  c->add_option("experiment", a->experiment, "Experiment file (scenes/holeform/*.yaml)")
      ->required();
  c->add_option("--out,-o", a->out, "Output folder")->required();
  c->add_option("--device", a->device,
                "One device of the file's devices: list by its name, or all (default)");
  c->add_option("--set", a->sets, "Override an experiment entry: KEY.PATH=VALUE (repeatable)");
  c->add_option("--bed", a->bed, "Use this settled bed (particles.csv) instead of building one");
  c->add_option("--threads,-j", a->threads, "OpenMP threads per pass (default: all cores)")
      ->check(CLI::Range(0, 4096));
  c->add_flag("!--no-report", a->report, "Skip the figures and report.md");
  c->add_option("--replicates", a->replicates,
                "Beds of N seeds, each passed by every device; metrics as mean ± sd (default: "
                "the experiment's replicates, 1)")
      ->check(CLI::Range(1, 1000));
  c->add_flag("--sensitivity", a->sensitivity,
              "Run the devices over a screening design of the unknowns (seeder and jaw) and "
              "say which orderings survive them (OUT/sensitivity)");
  c->add_option("--factor", a->factors,
                "With --sensitivity: an unknown KEY=LOW:HIGH (repeatable; default: insertion "
                "depth, tip radius, forward speed, slip, jaw pre-tension)");
  c->add_flag("--bed-only", a->bed_only,
              "Build the bed (or resume an interrupted build) and stop before the passes");
  c->callback([a] {
    try {
      run_holeform(*a);
    } catch (const std::invalid_argument& e) {
      // The bed and layout measures name what they lack; here it comes from the experiment.
      throw InputError(a->experiment + ": " + e.what());
    }
  });
}

}  // namespace clod
