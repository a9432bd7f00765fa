#pragma once
// clod validate FILE for the files that are not scenes: a calibration file (it has factors:)
// or a hole-forming experiment (bed:, devices:), each checked as clod calibrate or clod
// holeform checks it before its first run, without running anything.
#include <string>
#include <vector>

namespace clod {

enum class InputFileKind { kScene, kCalibration, kExperiment };

/// What a YAML file is by its top-level keys; a file that is no YAML mapping reads as a scene,
/// so that the scene reader says what is wrong with it.
InputFileKind input_file_kind(const std::string& path);

/// Checks a calibration or experiment file and prints what it found; false, doing nothing, for a
/// scene (the caller validates it). Throws InputError as the file's own command would.
bool validate_other_kind(const std::string& path, const std::vector<std::string>& sets);

}  // namespace clod
