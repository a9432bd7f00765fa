#pragma once
// Progress of a long run on stderr: a live bar on a terminal, plain periodic lines otherwise.
#include <chrono>
#include <cstddef>
#include <string>

namespace clod {

class Progress {
 public:
  Progress(double end_time, bool quiet);
  /// Cheap to call every step; draws at most a few times per second.
  void update(double time, std::int64_t steps, std::size_t particles);
  void finish();

 private:
  double end_time_;
  bool quiet_, terminal_;
  std::chrono::steady_clock::time_point start_, last_draw_;
  std::int64_t last_steps_ = 0;
  double next_plain_fraction_ = 0.1;
};

}  // namespace clod
