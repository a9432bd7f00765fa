#pragma once
// Metrics of one finished pass, from its run folder (particles.csv: the bed before and after;
// forces.csv; mechanism.csv; section.csv), as the JSON object of metrics.json. Times are on
// the study's clock (the pass's time + layout.start_time).
#include <nlohmann/json.hpp>

#include <string>

#include "analysis/hole_metrics.hpp"
#include "holeform/experiment.hpp"
#include "holeform/seeder.hpp"

namespace clod {

/// The study's values (Section 3.2) for a device (square, cone, bionic; zeros for any other), for
/// the comparison: max force (N), max particle speed at the jaw-opening event and as the punch
/// leaves (m/s).
struct StudyValues {
  double max_force = 0.0, speed_at_open = 0.0, speed_at_exit = 0.0;
};
StudyValues study_values(const std::string& device);

/// The device itself: its kind and parameters (or STL file), envelope, volume and the part of
/// it within the insertion depth of its tip (geometry/immersion).
nlohmann::json device_json(const HoleformDevice& device, double insertion_depth);

/// The bed's own creep over a blank pass (its particles.csv: the bed before and after, with the
/// ids of the pass runs).
BedCreep measure_blank_creep(const std::string& blank_dir, double threshold);

/// `blank_dir`: a blank pass over the same bed (blank_scene_yaml), whose end state the
/// disturbance and the surface are measured against; empty: against the bed before the pass.
nlohmann::json measure_pass(const std::string& run_dir, const HoleformDevice& device,
                            const HoleformExperiment& x, const SeederLayout& layout,
                            const std::string& blank_dir = {});

}  // namespace clod
