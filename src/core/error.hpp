#pragma once
// Clod's error policy. Every failure a user can meet is one of four kinds, thrown where it is
// found and turned into an exit code in one place (run_command_line, src/app/exit_status.cpp):
//
//   0  success
//   1  ResultError    the computation ran but its result failed
//   2  InputError     bad input or usage (a scene, a table, a mesh, an option)
//   3  RefusedError   refused, to protect existing data
//   4  InternalError  a fault of Clod itself or of the machine (out of memory, disk full)
//
// The messages are for the user: they name the file, the line and the key where there is one,
// and what to do. A library's own text (yaml-cpp's, std::stoul's, std::vector's) is translated
// where it is caught; what still escapes is reported as an internal error.
// Header-only, so that every module (the DOE library included) can throw them.
#include <stdexcept>
#include <string>
#include <utility>

namespace clod {

enum ExitCode : int {
  kExitSuccess = 0,
  kExitResultFailed = 1,
  kExitBadInput = 2,
  kExitRefused = 3,
  kExitInternal = 4,
};

/// "file:line: key: message" (line omitted when unknown, i.e. <= 0; key when empty).
inline std::string located_message(const std::string& file, int line, const std::string& key,
                                   const std::string& message) {
  std::string out = file;
  if (line > 0) out += ":" + std::to_string(line);
  if (!out.empty()) out += ": ";
  if (!key.empty()) out += key + ": ";
  return out + message;
}

/// The user's input is wrong: exit 2. Carries the file, line and key when it has them.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
  InputError(std::string file, int line, std::string key, const std::string& message)
      : std::runtime_error(located_message(file, line, key, message)),
        file_(std::move(file)),
        line_(line),
        key_(std::move(key)) {}

  const std::string& file() const { return file_; }  ///< "" when not known
  int line() const { return line_; }                 ///< 1-based; 0 when not known
  const std::string& key() const { return key_; }    ///< dotted path; "" when not known

 private:
  std::string file_;
  int line_ = 0;
  std::string key_;
};

/// The computation ran but its result failed (a confirmation outside tolerance, a calibration
/// stopped for want of measurable points, a run whose state became NaN): exit 1.
class ResultError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Refused to protect existing data (an earlier run in --out without --overwrite): exit 3.
class RefusedError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A broken invariant of Clod (a bug to report) or a failure of the machine: exit 4.
class InternalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Ends the command with `code` without printing anything: for an MPI rank whose error, the same
/// on every rank, rank 0 reports.
struct QuietExit {
  ExitCode code;
};

}  // namespace clod
