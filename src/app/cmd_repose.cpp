// clod repose RUNDIR|STATE.csv: the angle of repose of a settled pile (analysis/repose_angle).
// This file does the I/O around the measurement: reading particles.csv, printing the table or
// the JSON object, and handing the profiles to tools/plot_repose.py for the picture.
#include "app/cmd_repose.hpp"
#include "io/tool_scripts.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "analysis/repose_angle.hpp"
#include "io/json_text.hpp"
#include "io/particle_csv.hpp"
#include "io/scene_error.hpp"

namespace fs = std::filesystem;

namespace clod {

namespace {

struct ReposeArgs {
  std::string path;
  int directions = 4;
  double first_azimuth = 0.0;
  std::vector<double> fit_range{0.2, 0.8};
  double bin_width = 0.0;
  double strip_half_width = 0.0;
  double apex_fraction = 0.25;
  double min_pile_fraction = ReposeOptions{}.min_pile_fraction;
  std::optional<double> plate_z;
  std::vector<double> axis;
  bool json = false;
  std::string plot;
};

struct Pile {
  std::string csv;
  double time = 0.0;
  std::vector<PileSphere> spheres;
};

Pile read_pile(const std::string& path) {
  Pile pile;
  pile.csv = path;
  if (fs::is_directory(path)) {
    pile.csv = (fs::path(path) / "particles.csv").string();
    if (!fs::exists(pile.csv)) {
      throw SceneError(path +
                       ": a run folder must hold particles.csv (or give a CSV file "
                       "with its columns)");
    }
  } else if (!fs::exists(path)) {
    throw SceneError(path + ": no such run folder or file");
  }
  const auto rows = read_particle_csv_last_time(pile.csv);
  pile.time = rows.front().time;
  pile.spheres.reserve(rows.size());
  for (const auto& row : rows) pile.spheres.push_back({row.position, row.radius});
  return pile;
}

ReposeOptions options_from(const ReposeArgs& a) {
  ReposeOptions o;
  o.directions = a.directions;
  o.first_azimuth_deg = a.first_azimuth;
  o.fit_low = a.fit_range.at(0);
  o.fit_high = a.fit_range.at(1);
  o.bin_width = a.bin_width;
  o.strip_half_width = a.strip_half_width;
  o.apex_fraction = a.apex_fraction;
  o.min_pile_fraction = a.min_pile_fraction;
  o.plate_z = a.plate_z;
  if (!a.axis.empty()) o.axis = Vec3{a.axis.at(0), a.axis.at(1), 0.0};
  return o;
}

// The --json object (ordered_json keeps the keys in the order written).
nlohmann::ordered_json summary_json(const Pile& pile, const ReposeResult& r,
                                    const ReposeOptions& o) {
  nlohmann::ordered_json angles = nlohmann::ordered_json::array(),
                         azimuths = nlohmann::ordered_json::array();
  nlohmann::ordered_json per = nlohmann::ordered_json::array();
  for (const auto& d : r.directions) {
    angles.push_back(d.angle_deg);
    azimuths.push_back(d.azimuth_deg);
    per.push_back({{"azimuth", d.azimuth_deg},
                   {"angle", d.angle_deg},
                   {"angle_se", d.angle_se_deg},
                   {"slope", d.slope},
                   {"intercept", d.intercept},
                   {"r_min", d.r_min},
                   {"r_max", d.r_max},
                   {"points", d.points_used},
                   {"rms", d.rms},
                   {"extent", d.extent}});
  }
  return {{"source", pile.csv},
          {"time", pile.time},
          {"mean_angle", r.summary.mean},
          {"angles", angles},
          {"spread", r.summary.spread},
          {"min_angle", r.summary.min},
          {"max_angle", r.summary.max},
          {"directions", r.directions.size()},
          {"azimuths", azimuths},
          {"pile_height", r.pile_height},
          {"pile_radius", r.pile_radius},
          {"particles_used", r.pile.size()},
          {"particles_ignored", pile.spheres.size() - r.pile.size()},
          {"axis", {r.axis.x, r.axis.y}},
          {"plate_z", r.plate_z},
          {"fit_range", {o.fit_low, o.fit_high}},
          {"bin_width", r.bin_width},
          {"strip_half_width", r.strip_half_width},
          {"per_direction", per}};
}

// snprintf into a std::string, so that the table goes through std::cout like the JSON.
template <class... Args>
std::string format_line(const char* pattern, Args... args) {
  char buffer[512];
  std::snprintf(buffer, sizeof buffer, pattern, args...);
  return buffer;
}

void print_table(const Pile& pile, const ReposeResult& r) {
  std::cout << format_line(
                   "%s (t = %g s): pile of %zu particles (%zu ignored), height %.2f mm, "
                   "radius %.2f mm\n",
                   pile.csv.c_str(), pile.time, r.pile.size(), pile.spheres.size() - r.pile.size(),
                   1e3 * r.pile_height, 1e3 * r.pile_radius)
            << format_line("axis (%.2f, %.2f) mm, plate z = %.2f mm\n", 1e3 * r.axis.x,
                           1e3 * r.axis.y, 1e3 * r.plate_z)
            << format_line("%9s %11s %10s %8s %7s %17s %9s\n", "direction", "azimuth deg",
                           "angle deg", "+- deg", "points", "fitted r mm", "rms mm");
  for (std::size_t k = 0; k < r.directions.size(); ++k) {
    const auto& d = r.directions[k];
    std::cout << format_line("%9zu %11.1f %10.2f %8.2f %7zu %8.1f-%-8.1f %9.2f\n", k + 1,
                             d.azimuth_deg, d.angle_deg, d.angle_se_deg, d.points_used,
                             1e3 * d.r_min, 1e3 * d.r_max, 1e3 * d.rms);
  }
  std::cout << format_line(
      "angle of repose %.2f deg, spread %.2f deg (std over %zu "
      "directions), min %.2f, max %.2f\n",
      r.summary.mean, r.summary.spread, r.directions.size(), r.summary.min, r.summary.max);
}

// The data the plot script draws: particles (pile and ignored), axis, and every profile.
nlohmann::ordered_json plot_json(const Pile& pile, const ReposeResult& r, const ReposeOptions& o) {
  nlohmann::ordered_json j = summary_json(pile, r, o);
  std::vector<char> in_pile(pile.spheres.size(), 0);
  for (const std::size_t i : r.pile) in_pile[i] = 1;
  auto columns = [&](bool want) {
    std::vector<double> x, y, z, rad;
    for (std::size_t i = 0; i < pile.spheres.size(); ++i) {
      if ((in_pile[i] != 0) != want) continue;
      x.push_back(pile.spheres[i].centre.x);
      y.push_back(pile.spheres[i].centre.y);
      z.push_back(pile.spheres[i].centre.z);
      rad.push_back(pile.spheres[i].radius);
    }
    return nlohmann::ordered_json{{"x", x}, {"y", y}, {"z", z}, {"r", rad}};
  };
  j["particles"] = columns(true);
  j["ignored"] = columns(false);
  for (std::size_t k = 0; k < r.directions.size(); ++k) {
    std::vector<double> pr, ph;
    std::vector<bool> used;
    for (const auto& p : r.directions[k].profile) {
      pr.push_back(p.r);
      ph.push_back(p.h);
      used.push_back(p.used);
    }
    j["per_direction"][k]["profile"] = {{"r", pr}, {"h", ph}, {"used", used}};
  }
  return j;
}

void write_plot(const Pile& pile, const ReposeResult& r, const ReposeOptions& o,
                const std::string& png) {
  const std::string script = find_tool_script("plot_repose.py", "--plot");
  const fs::path data =
      fs::temp_directory_path() / ("clod_repose_" + std::to_string(::getpid()) + "_profiles.json");
  {
    std::ofstream out(data);
    out << json_text(plot_json(pile, r, o));
    if (!out) throw SceneError(data.string() + ": cannot write the plot data");
  }
  const std::string command = shell_quote(python_interpreter()) + " " + shell_quote(script) + " " +
                              shell_quote(data.string()) + " " + shell_quote(png) +
                              " 1>&2";  // stdout is for the table or the JSON
  const int status = std::system(command.c_str());
  fs::remove(data);
  if (status != 0) {
    throw SceneError("--plot: " + command +
                     " failed; it needs python3 with matplotlib (Debian: python3-matplotlib; "
                     "set CLOD_PYTHON to choose the interpreter)");
  }
}

void run_repose(const ReposeArgs& a) {
  const Pile pile = read_pile(a.path);
  const ReposeOptions o = options_from(a);
  const ReposeResult r = measure_repose_angle(pile.spheres, o);
  if (!a.plot.empty()) write_plot(pile, r, o, a.plot);
  if (a.json) {
    nlohmann::ordered_json j = summary_json(pile, r, o);
    if (!a.plot.empty()) j["plot"] = a.plot;
    std::cout << json_text(j, 2) << '\n';
  } else {
    print_table(pile, r);
    if (!a.plot.empty()) std::cout << "picture: " << a.plot << '\n';
  }
}

}  // namespace

void register_repose_command(CLI::App& app) {
  auto a = std::make_shared<ReposeArgs>();
  CLI::App* cmd = app.add_subcommand(
      "repose", "Angle of repose of the settled pile in a run folder or particles CSV file");
  cmd->add_option("path", a->path,
                  "Run folder (its particles.csv) or a CSV file with the columns of "
                  "particles.csv; the last time in it is measured")
      ->required();
  cmd->add_option("--directions", a->directions,
                  "Number of azimuthal directions, 4 to 3600 (the study's 4; e.g. 8 or 36 for the "
                  "spread)")
      ->capture_default_str();
  cmd->add_option("--first-azimuth", a->first_azimuth,
                  "Azimuth of direction 1 in degrees, from +x towards +y")
      ->capture_default_str();
  cmd->add_option("--fit-range", a->fit_range,
                  "Flank fit between these fractions of the pile height")
      ->expected(2)
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--bin-width", a->bin_width,
                  "Radial bin of the profile [m]; default the mean particle diameter");
  cmd->add_option("--strip-half-width", a->strip_half_width,
                  "Half-width of each direction's vertical cut [m]; default 1.5 mean diameters");
  cmd->add_option("--apex-fraction", a->apex_fraction,
                  "Axis: x-y centroid of the particles in this top fraction of the height")
      ->capture_default_str();
  cmd->add_option("--min-pile-fraction", a->min_pile_fraction,
                  "Refuse a pile holding a smaller share of the file's particles (soil held up "
                  "in the funnel); 0 accepts any")
      ->capture_default_str();
  cmd->add_option("--plate-z", a->plate_z,
                  "Plate height [m]; default the lowest particle bottom of the pile");
  cmd->add_option("--axis", a->axis, "Pile axis x,y [m]; default found from the apex")
      ->expected(2)
      ->delimiter(',');
  cmd->add_flag("--json", a->json, "Print one JSON object (mean_angle, angles, spread, ...)");
  cmd->add_option("--plot", a->plot, "Write a PNG of the profiles and their fitted lines");
  cmd->callback([a] { run_repose(*a); });
}

}  // namespace clod
