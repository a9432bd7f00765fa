#pragma once
// The output folder of one run: scene.yaml (resolved copy), particles.csv, VTK frames with a
// .pvd series, and run.json. Frames and run.json are written atomically.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "io/vtk_writer.hpp"
#include "solver/simulation.hpp"

namespace clod {

struct RunWriterOptions {
  bool particles_csv = true;
  bool vtk = false;
  bool forces_csv = true;          ///< only written when the scene has meshes
  bool forces_with_frames = true;  ///< false: forces.csv rows only from write_forces()
  bool section = false;  ///< DIR/section.csv, frames of the particles in [section_min, max]
  Vec3 section_min, section_max;
};

class RunWriter {
 public:
  /// Creates the folder and writes scene.yaml. Refuses a folder that already holds a run unless
  /// `overwrite` (then only Clod's own files are replaced).
  RunWriter(std::filesystem::path dir, const std::string& resolved_scene, RunWriterOptions options,
            std::vector<std::string> material_names, bool overwrite);

  void write_frame(const Simulation& simulation);
  /// Appends the wrench on every mesh to DIR/forces.csv (write_frame does it too, unless
  /// forces_with_frames is off).
  void write_forces(const Simulation& simulation);
  /// Appends the particles inside the section box to DIR/section.csv.
  void write_section(const Simulation& simulation);
  void write_run_json(const nlohmann::json& record) const;
  const std::filesystem::path& dir() const { return dir_; }
  std::size_t frames() const { return frames_; }

 private:
  std::filesystem::path dir_;
  RunWriterOptions options_;
  std::vector<std::string> material_names_;
  std::ofstream csv_, forces_, section_;
  std::vector<PvdEntry> pvd_;
  std::size_t frames_ = 0;
};

/// Throws RefusedError (exit 3) if `dir` holds an earlier run and `overwrite` is false.
void check_output_folder(const std::filesystem::path& dir, bool overwrite);

}  // namespace clod
