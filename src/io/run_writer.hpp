#pragma once
// The output folder of one run: scene.yaml (resolved copy), particles.csv, VTK frames with a
// .pvd series, and run.json. Frames and run.json are written atomically.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "io/output_folder.hpp"
#include "io/vtk_writer.hpp"
#include "solver/simulation.hpp"

namespace clod {

struct RunWriterOptions {
  bool particles_csv = true;
  bool vtk = false;
  bool forces_csv = true;          ///< only written when the scene has meshes
  bool forces_with_frames = true;  ///< false: forces.csv rows only from write_forces()
  bool vtk_with_frames = true;     ///< false: VTK frames only from write_vtk_frame()
  bool section = false;  ///< DIR/section.csv, frames of the particles in [section_min, max]
  Vec3 section_min, section_max;
};

class RunWriter {
 public:
  /// Creates the folder and writes scene.yaml. Refuses a folder that already holds a run unless
  /// `overwrite`: then the run is written into a sibling folder that commit() puts in place of
  /// `dir` (OutputFolder), and a run that fails before commit() leaves `dir` as it was.
  RunWriter(std::filesystem::path dir, const std::string& resolved_scene, RunWriterOptions options,
            std::vector<std::string> material_names, bool overwrite);

  /// The run has started (its first state is written): it replaces the earlier run in `dir`,
  /// and dir() is `dir` from now on. Nothing when there was no earlier folder to replace.
  void commit();

  void write_frame(const Simulation& simulation);
  /// Appends the wrench on every mesh to DIR/forces.csv (write_frame does it too, unless
  /// forces_with_frames is off).
  void write_forces(const Simulation& simulation);
  /// Appends the particles inside the section box to DIR/section.csv.
  void write_section(const Simulation& simulation);
  /// Appends the particles (and meshes) as a VTK frame to DIR/particles.pvd (with vtk).
  void write_vtk_frame(const Simulation& simulation);
  /// With meshes, their outline in the section (DIR/section_meshes.csv) at the same times.
  void write_section_meshes(const Simulation& simulation);
  void write_run_json(const nlohmann::json& record) const;
  /// Where the run is written now (a sibling of --out until commit()).
  const std::filesystem::path& dir() const { return dir_; }
  std::size_t frames() const { return frames_; }

 private:
  OutputFolder folder_;  // first: its destructor removes an uncommitted sibling, files closed
  std::filesystem::path dir_;
  RunWriterOptions options_;
  std::vector<std::string> material_names_;
  std::ofstream csv_, forces_, section_, section_meshes_;
  std::vector<PvdEntry> pvd_;
  std::size_t frames_ = 0;
  std::size_t vtk_frames_ = 0;
};

}  // namespace clod
