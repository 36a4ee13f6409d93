// Fixed-size blocks for the parallel loops: each block is done by one thread, writes only its
// own rows and its own partial sums, and partial sums are added in block order afterwards. The
// blocks do not depend on the thread count, so neither do the results; which thread does a
// block may change from step to step (for_blocks_shared).
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <omp.h>

namespace stalk::sim {

inline constexpr std::size_t kBlock = 256;

inline std::size_t n_blocks(std::size_t n) {
  return (n + kBlock - 1) / kBlock;
}

/// Runs f on a team of n_threads (one thread when n_threads ≤ 1); f's for_blocks_shared loops
/// share the team, so a step forks once rather than once per pass.
template <class F>
void parallel_region(int n_threads, F&& f) {
#pragma omp parallel num_threads(n_threads) if (n_threads > 1)
  f();
}

/// One block's claim for for_blocks_shared: the number of the pass that took it. A cache line
/// each, so that two threads claiming at the two ends of a range do not share one.
struct alignas(64) BlockClaim {
  std::atomic<std::uint64_t> pass{0};
};

/// The claims of one loop's blocks; sized outside the step loop (a new array starts unclaimed).
class BlockClaims {
 public:
  void reserve(std::size_t n_blocks) {
    if (n_blocks > claims_.size()) claims_ = std::vector<BlockClaim>(n_blocks);
  }
  BlockClaim* data() { return claims_.data(); }

 private:
  std::vector<BlockClaim> claims_;
};

/// Inside parallel_region: f(block, begin, end) for every block of [0, n), no barrier at the
/// end, the blocks shared out as they are done rather than fixed in advance. The team is taken
/// in pairs, each pair given a contiguous run of blocks (the last thread of an odd team a run of
/// its own); of a pair, one thread works up from the run's first block and the other down from
/// its last, each claiming a block before it does it, until they meet. So a thread keeps the
/// neighbouring blocks of the step before (the same spheres and rows in its cache), and the
/// faster one takes more of the run. `pass` must differ from every earlier pass over the same
/// claims (a counter), and claims must hold n_blocks(n) entries. Without a team the blocks are
/// done in order, with no claims.
template <class F>
void for_blocks_shared(std::size_t n, BlockClaim* claims, std::uint64_t pass, F&& f) {
  const std::size_t nb = n_blocks(n);
  const int team = omp_get_num_threads(), me = omp_get_thread_num();
  const auto pairs = static_cast<std::size_t>((team + 1) / 2);
  const auto pair = static_cast<std::size_t>(me / 2);
  const std::size_t first = nb * pair / pairs, last = nb * (pair + 1) / pairs;
  const auto run = [&](std::size_t b) {
    const std::size_t begin = b * kBlock;
    f(b, begin, std::min(n, begin + kBlock));
  };
  const auto take = [&](std::size_t b) {
    return claims[b].pass.exchange(pass, std::memory_order_relaxed) != pass;
  };
  if ((me ^ 1) >= team) {  // alone in its run
    for (std::size_t b = first; b < last; ++b)
      run(b);
  } else if (me % 2 == 0) {
    for (std::size_t b = first; b < last && take(b); ++b)
      run(b);
  } else {
    for (std::size_t b = last; b > first && take(b - 1); --b)
      run(b - 1);
  }
}

}  // namespace stalk::sim
