#pragma once
// The Python plotting scripts in tools/ and how to call them: Clod draws its figures with
// Debian's matplotlib rather than with image code of its own.
#include <string>

namespace clod {

/// tools/NAME: $CLOD_TOOLS_DIR, then the installed helpers relative to the executable
/// (/proc/self/exe; PREFIX/bin/clod finds PREFIX/share/clod/tools), then tools/ in the folders
/// above it (a build folder inside the source tree), then the source tree this was compiled
/// from. Throws SceneError naming `purpose` if it is nowhere.
std::string find_tool_script(const std::string& name, const std::string& purpose);

/// Debian's python3-matplotlib belongs to /usr/bin/python3, which a python3 earlier on PATH
/// (a virtual environment, pyenv) may not see; $CLOD_PYTHON overrides.
std::string python_interpreter();

/// 'text' quoted for /bin/sh.
std::string shell_quote(const std::string& text);

/// The running clod executable (/proc/self/exe), for commands that run clod itself.
std::string clod_executable();

}  // namespace clod
