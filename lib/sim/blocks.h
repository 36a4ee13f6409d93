// Fixed-size blocks for the parallel loops: each block is done by one thread, writes only its
// own rows and its own partial sums, and partial sums are added in block order afterwards. The
// blocks do not depend on the thread count, so neither do the results.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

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

/// Contiguous ranges of blocks of about equal weight, one per thread: split[t] is the first
/// block of thread t (split has n_threads + 1 entries, the last one the block count). Which
/// thread does a block changes no result (the blocks are the same); the split only balances
/// the work while each thread keeps to one part of the stores (locality).
inline void balance_split(const std::vector<double>& weight, std::size_t n_blocks_used,
                          std::vector<std::size_t>& split) {
  if (split.empty()) return;
  const std::size_t n_threads = split.size() - 1;
  double total = 0.0;
  for (std::size_t b = 0; b < n_blocks_used; ++b)
    total += weight[b];
  if (!(total > 0)) {  // no work measured yet: equal counts
    for (std::size_t t = 0; t <= n_threads; ++t)
      split[t] = n_blocks_used * t / n_threads;
    return;
  }
  std::size_t b = 0;
  double below = 0.0;  // the weight of blocks [0, b)
  split[0] = 0;
  for (std::size_t t = 1; t < n_threads; ++t) {
    const double target = total * static_cast<double>(t) / static_cast<double>(n_threads);
    while (b < n_blocks_used && below + 0.5 * weight[b] < target)
      below += weight[b++];
    split[t] = b;
  }
  split[n_threads] = n_blocks_used;
}

/// Inside parallel_region: f(block, begin, end) for this thread's blocks of `split`, no
/// barrier at the end; the static deal of for_blocks when the team is not split's size.
template <class F>
void for_split_blocks(std::size_t n, const std::vector<std::size_t>& split, F&& f) {
#ifdef _OPENMP
  const auto team = static_cast<std::size_t>(omp_get_num_threads());
  const auto t = static_cast<std::size_t>(omp_get_thread_num());
#else
  const std::size_t team = 1, t = 0;
#endif
  if (team + 1 != split.size() || split.back() != n_blocks(n)) return for_blocks(n, f);
  for (std::size_t b = split[t]; b < split[t + 1]; ++b) {
    const auto begin = b * kBlock;
    f(b, begin, std::min(n, begin + kBlock));
  }
}

}  // namespace stalk::sim
