#include <filesystem>
#include <string>

#include "core/error.hpp"
#include "harness.hpp"
#include "io/scene_spec.hpp"
#include "scratch.hpp"

namespace clod::fuzz {

namespace {

// The scene's folder holds the files the seed scenes name, so that their paths resolve and
// the loader goes on past them (it checks that a particle CSV, an STL or an MJCF file exists,
// and reads a motion table).
const ScratchFolder& scene_folder() {
  static const ScratchFolder folder("scene");
  static const bool written = [] {
    folder.write("bed.csv", "time,id,x,y,z,radius,material\n0,0,0,0,0.01,0.005,soil\n");
    folder.write("tool.stl", "solid t\nendsolid t\n");
    folder.write("motion.csv", "t,x,y,z\n0,0,0,0\n1,0,0,-0.01\n");
    folder.write("mechanism.xml", "<mujoco/>\n");
    return true;
  }();
  static_cast<void>(written);
  return folder;
}

}  // namespace

void scene(std::string_view bytes) {
  const std::string file = (scene_folder().path() / "scene.yaml").string();
  try {
    parse_scene(std::string(bytes), file);
  } catch (const InputError&) {
  } catch (const std::filesystem::filesystem_error&) {
    // A path the file system refuses (too long, say): run_command_line reports it with its
    // reason and exit 2, as bad input.
  }
}

}  // namespace clod::fuzz
