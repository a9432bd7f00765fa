#include "io/checkpoint.hpp"

#include <string>

#include "core/error.hpp"
#include "harness.hpp"
#include "io/atomic_file.hpp"

namespace clod::fuzz {

namespace {

void read(std::string bytes) {
  try {
    parse_checkpoint(std::move(bytes), "fuzz.ckpt");
  } catch (const InputError&) {
  }
}

}  // namespace

void checkpoint(std::string_view bytes) {
  read(std::string(bytes));
  // The checkpoint's last 16 bytes are the FNV-1a digest of the rest (checkpoint.cpp): made
  // to match again, a mutated payload gets past the checksum into the field readers.
  constexpr std::size_t kDigest = 16;
  if (bytes.size() < kDigest) return;
  const std::string_view payload = bytes.substr(0, bytes.size() - kDigest);
  read(std::string(payload) + fnv1a_digest(payload));
}

}  // namespace clod::fuzz
