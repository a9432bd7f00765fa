#include "calibrate/batch.hpp"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>

#include "calibrate/scene_keys.hpp"
#include "io/atomic_file.hpp"
#include "io/json_text.hpp"

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

namespace clod::calibrate {

json PointRecord::to_json() const {
  json values_json = json::object();
  for (const auto& [name, v] : values) values_json[name] = v;
  json j = {{"stage", stage},
            {"number", number},
            {"status", ok ? "ok" : "failed"},
            {"angle", ok ? json(angle) : json()},
            {"failure", failure},
            {"failure_kind", failure_kind},
            {"values", values_json},
            {"overrides", overrides},
            {"seed", seed},
            {"measure_digest", measure_digest},
            {"rank", rank},
            {"wall_seconds", wall_seconds},
            {"attempts", attempts},
            {"measurement", measurement}};
  return j;
}

PointRecord PointRecord::from_json(const json& j) {
  PointRecord r;
  r.stage = j.at("stage").get<std::string>();
  r.number = j.at("number").get<int>();
  r.ok = j.at("status").get<std::string>() == "ok";
  if (r.ok) r.angle = j.at("angle").get<double>();
  r.failure = j.value("failure", "");
  r.failure_kind = j.value("failure_kind", "");
  for (const auto& [name, v] : j.at("values").items()) r.values.emplace_back(name, v.get<double>());
  r.overrides = j.at("overrides").get<std::vector<std::string>>();
  r.seed = j.at("seed").get<std::uint64_t>();
  r.measure_digest = j.value("measure_digest", "");
  r.rank = j.value("rank", 0);
  r.wall_seconds = j.value("wall_seconds", 0.0);
  r.attempts = j.value("attempts", json::array());
  r.measurement = j.value("measurement", json());
  return r;
}

fs::path point_dir(const fs::path& stage_dir, int number) {
  char name[32];
  std::snprintf(name, sizeof name, "point-%02d", number);
  return stage_dir / name;
}

std::string measure_digest(const ReposeOptions& o) {
  std::ostringstream s;
  s.precision(17);
  s << o.directions << ' ' << o.first_azimuth_deg << ' ' << o.fit_low << ' ' << o.fit_high << ' '
    << o.bin_width << ' ' << o.strip_half_width << ' ' << o.link_gap << ' ' << o.apex_fraction
    << ' ' << o.min_pile_fraction;
  return "fnv1a64:" + fnv1a_digest(s.str());
}

namespace {

std::optional<PointRecord> read_record(const fs::path& dir) {
  std::ifstream in(dir / "point.json");
  if (!in) return std::nullopt;
  try {
    return PointRecord::from_json(json::parse(in));
  } catch (const std::exception&) {
    return std::nullopt;  // a damaged record: the point is run again
  }
}

void write_record(const fs::path& dir, const PointRecord& r) {
  write_file_atomically(dir / "point.json", json_text(r.to_json(), 2) + "\n");
}

enum class Action { skip, remeasure, run };

Action action_for(const PlannedPoint& p, const std::optional<PointRecord>& r, const BatchOptions& o,
                  const std::string& digest) {
  if (!r || r->overrides != p.overrides || r->seed != p.seed) return Action::run;
  const bool measurable = r->ok || r->failure_kind == "measure";
  if (measurable && r->measure_digest != digest) return Action::remeasure;
  if (!r->ok && o.retry_failed) return Action::run;
  return Action::skip;
}

std::string label(const PlannedPoint& p, std::size_t total) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "[%s %02d/%02zu]", p.stage.c_str(), p.number, total);
  return buffer;
}

// Measures into the record: ok and angle, or a measurement failure.
void measure_into(PointRecord& r, PointRunner& runner, const PointJob& job, const BatchOptions& o,
                  const std::string& digest) {
  const Measurement m = runner.measure(job, o.measure);
  r.measure_digest = digest;
  r.measurement = m.details;
  r.ok = m.ok;
  r.angle = m.ok ? m.angle : 0.0;
  r.failure = m.ok ? "" : "no measurable pile: " + m.error;
  r.failure_kind = m.ok ? "" : "measure";
}

PointJob job_for(const PlannedPoint& p, const fs::path& dir, int attempt) {
  PointJob job;
  job.stage = p.stage;
  job.number = p.number;
  job.dir = dir;
  job.values = p.values;
  job.attempt = attempt;
  job.seed = attempt == 1 ? p.seed : p.seed + kRetrySeedOffset;
  job.overrides = p.overrides;
  job.overrides.push_back("simulation.seed=" + std::to_string(job.seed));
  return job;
}

