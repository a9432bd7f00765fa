#include "holeform/pass_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <variant>

#include "analysis/hole_metrics.hpp"
#include "geometry/immersion.hpp"

namespace clod {

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> f;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) f.push_back(cell);
  return f;
}

/// A number of a CSV field; the error names the file and the line.
double number(const std::string& field, const std::filesystem::path& path, std::size_t line) {
  // strtod, not stod: stod rejects subnormal numbers (1e-321), which a run may write.
  char* end = nullptr;
  const double v = std::strtod(field.c_str(), &end);
  if (!field.empty() && end == field.c_str() + field.size()) return v;
  throw std::runtime_error(path.string() + ":" + std::to_string(line) + ": '" + field +
                           "' is not a number");
}

std::ifstream open_csv(const std::filesystem::path& path, std::vector<std::string>& header) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": missing (did the pass finish?)");
  std::string line;
  std::getline(in, line);
  header = split(line);
  return in;
}

int column(const std::vector<std::string>& header, const std::string& name,
           const std::filesystem::path& path) {
  for (std::size_t k = 0; k < header.size(); ++k) {
    if (header[k] == name) return static_cast<int>(k);
  }
  throw std::runtime_error(path.string() + ": no column '" + name + "'");
}

/// Frames of a particles.csv-layout file, by time.
std::map<double, std::vector<BedParticle>> read_frames(const std::filesystem::path& path) {
  std::vector<std::string> h;
  std::ifstream in = open_csv(path, h);
  const int ct = column(h, "time", path), cid = column(h, "id", path), cx = column(h, "x", path),
            cvx = column(h, "vx", path), cr = column(h, "radius", path),
            ctag = column(h, "tag", path);
  std::map<double, std::vector<BedParticle>> frames;
  std::string line;
  for (std::size_t n = 2; std::getline(in, line); ++n) {
    const auto f = split(line);
    if (f.size() < h.size()) continue;
    const auto at = [&](int c) { return number(f[static_cast<std::size_t>(c)], path, n); };
    BedParticle p;
    p.id = static_cast<std::int64_t>(at(cid));
    p.position = {at(cx), at(cx + 1), at(cx + 2)};
    p.velocity = {at(cvx), at(cvx + 1), at(cvx + 2)};
    p.radius = at(cr);
    p.tag = static_cast<int>(at(ctag));
    frames[at(ct)].push_back(p);
  }
  if (frames.empty()) throw std::runtime_error(path.string() + ": no particle rows");
  return frames;
}

struct Series {
  std::vector<double> t, v;
};

/// |F| per mesh over time from forces.csv.
std::map<std::string, Series> force_series(const std::filesystem::path& path, double offset,
                                           std::map<double, Vec3>& device_sum) {
  std::vector<std::string> h;
  std::ifstream in = open_csv(path, h);
  std::map<std::string, Series> s;
  std::string line;
  for (std::size_t n = 2; std::getline(in, line); ++n) {
    const auto f = split(line);
    if (f.size() < 5) continue;
    const double t = number(f[0], path, n) + offset;
    const Vec3 force{number(f[2], path, n), number(f[3], path, n), number(f[4], path, n)};
    s[f[1]].t.push_back(t);
    s[f[1]].v.push_back(norm(force));
    if (f[1] == "punch0" || f[1] == "jaw0") device_sum[t] += force;
  }
  return s;
}

nlohmann::json peak_json(const Series& s) {
  const PeakValue p = find_peak(s.t, s.v);
  return {{"max", p.value}, {"time", p.time}};
}

/// The section frame nearest to time t (study clock).
const std::vector<BedParticle>& nearest_frame(
    const std::map<double, std::vector<BedParticle>>& frames, double t, double offset, double& at) {
  auto best = frames.begin();
  for (auto it = frames.begin(); it != frames.end(); ++it) {
    if (std::fabs(it->first + offset - t) < std::fabs(best->first + offset - t)) best = it;
  }
  at = best->first + offset;
  return best->second;
}

}  // namespace

StudyValues study_values(const std::string& device) {
  if (device == "square") return {9.50, 0.386, 0.402};
  if (device == "cone") return {7.96, 0.301, 0.349};
  if (device == "bionic") return {7.51, 0.298, 0.306};
  return {};
}

nlohmann::json device_json(const HoleformDevice& device, double insertion_depth) {
  nlohmann::json j;
  if (device.punch) {
    j["kind"] = punch_kind_name(device.punch->kind);
    for (const auto& [key, value] : punch_parameters(*device.punch)) {
      if (const double* v = std::get_if<double>(&value))
        j["parameters"][key] = *v;
      else
        j["parameters"][key] = std::get<std::string>(value);
    }
  } else {
    j["kind"] = "stl";
    j["stl"] = device.stl;
    j["scale"] = device.stl_scale;
  }
  const Vec3 size = bounding_box(device.mesh).size();
  j["envelope"] = {{"length", size.z}, {"width", size.x}, {"thickness", size.y}};
  j["volume"] = signed_volume(device.mesh);
  // The punch in its own frame pushed to the insertion depth: what the soil meets at the bottom.
  const Immersion im = immersion_from_tip(device.mesh, insertion_depth);
  j["immersed"] = {{"depth", insertion_depth},
                   {"volume", im.volume},
                   {"wetted_area", im.wetted_area},
                   {"waterline_area", im.waterline_area},
                   {"frontal_area", im.frontal_area}};
  return j;
}

