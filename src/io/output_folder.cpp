#include "io/output_folder.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <string_view>
#include <system_error>
#include <vector>

#include "core/error.hpp"
#include "io/atomic_file.hpp"

namespace fs = std::filesystem;

namespace clod {

namespace {

constexpr std::array<std::string_view, 10> kRunEntries = {
    "scene.yaml",  "particles.csv",      "particles.pvd", "particles", "forces.csv",
    "section.csv", "section_meshes.csv", "mechanism.csv", "run.json",  "checkpoint"};

/// Whether `inner` is `outer` or lies inside it (both canonical).
bool inside(const fs::path& inner, const fs::path& outer) {
  auto o = outer.begin();
  for (auto i = inner.begin(); o != outer.end(); ++i, ++o) {
    if (i == inner.end() || *i != *o) return false;
  }
  return true;
}

/// A name beside `target` that does not exist yet: TARGET<tag>PID, then TARGET<tag>PID-1, ...
fs::path unused_sibling(const fs::path& target, const std::string& tag) {
  const std::string base = target.filename().string() + tag + std::to_string(::getpid());
  for (int k = 0;; ++k) {
    const fs::path candidate =
        target.parent_path() / (k == 0 ? base : base + "-" + std::to_string(k));
    std::error_code ec;
    if (!fs::exists(fs::symlink_status(candidate, ec))) return candidate;
  }
}

}  // namespace

bool is_run_entry(const std::string& name) {
  return std::find(kRunEntries.begin(), kRunEntries.end(), name) != kRunEntries.end();
}

void check_output_folder(const fs::path& dir, bool overwrite) {
  std::error_code ec;
  const fs::file_status status = fs::status(dir, ec);
  if (!fs::exists(status)) return;  // created by the run (create_folder reports what fails)
  if (!fs::is_directory(status)) {
    throw InputError(dir.string() + ": is not a folder; give another --out");
  }
  if (!overwrite) {
    if (fs::exists(dir / "run.json", ec)) {
      throw RefusedError(dir.string() +
                         ": holds an earlier run (run.json); choose another --out "
                         "or pass --overwrite to replace it");
    }
    return;
  }
  // --overwrite replaces the folder itself (OutputFolder::commit): it must be one that can be
  // renamed within its parent.
  const fs::path target = fs::canonical(dir, ec);
  if (ec) {
    throw InputError(dir.string() + ": cannot read the folder (" + ec.message() +
                     "); give another --out");
  }
  struct stat self {
  }, parent{};
  if (target == target.parent_path() || ::stat(target.c_str(), &self) != 0 ||
      ::stat(target.parent_path().c_str(), &parent) != 0 || self.st_dev != parent.st_dev) {
    throw InputError(dir.string() +
                     ": is a mount point or the root; --overwrite replaces the folder by "
                     "renaming it, which cannot be done there. Give a folder inside it as --out, "
                     "or delete the earlier run yourself");
  }
  const fs::path cwd = fs::canonical(fs::current_path(ec), ec);
  if (!ec && inside(cwd, target)) {
    throw InputError(dir.string() +
                     ": holds the working directory; --overwrite replaces the folder, so run "
                     "clod from outside it");
  }
}

OutputFolder::OutputFolder(fs::path dir, bool overwrite) : dir_(std::move(dir)) {
  check_output_folder(dir_, overwrite);
  std::error_code ec;
  if (!overwrite || !fs::exists(dir_, ec)) {
    create_folder(dir_, "--out");
    return;
  }
  target_ = fs::canonical(dir_);
  for (int k = 0;; ++k) {
    const std::string name = target_.filename().string() + ".new-" + std::to_string(::getpid()) +
                             (k == 0 ? std::string() : "-" + std::to_string(k));
    staging_ = target_.parent_path() / name;
    if (fs::create_directory(staging_, ec)) break;
    if (ec) {
      throw InputError(staging_.string() + ": cannot create the folder (" + ec.message() +
                       "); --overwrite writes the new run beside " + dir_.string() +
                       " before it replaces it, so its parent folder must be writable. Give "
                       "another --out");
    }
  }
  staged_ = true;
}

OutputFolder::~OutputFolder() {
  if (!staged_) return;
  std::error_code ignored;
  fs::remove_all(staging_, ignored);
}

void OutputFolder::commit() {
  if (!staged_) return;
  const fs::path trash = unused_sibling(target_, ".old-");
  std::error_code ec;
  fs::rename(target_, trash, ec);
  if (ec) {
    throw InternalError(dir_.string() + ": cannot move the earlier run aside to " + trash.string() +
                        " (" + ec.message() + "); it is kept as it was, the new run is not");
  }
  fs::rename(staging_, target_, ec);
  if (ec) {
    std::error_code back;
    fs::rename(trash, target_, back);
    throw InternalError(dir_.string() + ": cannot move the new run from " + staging_.string() +
                        " in place (" + ec.message() + "); " +
                        (back ? "the earlier run is in " + trash.string()
                              : std::string("the earlier run is kept as it was")));
  }
  staged_ = false;
  // What the old folder holds beside Clod's own files stays (a log the caller writes into DIR,
  // its inputs): it is moved into the new folder, an open file included (a rename keeps it).
  std::vector<fs::path> entries;
  for (const fs::directory_entry& e : fs::directory_iterator(trash, ec))
    entries.push_back(e.path());
  bool all_moved = !ec;
  for (const fs::path& entry : entries) {
    const std::string name = entry.filename().string();
    if (is_run_entry(name)) continue;
    std::error_code move;
    if (fs::exists(fs::symlink_status(target_ / name, move))) {
      all_moved = false;
      continue;
    }
    fs::rename(entry, target_ / name, move);
    if (move) all_moved = false;
  }
  if (all_moved) {
    fs::remove_all(trash, ec);
    if (ec) {
      std::fprintf(stderr, "note: %s: could not delete the replaced run in %s (%s)\n", dir_.c_str(),
                   trash.c_str(), ec.message().c_str());
    }
    return;
  }
  for (const fs::path& entry : entries) {
    std::error_code ignored;
    if (is_run_entry(entry.filename().string())) fs::remove_all(entry, ignored);
  }
  std::fprintf(stderr,
               "note: %s: replaced; some files of the earlier folder could not be moved into "
               "the new one and are kept in %s\n",
               dir_.c_str(), trash.c_str());
}

}  // namespace clod
