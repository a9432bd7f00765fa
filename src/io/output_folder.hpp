#pragma once
// The output folder of `clod run --out DIR`. Without --overwrite, or when DIR does not exist
// yet, the run writes into DIR itself. `--overwrite` of an existing DIR writes the new run into
// a sibling, DIR.new-PID, and puts it in place of DIR only once it has started (commit()): DIR
// is renamed to DIR.old-PID, DIR.new-PID to DIR, what the old folder holds beside Clod's own
// files (a log, the caller's files) is moved into the new one, and the rest is deleted. A run
// that fails before commit() leaves DIR byte for byte as it was, and no sibling behind.
#include <filesystem>
#include <string>

namespace clod {

/// Whether `name` is one of the entries a run writes into its folder (scene.yaml, particles.csv,
/// particles.pvd, particles/, forces.csv, section.csv, mechanism.csv, run.json, checkpoint/):
/// those --overwrite replaces; everything else in the folder is kept.
bool is_run_entry(const std::string& name);

/// The checks of OutputFolder's constructor, touching nothing: throws RefusedError (exit 3) if
/// `dir` holds an earlier run (run.json) and `overwrite` is false, InputError (exit 2) if `dir`
/// is not a folder, or, with `overwrite`, is a mount point or holds the working directory.
void check_output_folder(const std::filesystem::path& dir, bool overwrite);

class OutputFolder {
 public:
  /// Checks as check_output_folder, then creates the folder the run writes into: `dir`, or the
  /// sibling `dir`.new-PID when `overwrite` and `dir` exists. Throws InputError when it cannot be
  /// created (then nothing was written).
  OutputFolder(std::filesystem::path dir, bool overwrite);
  /// Removes the sibling of a run that was never committed.
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  /// Where the run writes now: the sibling until commit(), then `dir`.
  const std::filesystem::path& dir() const { return staged_ ? staging_ : dir_; }
  /// Whether the run is written into a sibling that commit() has not swapped in yet.
  bool staged() const { return staged_; }
  /// Puts the sibling in place of `dir` (see the file comment); nothing when not staged. Throws
  /// InternalError if the folders cannot be renamed; then `dir` is as it was.
  void commit();

 private:
  std::filesystem::path dir_;      ///< as given (--out)
  std::filesystem::path target_;   ///< `dir` with symbolic links resolved: what is replaced
  std::filesystem::path staging_;  ///< the sibling the new run is written into
  bool staged_ = false;
};

}  // namespace clod
