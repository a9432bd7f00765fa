#include "app/progress.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>

namespace clod {

namespace {
std::string duration_text(double seconds) {
  char buffer[32];
  if (!std::isfinite(seconds)) return "--";
  const long s = static_cast<long>(seconds + 0.5);
  if (s >= 3600) {
    std::snprintf(buffer, sizeof buffer, "%ldh%02ldm", s / 3600, (s / 60) % 60);
  } else {
    std::snprintf(buffer, sizeof buffer, "%ldm%02lds", s / 60, s % 60);
  }
  return buffer;
}
}  // namespace

Progress::Progress(double end_time, bool quiet)
    : end_time_(end_time),
      quiet_(quiet),
      terminal_(::isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

void Progress::update(double time, std::int64_t steps, std::size_t particles) {
  if (quiet_ || (steps & 63) != 0) return;
  const auto now = std::chrono::steady_clock::now();
  const double since_draw = std::chrono::duration<double>(now - last_draw_).count();
  const double fraction = std::min(1.0, time / end_time_);
  const bool plain_due = !terminal_ && (fraction >= next_plain_fraction_ || since_draw > 60.0);
  if (terminal_ ? since_draw < 0.25 : !plain_due) return;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double rate = static_cast<double>(steps - last_steps_) / std::max(since_draw, 1e-9);
  const double eta = fraction > 0.0 ? elapsed * (1.0 - fraction) / fraction : INFINITY;
  if (terminal_) {
    const int width = 30;
    const int filled = static_cast<int>(fraction * width);
    std::fprintf(stderr, "\r[%.*s%*s] %5.1f%%  t=%.4g s  N=%zu  %.0f steps/s  ETA %s   ", filled,
                 "##############################", width - filled, "", 100.0 * fraction, time,
                 particles, rate, duration_text(eta).c_str());
  } else {
    std::fprintf(stderr, "progress %5.1f%%  t=%.4g s  N=%zu  %.0f steps/s  elapsed %s  ETA %s\n",
                 100.0 * fraction, time, particles, rate, duration_text(elapsed).c_str(),
                 duration_text(eta).c_str());
    while (next_plain_fraction_ <= fraction) next_plain_fraction_ += 0.1;
  }
  std::fflush(stderr);
  last_draw_ = now;
  last_steps_ = steps;
}

void Progress::finish() {
  if (!quiet_ && terminal_) std::fprintf(stderr, "\n");
}

}  // namespace clod
