#include "app/cmd_density.hpp"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>

#include "analysis/bulk_density.hpp"
#include "io/json_text.hpp"
#include "io/particle_csv.hpp"
#include "io/scene_error.hpp"
#include "io/scene_spec.hpp"

namespace fs = std::filesystem;

namespace clod {

namespace {

struct DensityArgs {
  std::string path;
  std::optional<double> margin;
  double depth_fraction = 0.8;
  std::optional<double> particle_density;
  bool json = false;
};

void run_density(const DensityArgs& a) {
  std::string csv = a.path;
  std::map<std::string, double> density_of;  // material name -> kg/m^3
  if (fs::is_directory(a.path)) {
    csv = (fs::path(a.path) / "particles.csv").string();
    const fs::path scene = fs::path(a.path) / "scene.yaml";
    if (!a.particle_density && fs::exists(scene)) {
      for (const Material& m : load_scene(scene.string()).materials) density_of[m.name] = m.density;
    }
  }
  if (!fs::is_regular_file(csv)) throw SceneError(csv + ": no such particles file");
  if (a.particle_density && !(*a.particle_density > 0.0)) {
    throw SceneError("--particle-density must be positive (kg/m^3)");
  }
  if (!(a.depth_fraction > 0.0 && a.depth_fraction <= 1.0)) {
    throw SceneError("--depth-fraction must lie in (0, 1]");
  }
  std::vector<DensitySphere> spheres;
  for (const CsvParticle& p : read_particle_csv_last_time(csv)) {
    double rho = a.particle_density.value_or(0.0);
    if (!a.particle_density) {
      const auto it = density_of.find(p.material);
      if (it == density_of.end()) {
        throw SceneError(csv + ": material '" + p.material +
                         "' has no density here; run on the run folder (its scene.yaml) or give "
                         "--particle-density");
      }
      rho = it->second;
    }
    spheres.push_back({p.position, p.radius, rho});
  }
  BulkDensityOptions o;
  o.margin = a.margin;
  o.depth_fraction = a.depth_fraction;
  const BulkDensity d = measure_bulk_density(spheres, o);
  if (a.json) {
    const nlohmann::ordered_json j = {
        {"source", csv},
        {"bulk_density", d.bulk_density},
        {"solid_fraction", d.solid_fraction},
        {"particle_density", d.particle_density},
        {"surface_height", d.surface_height},
        {"floor", d.floor},
        {"depth", d.depth},
        {"sample_min", {d.sample_min.x, d.sample_min.y, d.sample_min.z}},
        {"sample_max", {d.sample_max.x, d.sample_max.y, d.sample_max.z}},
        {"spheres", d.spheres}};
    std::cout << json_text(j, 2) << '\n';
    return;
  }
  char line[256];
  std::snprintf(line, sizeof line,
                "bulk density %.1f kg/m^3 (%.3f g/cm^3), solid fraction %.3f, particle density "
                "%.0f kg/m^3\n",
                d.bulk_density, d.bulk_density / 1000.0, d.solid_fraction, d.particle_density);
  std::cout << line;
  std::snprintf(line, sizeof line,
                "sample: %.1f x %.1f mm, %.1f mm deep from z = %.2f mm (surface %.1f mm above "
                "the floor), %zu particles\n",
                (d.sample_max.x - d.sample_min.x) * 1e3, (d.sample_max.y - d.sample_min.y) * 1e3,
                d.depth * 1e3, d.floor * 1e3, d.surface_height * 1e3, d.spheres);
  std::cout << line;
}

}  // namespace

void register_density_command(CLI::App& app) {
  auto a = std::make_shared<DensityArgs>();
  CLI::App* cmd = app.add_subcommand(
      "density", "Bulk density of a settled bed (a ring-knife sample away from the walls)");
  cmd->add_option("path", a->path, "Run folder (its particles.csv and scene.yaml) or a CSV file")
      ->required();
  cmd->add_option("--margin", a->margin,
                  "Distance kept from the bed's sides [m]; default 5 mean diameters (at most a "
                  "fifth of the narrower side)");
  cmd->add_option("--depth-fraction", a->depth_fraction,
                  "Sample depth as a fraction of the surface height above the floor");
  cmd->add_option("--particle-density", a->particle_density,
                  "Particle (solid) density [kg/m^3]; default the scene's materials");
  cmd->add_flag("--json", a->json, "Print one JSON object");
  cmd->callback([a] {
    try {
      run_density(*a);
    } catch (const std::invalid_argument& e) {
      // measure_bulk_density's preconditions: here they are about the bed the user gave.
      throw InputError(a->path + ": " + e.what());
    }
  });
}

}  // namespace clod