// One attempt: simulate, then measure a run that finished without a clog.
void attempt_point(PointRecord& r, PointRunner& runner, const PointJob& job, const BatchOptions& o,
                   const std::string& digest) {
  const RunOutcome run = runner.simulate(job);
  r.wall_seconds += run.wall_seconds;
  json a = {{"attempt", job.attempt},
            {"seed", job.seed},
            {"exit_code", run.exit_code},
            {"stop_reason", run.stop_reason},
            {"wall_seconds", run.wall_seconds},
            {"error", run.error},
            {"run", run.record}};
  r.attempts.push_back(a);
  if (!run.finished) {
    r.ok = false;
    r.failure = "clod run failed (exit status " + std::to_string(run.exit_code) + "): " + run.error;
    r.failure_kind = "run";
  } else if (run.stop_reason == "clogged") {
    r.ok = false;
    r.failure = "the funnel clogged: " + run.error;
    r.failure_kind = "clogged";
  } else {
    measure_into(r, runner, job, o, digest);
  }
}

}  // namespace

StageCounts run_points(const std::vector<PlannedPoint>& points, const fs::path& stage_dir,
                       PointRunner& runner, const BatchOptions& o) {
  const std::string digest = measure_digest(o.measure);
  struct Todo {
    const PlannedPoint* point;
    Action action;
  };
  std::vector<Todo> todo;
  StageCounts counts;
  for (const PlannedPoint& p : points) {
    if ((p.number - 1) % o.ranks != o.rank) continue;
    const Action a = action_for(p, read_record(point_dir(stage_dir, p.number)), o, digest);
    if (a == Action::skip) {
      ++counts.skipped;
    } else {
      todo.push_back({&p, a});
    }
  }
  std::mutex lock;
  auto log = [&](const std::string& line) {
    const std::lock_guard<std::mutex> guard(lock);
    if (o.log) o.log(line);
  };
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t i = next++; i < todo.size(); i = next++) {
      const PlannedPoint& p = *todo[i].point;
      const fs::path dir = point_dir(stage_dir, p.number);
      const std::string name = label(p, points.size());
      try {
        if (todo[i].action == Action::remeasure) {
          PointRecord r = *read_record(dir);
          measure_into(r, runner, job_for(p, dir, static_cast<int>(r.attempts.size())), o, digest);
          write_record(dir, r);
          log(name + " measured again (other measurement options): " +
              (r.ok ? format_value(std::round(r.angle * 100) / 100) + " deg" : r.failure));
          const std::lock_guard<std::mutex> guard(lock);
          ++counts.remeasured;
          continue;
        }
        fs::create_directories(dir);
        fs::remove(dir / "point.json");  // an interrupted point must not look finished
        PointRecord r;
        r.stage = p.stage;
        r.number = p.number;
        r.overrides = p.overrides;
        r.seed = p.seed;
        r.values = p.values;
        r.rank = o.rank;
        attempt_point(r, runner, job_for(p, dir, 1), o, digest);
        const bool retried = !r.ok && o.retry;
        if (retried) {
          log(name + " failed: " + r.failure + "; retrying with seed " +
              std::to_string(p.seed + kRetrySeedOffset));
          attempt_point(r, runner, job_for(p, dir, 2), o, digest);
        }
        write_record(dir, r);
        char wall[32];
        std::snprintf(wall, sizeof wall, "%.0f s", r.wall_seconds);
        log(name + " " +
            (r.ok ? format_value(std::round(r.angle * 100) / 100) + " deg"
                  : "FAILED: " + r.failure) +
            " (" + wall + ")");
        const std::lock_guard<std::mutex> guard(lock);
        ++counts.ran;
        counts.retried += retried ? 1 : 0;
        counts.failed += r.ok ? 0 : 1;
      } catch (const std::exception& e) {
        // A point that cannot even be recorded (disk full, ...) must not stop the others.
        log(name + " FAILED: " + e.what());
        const std::lock_guard<std::mutex> guard(lock);
        ++counts.failed;
      }
    }
  };
  const int threads = std::max(1, std::min<int>(o.jobs, static_cast<int>(todo.size())));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  return counts;
}

std::vector<PointRecord> load_records(const std::vector<PlannedPoint>& points,
                                      const fs::path& stage_dir) {
  std::vector<PointRecord> out;
  for (const PlannedPoint& p : points) {
    std::optional<PointRecord> r = read_record(point_dir(stage_dir, p.number));
    if (!r || r->overrides != p.overrides || r->seed != p.seed) {
      PointRecord missing;
      missing.stage = p.stage;
      missing.number = p.number;
      missing.overrides = p.overrides;
      missing.seed = p.seed;
      missing.values = p.values;
      missing.failure = "no record of this point (it did not run)";
      missing.failure_kind = "missing";
      r = missing;
    }
    out.push_back(*r);
  }
  return out;
}

}  // namespace clod::calibrate
