#include "io/tool_scripts.hpp"

#include <cstdlib>
#include <filesystem>
#include <vector>

#include "io/scene_error.hpp"

namespace fs = std::filesystem;

namespace clod {

std::string find_tool_script(const std::string& name, const std::string& purpose) {
  std::vector<fs::path> candidates;
  if (const char* dir = std::getenv("CLOD_TOOLS_DIR")) candidates.push_back(fs::path(dir));
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
#ifdef CLOD_BIN_TO_TOOLS
    // Installed: PREFIX/bin/clod beside PREFIX/share/clod/tools (cmake --install).
    candidates.push_back((exe.parent_path() / CLOD_BIN_TO_TOOLS).lexically_normal());
#endif
    // A build folder inside the source tree (build/clod), or a copy of the binary below it.
    fs::path up = exe.parent_path();
    for (int level = 0; level < 5 && up != up.parent_path(); ++level, up = up.parent_path()) {
      candidates.push_back(up / "tools");
    }
  }
#ifdef CLOD_SOURCE_DIR
  candidates.push_back(fs::path(CLOD_SOURCE_DIR) / "tools");  // a build folder elsewhere
#endif
  for (const auto& c : candidates) {
    if (fs::is_regular_file(c / name, ec)) return (c / name).string();
  }
  throw SceneError(purpose + ": tools/" + name +
                   " not found next to the clod executable (PREFIX/share/clod/tools once "
                   "installed); set CLOD_TOOLS_DIR to the folder that holds it");
}

std::string python_interpreter() {
  if (const char* p = std::getenv("CLOD_PYTHON")) return p;
  if (fs::exists("/usr/bin/python3")) return "/usr/bin/python3";
  return "python3";
}

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string clod_executable() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("clod") : exe.string();
}

}  // namespace clod
