#pragma once
// The keys of a calibration file (docs/calibration.md), one table per struct
// (io/key_table.hpp): load_calibration reads them from here, so a key left out takes the
// struct's default, and a test checks docs/calibration.md's key table against them.
#include <vector>

#include "calibrate/config.hpp"
#include "io/key_table.hpp"

namespace clod::calibrate {

const KeyTable<CalibrationConfig>& calibration_keys();
const KeyTable<ScaleConfig>& scale_keys();
const KeyTable<Factor>& factor_keys();
const KeyTable<ScreeningConfig>& screening_keys();
const KeyTable<SelectionConfig>& selection_keys();
const KeyTable<SurfaceConfig>& surface_keys();
const KeyTable<TargetConfig>& target_keys();
const KeyTable<ReposeOptions>& measure_keys();

/// The tables as docs/calibration.md lists them (one table, keys with their section).
std::vector<KeyGroup> calibration_key_groups();

}  // namespace clod::calibrate
