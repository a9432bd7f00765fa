#pragma once
// How much memory this process has used, as the kernel counts it, for run.json: the benchmark
// compares codes by peak resident memory, and a user sizing a larger run needs the same figure
// from every run, not only from `/usr/bin/time -v`.
#include <cstdint>

namespace clod {

/// The peak resident set size of this process so far (VmHWM), in bytes; 0 where the system
/// does not say (no /proc).
std::uint64_t peak_resident_bytes();

}  // namespace clod
