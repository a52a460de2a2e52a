// The machine's load latency against the working-set size: one dependent load after
// another through a random single cycle over N bytes (each load waits for the one
// before, so the hardware prefetchers cannot help). Where the nanoseconds jump, the
// working set has left a level of the cache. bench/bench_memory_latency.sh runs it and
// docs/speed_accuracy.md compares the jumps with the samples' per-atom data.
// Usage: fdem_memory_latency [ROUNDS]   (one line per size: MB, median ns per load)
#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <random>
#include <vector>

namespace {

// Nanoseconds per load of a chase through `next` (a single cycle), `loads` loads.
double chase_ns(const std::vector<std::size_t>& next, std::size_t loads) {
  std::size_t k = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (std::size_t s = 0; s < loads; ++s) k = next[k];
  const auto t1 = std::chrono::steady_clock::now();
  // k is printed nowhere but must not be optimised away.
  if (k == next.size()) std::puts("");
  return std::chrono::duration<double, std::nano>(t1 - t0).count() / static_cast<double>(loads);
}

// A random single cycle (Sattolo's shuffle) over n slots, one slot per 64-byte line so
// that every load touches a new line.
std::vector<std::size_t> random_cycle(std::size_t n, std::mt19937_64& rng) {
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  for (std::size_t i = n - 1; i > 0; --i)
    std::swap(order[i], order[std::uniform_int_distribution<std::size_t>(0, i - 1)(rng)]);
  constexpr std::size_t kStride = 64 / sizeof(std::size_t);
  std::vector<std::size_t> next(n * kStride, 0);
  for (std::size_t i = 0; i < n; ++i) next[order[i] * kStride] = order[(i + 1) % n] * kStride;
  return next;
}

}  // namespace

int main(int argc, char** argv) {
  const int rounds = argc > 1 ? std::max(1, std::atoi(argv[1])) : 3;
  std::mt19937_64 rng(1);
  std::printf("%10s %12s\n", "MB", "ns_per_load");
  for (const double mb : {0.25, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 32.0, 64.0, 128.0, 256.0}) {
    const std::size_t lines = static_cast<std::size_t>(mb * 1024 * 1024 / 64);
    const std::vector<std::size_t> next = random_cycle(lines, rng);
    chase_ns(next, lines);  // the first pass brings the set in
    std::vector<double> ns;
    for (int r = 0; r < rounds; ++r) ns.push_back(chase_ns(next, std::max<std::size_t>(lines, 4000000)));
    std::nth_element(ns.begin(), ns.begin() + ns.size() / 2, ns.end());
    std::printf("%10.2f %12.1f\n", mb, ns[ns.size() / 2]);
  }
  return 0;
}
