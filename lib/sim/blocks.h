// Fixed-size blocks for the parallel loops: each block is done by one thread, writes only its
// own rows and its own partial sums, and partial sums are added in block order afterwards. The
// blocks do not depend on the thread count, so neither do the results.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>

namespace stalk::sim {

inline constexpr std::size_t kBlock = 256;

inline std::size_t n_blocks(std::size_t n) {
  return (n + kBlock - 1) / kBlock;
}

/// Runs f on a team of n_threads (one thread when n_threads ≤ 1); f's for_blocks loops share
/// the team, so a step forks once rather than once per pass.
template <class F>
void parallel_region(int n_threads, F&& f) {
#pragma omp parallel num_threads(n_threads) if (n_threads > 1)
  f();
}

/// Inside parallel_region: f(block, begin, end) for every block of [0, n), blocks dealt out
/// statically, no barrier at the end (the region's end is the barrier).
template <class F>
void for_blocks(std::size_t n, F&& f) {
  const auto nb = static_cast<std::int64_t>(n_blocks(n));
#pragma omp for schedule(static) nowait
  for (std::int64_t b = 0; b < nb; ++b) {
    const auto begin = static_cast<std::size_t>(b) * kBlock;
    f(static_cast<std::size_t>(b), begin, std::min(n, begin + kBlock));
  }
}

}  // namespace stalk::sim
