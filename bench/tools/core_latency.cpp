// What a line written by the other core costs on this machine, and how much cache each core has
// to itself: the two facts behind Simulation's ranges per thread (docs/performance.md, "Each
// thread keeps its particles").
//   g++ -O2 -std=c++20 -pthread bench/tools/core_latency.cpp -o /tmp/core_latency
//   /tmp/core_latency pingpong   # one cache line flipped between cores 0 and 1: a round trip
//   /tmp/core_latency one        # pointer chase over 1-128 MiB on core 0: latency per load
//   /tmp/core_latency two        # the same on cores 0 and 1 at once, a buffer each
#include <pthread.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <numeric>
#include <random>
#include <string>
#include <thread>
#include <vector>

namespace {

void pin(int core) {
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(core, &set);
  pthread_setaffinity_np(pthread_self(), sizeof set, &set);
}

/// A random cycle through the cache lines of `bytes`: each load's address is the last load's
/// value, so that the hardware can neither prefetch nor overlap them.
std::vector<std::size_t> cycle(std::size_t bytes, unsigned seed) {
  const std::size_t lines = bytes / 64, stride = 64 / sizeof(std::size_t);
  std::vector<std::size_t> order(lines), next(lines * stride, 0);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::mt19937_64 random(seed);
  std::shuffle(order.begin(), order.end(), random);
  for (std::size_t k = 0; k < lines; ++k) next[order[k] * stride] = order[(k + 1) % lines] * stride;
  return next;
}

double nanoseconds_per_load(const std::vector<std::size_t>& next, std::size_t loads) {
  std::size_t at = 0;
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t k = 0; k < loads; ++k) at = next[at];
  const auto end = std::chrono::steady_clock::now();
  if (at == next.size()) std::puts("");  // keeps the chain from being optimised away
  return std::chrono::duration<double, std::nano>(end - start).count() / static_cast<double>(loads);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "one";
  constexpr std::size_t kLoads = 20'000'000;
  if (mode == "pingpong") {
    std::atomic<int> turn{0};
    constexpr int kRounds = 2'000'000;
    std::thread a([&] {
      pin(0);
      for (int k = 0; k < kRounds; ++k) {
        while (turn.load(std::memory_order_acquire) != 0) {
        }
        turn.store(1, std::memory_order_release);
      }
    });
    std::thread b([&] {
      pin(1);
      const auto start = std::chrono::steady_clock::now();
      for (int k = 0; k < kRounds; ++k) {
        while (turn.load(std::memory_order_acquire) != 1) {
        }
        turn.store(0, std::memory_order_release);
      }
      const auto end = std::chrono::steady_clock::now();
      std::printf("round trip between cores 0 and 1: %.1f ns\n",
                  std::chrono::duration<double, std::nano>(end - start).count() / kRounds);
    });
    a.join();
    b.join();
    return 0;
  }
  for (std::size_t mib : {1, 2, 4, 8, 12, 16, 24, 32, 48, 64, 128}) {
    if (mode == "one") {
      pin(0);
      const std::vector<std::size_t> next = cycle(mib << 20, 1);
      nanoseconds_per_load(next, kLoads / 4);  // warm
      std::printf("%4zu MiB, core 0: %.1f ns a load\n", mib, nanoseconds_per_load(next, kLoads));
    } else {
      double ns[2] = {0, 0};
      std::thread t[2];
      for (int core = 0; core < 2; ++core) {
        t[core] = std::thread([&, core] {
          pin(core);
          const std::vector<std::size_t> next = cycle(mib << 20, static_cast<unsigned>(core + 1));
          nanoseconds_per_load(next, kLoads / 4);
          ns[core] = nanoseconds_per_load(next, kLoads);
        });
      }
      for (std::thread& thread : t) thread.join();
      std::printf("%4zu MiB each, cores 0 and 1 at once: %.1f and %.1f ns a load\n", mib, ns[0],
                  ns[1]);
    }
  }
  return 0;
}
