#pragma once
// The clod executable run from a test as a user runs it, in a shell, and what it wrote: for the
// tests of commands, exit codes and output folders.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace clod::test {

/// What a command did: its exit status (-1 if it did not exit normally), stdout and stderr.
struct CommandResult {
  int code = 0;
  std::string out, err;
};

/// A whole file's bytes ("" if it cannot be read).
inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Runs `command` in a shell, its stdout and stderr sent to the two files and read back.
inline CommandResult run_shell(const std::string& command, const std::filesystem::path& out,
                               const std::filesystem::path& err) {
  const std::string full = command + " > " + out.string() + " 2> " + err.string();
  const int status = std::system(full.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_text(out), read_text(err)};
}

}  // namespace clod::test
