#pragma once
// The fuzz targets: one function per reader of the user's files, fed arbitrary bytes.
//
// Each returns normally when the reader accepts the bytes or refuses them with an InputError
// (exit 2, a message for the user). Anything else escapes: another exception (a raw library
// message, an internal error), a crash, a sanitizer report, an allocation over libFuzzer's
// limit. The same functions run under libFuzzer (fuzz_main.cpp, clang) and in the normal test
// suite, which replays the committed corpora through them (tests/fuzz, any compiler).
#include <span>
#include <string_view>

namespace clod::fuzz {

/// A scene's YAML text, read as `clod run` and `clod validate` read it (not built).
void scene(std::string_view bytes);
/// An STL file, ASCII or binary, read and topology-checked as a scene's mesh is.
void stl(std::string_view bytes);
/// A particle CSV (a saved bed), read as a scene's `csv:` source is.
void particle_csv(std::string_view bytes);
/// A checkpoint, as read by `clod run --restart`: once as given (its checksum almost never
/// matches a mutation) and once with the checksum recomputed, so that mutations reach the
/// payload's reader.
void checkpoint(std::string_view bytes);
/// A table for `clod doe analyze`: parsed, its columns read as numbers, and a linear model
/// fitted when the table allows one.
void doe_table(std::string_view bytes);

struct Target {
  const char* name;  ///< also the folder of its seed corpus, fuzz/corpus/<name>
  void (*run)(std::string_view bytes);
};

/// Every target, in a fixed order.
std::span<const Target> targets();

}  // namespace clod::fuzz
