#pragma once
// Files that appear whole or not at all: written under a temporary name, then renamed.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace clod {

/// A file written piece by piece that appears whole or not at all: the pieces go to a
/// temporary in the same folder, which commit() renames to the path. Without commit() (an
/// exception on the way) the temporary is removed and an existing file at the path is kept.
/// For large outputs (checkpoints) that should not be assembled in memory first.
class AtomicFile {
 public:
  /// Throws InputError when the file cannot be created.
  explicit AtomicFile(std::filesystem::path path);
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile();
  void write(std::string_view bytes) {
    out_.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }
  /// Flushes and renames; throws InternalError when writing failed (disk full).
  void commit();

 private:
  std::filesystem::path path_, temporary_;
  std::ofstream out_;
  bool committed_ = false;
};

/// Writes `content` to `path` atomically (same folder temporary + rename). Throws InputError
/// when the file cannot be created, InternalError when writing it fails (disk full).
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

/// create_directories, with an InputError naming the folder and `option` (e.g. "--out") and the
/// system's reason instead of std::filesystem's text.
void create_folder(const std::filesystem::path& dir, const std::string& option);

/// Stable 64-bit FNV-1a digest of a text, as 16 hex digits (scene digests in run.json).
std::string fnv1a_digest(std::string_view text);

/// The same digest, of a text given in pieces.
class Fnv1a {
 public:
  void add(std::string_view bytes) {
    for (unsigned char c : bytes) {
      hash_ ^= c;
      hash_ *= 1099511628211ULL;
    }
  }
  std::string hex() const;  ///< 16 hex digits

 private:
  std::uint64_t hash_ = 14695981039346656037ULL;
};

}  // namespace clod
