// Fixed-size blocks for the parallel loops: each block is done by one thread, writes only its
// own rows and its own partial sums, and partial sums are added in block order afterwards. The
// blocks do not depend on the thread count, so neither do the results; which thread does a
// block may change from step to step (for_blocks_shared).
#pragma once

#include <algorithm>
#include <atomic>
#include <cassert>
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

/// One block's claim for for_blocks_shared: the number of the pass that took it (0: none yet).
/// A cache line each, so that two threads claiming at the two ends of a run do not share one.
struct alignas(64) BlockClaim {
  std::atomic<std::uint64_t> pass{0};
};

/// The claims of one loop's blocks. grow_to re-creates the array, unclaimed, when it is too
/// short; the step loop calls it where its stores grow (the rebuild, on one thread between
/// barriers), so it allocates no more often than they do.
class BlockClaims {
 public:
  void grow_to(std::size_t n_blocks) {
    if (n_blocks > claims_.size()) claims_ = std::vector<BlockClaim>(n_blocks);
  }
  BlockClaim* data() { return claims_.data(); }

 private:
  std::vector<BlockClaim> claims_;
};

/// Inside parallel_region: f(block, begin, end) for every block of [0, n), no barrier at the
/// end, the blocks shared out as they are done rather than fixed in advance. The team is taken
/// in pairs (the last thread of an odd team alone), and each pair, or the lone thread, given a
/// contiguous run of blocks in proportion to its threads. Of a pair, one thread works up from
/// the run's first block and the other down from its last, each claiming a block before it
/// does it, until they meet; the lone thread does its run in order. So a thread keeps the
/// neighbouring blocks of the step before (the same spheres and rows in its cache), and the
/// faster of a pair takes more of the run. `pass` must be above 0 and differ from every
/// earlier pass over the same claims (a counter), and claims must hold n_blocks(n) entries.
/// Without a team the blocks are done in order, with no claims.
template <class F>
void for_blocks_shared(std::size_t n, BlockClaim* claims, std::uint64_t pass, F&& f) {
  assert(pass > 0);
  const std::size_t nb = n_blocks(n);
  const int team = omp_get_num_threads(), me = omp_get_thread_num();
  const int lead = me - me % 2;  // the pair's first thread
  const auto share = [&](int t) {
    return nb * static_cast<std::size_t>(std::min(t, team)) / static_cast<std::size_t>(team);
  };
  const std::size_t first = share(lead), last = share(lead + 2);
  const auto work = [&](std::size_t b) {
    const std::size_t begin = b * kBlock;
    f(b, begin, std::min(n, begin + kBlock));
  };
  const auto take = [&](std::size_t b) {
    return claims[b].pass.exchange(pass, std::memory_order_relaxed) != pass;
  };
  if (lead + 1 >= team) {  // alone in its run
    for (std::size_t b = first; b < last; ++b)
      work(b);
  } else if (me == lead) {
    for (std::size_t b = first; b < last && take(b); ++b)
      work(b);
  } else {
    for (std::size_t b = last; b > first && take(b - 1); --b)
      work(b - 1);
  }
}

}  // namespace stalk::sim
