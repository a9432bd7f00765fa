#pragma once
// Files that appear whole or not at all: written under a temporary name, then renamed.
#include <filesystem>
#include <string>
#include <string_view>

namespace clod {

/// Writes `content` to `path` atomically (same folder temporary + rename). Throws on failure.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

/// Stable 64-bit FNV-1a digest of a text, as 16 hex digits (scene digests in run.json).
std::string fnv1a_digest(std::string_view text);

}  // namespace clod
