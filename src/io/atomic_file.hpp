#pragma once
// Files that appear whole or not at all: written under a temporary name, then renamed.
#include <filesystem>
#include <string>
#include <string_view>

namespace clod {

/// Writes `content` to `path` atomically (same folder temporary + rename). Throws InputError
/// when the file cannot be created, InternalError when writing it fails (disk full).
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

/// create_directories, with an InputError naming the folder and `option` (e.g. "--out") and the
/// system's reason instead of std::filesystem's text.
void create_folder(const std::filesystem::path& dir, const std::string& option);

/// Stable 64-bit FNV-1a digest of a text, as 16 hex digits (scene digests in run.json).
std::string fnv1a_digest(std::string_view text);

}  // namespace clod