BedCreep measure_blank_creep(const std::string& blank_dir, double threshold) {
  const auto frames = read_frames(std::filesystem::path(blank_dir) / "particles.csv");
  return measure_creep(frames.begin()->second, frames.rbegin()->second, threshold);
}

nlohmann::json measure_pass(const std::string& run_dir, const HoleformDevice& device,
                            const HoleformExperiment& x, const SeederLayout& layout,
                            const std::string& blank_dir) {
  const std::filesystem::path dir(run_dir);
  const double offset = layout.start_time;
  nlohmann::json m;
  m["device"] = device.name;
  m["shape"] = device_json(device, x.seeder.insertion_depth);
  m["study_device"] = device.study;
  m["clock"] = "study: t = pass time + " + std::to_string(offset) + " s";

  // Mechanism: jaw angle over time, opening and closing from the joint itself.
  std::vector<std::string> h;
  std::ifstream mech = open_csv(dir / "mechanism.csv", h);
  const int cq = column(h, "jaw0_hinge.position", dir / "mechanism.csv");
  // The soil's opening torque about the hinge (older runs have no such column).
  const auto soil_at = std::find(h.begin(), h.end(), "jaw0_hinge.soil");
  const int cs = soil_at == h.end() ? -1 : static_cast<int>(soil_at - h.begin());
  Series jaw, soil_torque;
  std::string line;
  for (std::size_t n = 2; std::getline(mech, line); ++n) {
    const auto f = split(line);
    if (static_cast<int>(f.size()) <= std::max(cq, cs)) continue;
    jaw.t.push_back(number(f[0], dir / "mechanism.csv", n) + offset);
    jaw.v.push_back(number(f[static_cast<std::size_t>(cq)], dir / "mechanism.csv", n));
    if (cs >= 0) {
      soil_torque.t.push_back(jaw.t.back());
      soil_torque.v.push_back(number(f[static_cast<std::size_t>(cs)], dir / "mechanism.csv", n));
    }
  }
  const Crossing c = find_crossings(jaw.t, jaw.v, x.analysis.jaw_open_angle);
  const PeakValue widest = find_peak(jaw.t, jaw.v);
  m["jaw"] = {{"open_threshold_deg", x.analysis.jaw_open_angle / kDeg},
              {"max_angle_deg", widest.value / kDeg},
              {"max_angle_time", widest.time},
              {"opens", c.up ? nlohmann::json(*c.up) : nlohmann::json(nullptr)},
              {"closes", c.down ? nlohmann::json(*c.down) : nlohmann::json(nullptr)},
              {"pretension", x.seeder.jaw.pretension}};
  // The jaw opens once the soil's torque about the hinge exceeds the spring's pre-tension (plus
  // what gravity and the wheel's turning add); its peak, taken while the jaw is shut, is the
  // pre-tension below which this device opens its jaw: the threshold of issue 10's item 2.
  if (!soil_torque.t.empty()) {
    Series shut;
    for (std::size_t k = 0; k < soil_torque.t.size(); ++k) {
      if (c.up && soil_torque.t[k] > *c.up) break;
      shut.t.push_back(soil_torque.t[k]);
      shut.v.push_back(soil_torque.v[k]);
    }
    const PeakValue peak = find_peak(soil_torque.t, soil_torque.v);
    const PeakValue peak_shut = shut.t.empty() ? PeakValue{} : find_peak(shut.t, shut.v);
    const Crossing above = find_crossings(soil_torque.t, soil_torque.v, x.seeder.jaw.pretension);
    m["jaw"]["soil_torque"] = {
        {"max", peak.value},
        {"time", peak.time},
        {"max_while_shut", peak_shut.value},
        {"time_while_shut", peak_shut.time},
        {"exceeds_pretension", above.up ? nlohmann::json(*above.up) : nlohmann::json(nullptr)}};
  }
  m["events"] = {{"tip_enters_soil", layout.enter_time},
                 {"tip_lowest", x.seeder.bottom_time},
                 {"tip_leaves_soil", layout.exit_time},
                 {"punch_enters_soil", layout.contact_enter_time},
                 {"punch_leaves_soil", layout.contact_exit_time}};

  // Forces.
  std::map<double, Vec3> sum;
  const auto forces = force_series(dir / "forces.csv", offset, sum);
  Series device_total;
  for (const auto& [t, f] : sum) {
    device_total.t.push_back(t);
    device_total.v.push_back(norm(f));
  }
  m["force"] = {{"device", peak_json(device_total)},
                {"punch", forces.count("punch0") ? peak_json(forces.at("punch0")) : nullptr},
                {"jaw", forces.count("jaw0") ? peak_json(forces.at("jaw0")) : nullptr}};

  // Particle speeds on the vertical section through the hole at the two events.
  const auto section = read_frames(dir / "section.csv");
  const double open_time = c.up ? *c.up : x.seeder.bottom_time;
  double at_open = 0.0, at_exit = 0.0;
  const auto& frame_open = nearest_frame(section, open_time, offset, at_open);
  const auto& frame_exit = nearest_frame(section, layout.exit_time, offset, at_exit);
  // The soil's speed is that of the particles in the bed; those wholly above the original
  // surface ride on the tool or fly, and are given apart (max_speed_all: every particle).
  const double surface = layout.hole_centre.z;
  const auto speeds = [&](const std::vector<BedParticle>& frame, const char* event, double at) {
    const SpeedSplit split = speeds_by_surface(frame, surface);
    return nlohmann::json{
        {"event", event},
        {"time", at},
        {"max_speed", split.in_bed},
        {"above_surface", {{"max_speed", split.above_surface}, {"count", split.above_count}}},
        {"max_speed_all", max_speed(frame)}};
  };
  m["velocity"] = {
      {"at_jaw_open",
       speeds(frame_open, c.up ? "jaw opens" : "jaw never opened: tip lowest", at_open)},
      {"at_exit", speeds(frame_exit, "tip leaves the soil", at_exit)},
      {"section_half_width", x.output.section_half_width},
      {"surface", surface}};

  // Bed before and after.
  const auto frames = read_frames(dir / "particles.csv");
  const auto& before = frames.begin()->second;
  const auto& after = frames.rbegin()->second;
  // Where the soil would be without the tool: the blank pass's end (the bed creeps), or else
  // the bed as the pass found it.
  std::vector<BedParticle> blank;
  if (!blank_dir.empty()) {
    const auto blank_frames = read_frames(std::filesystem::path(blank_dir) / "particles.csv");
    blank = blank_frames.rbegin()->second;
  }
  const std::vector<BedParticle>& untouched = blank.empty() ? before : blank;
  // Displacements are from the bed before the pass. Not from the blank's end state: a creeping
  // bed's particles ratchet at random, so the pass and the blank part ways everywhere (on the
  // scaled bed a median 3.2 mm between them after a pass, more than the 2.8 mm from before); the
  // blank tells how much of the displacement is creep (bed.creep) instead.
  const DisturbanceMetrics d =
      measure_disturbance(before, after, x.analysis.displacement_threshold);
  m["particles"] = before.size();
  m["disturbance"] = {{"threshold", d.threshold},
                      {"displaced", d.displaced},
                      {"top_view",
                       {{"length", d.top.length},
                        {"width", d.top.width_or_depth},
                        {"area", d.top.area},
                        {"x", {d.top.min_a, d.top.max_a}},
                        {"y", {d.top.min_b, d.top.max_b}}}},
                      {"side_view",
                       {{"length", d.side.length},
                        {"depth", d.side.width_or_depth},
                        {"area", d.side.area},
                        {"x", {d.side.min_a, d.side.max_a}},
                        {"z", {d.side.min_b, d.side.max_b}}}}};
  // Where the bin's floor or walls confine the disturbed zone or the hole, their measures are
  // the bin's as much as the device's: within one mean particle diameter of the bed's extent.
  const BedExtent extent = bed_extent(before);
  double diameter = 0.0;
  for (const BedParticle& p : before) diameter += 2.0 * p.radius;
  diameter /= static_cast<double>(std::max<std::size_t>(1, before.size()));
  m["disturbance"]["reaches"] = boundaries_reached(disturbed_box(d), extent, diameter);
  m["layer_mixing"] = {{"lower_layer_top", d.lower_layer_top},
                       {"upper_into_lower", d.upper_into_lower},
                       {"middle_into_lower", d.middle_into_lower}};
  const SurfaceMetrics s = measure_surface(untouched, after, layout.hole_centre);
  m["surface"] = {{"original", s.surface},
                  {"hole",
                   {{"length", s.hole_length},
                    {"width", s.hole_width},
                    {"depth", s.hole_depth},
                    {"x", {s.hole_min_x, s.hole_max_x}},
                    {"y", {s.hole_min_y, s.hole_max_y}},
                    // the surface grid's cells are two diameters: one cell of margin
                    {"reaches", boundaries_reached(hole_box(s), extent, 4.0 * diameter)}}},
                  {"ridge", {{"height", s.ridge_height}, {"length", s.ridge_length}}}};
  const StudyValues sv = study_values(device.study);
  m["study"] = {{"max_force", sv.max_force},
                {"max_speed_at_jaw_open", sv.speed_at_open},
                {"max_speed_at_exit", sv.speed_at_exit}};
  return m;
}

}  // namespace clod
