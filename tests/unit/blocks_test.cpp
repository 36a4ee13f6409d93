// The shared blocks of the step loop (sim/blocks.h): in every pass each block is done exactly
// once, by teams of any size, however unevenly the threads progress; and a pair's two threads
// each keep their own end of the run.
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <thread>
#include <vector>

#include "sim/blocks.h"

namespace stalk::test {
namespace {

using sim::kBlock;

TEST_CASE("Shared blocks are each done once per pass, by teams of 1 to 5 threads",
          "[blocks][threads]") {
  const std::size_t n = 23 * kBlock + 17;  // 24 blocks, the last one short
  const std::size_t nb = sim::n_blocks(n);
  sim::BlockClaims claims;
  claims.reserve(nb);
  for (int team = 1; team <= 5; ++team) {
    constexpr std::uint64_t kPasses = 300;
    std::vector<std::uint64_t> done(nb, 0), ends(nb, 0);
    std::vector<int> by(nb, -1);
    std::uint64_t uneven_passes = 0;
    for (std::uint64_t pass = 1; pass <= kPasses; ++pass) {
      const std::uint64_t id = 1000 * static_cast<std::uint64_t>(team) + pass;
      std::vector<int> taken(nb, -1);
      sim::parallel_region(team, [&] {
        sim::for_blocks_shared(n, claims.data(), id,
                               [&](std::size_t b, std::size_t begin, std::size_t end) {
                                 ++done[b];  // only the thread that claimed b writes here
                                 ends[b] = end - begin;
                                 taken[b] = omp_get_thread_num();
                                 // One thread in turn slow, so that the meeting point moves from
                                 // pass to pass.
                                 if (omp_get_thread_num() == static_cast<int>(pass % 2))
                                   std::this_thread::sleep_for(std::chrono::microseconds(20));
                               });
      });
      bool moved = false;
      for (std::size_t b = 0; b < nb; ++b)
        moved |= by[b] >= 0 && taken[b] != by[b];
      uneven_passes += moved;
      by = taken;
    }
    INFO("team of " << team);
    for (std::size_t b = 0; b < nb; ++b) {
      CHECK(done[b] == kPasses);
      CHECK(ends[b] == (b + 1 < nb ? kBlock : 17));
    }
    // With a pair in the team, the slow thread's share changes as the slow one alternates.
    if (team > 1 && omp_get_max_threads() > 1) CHECK(uneven_passes > 0);
  }
}

TEST_CASE("Of a pair, one thread works up from the first block and the other down from the last",
          "[blocks][threads]") {
  const std::size_t n = 16 * kBlock, nb = 16;
  sim::BlockClaims claims;
  claims.reserve(nb);
  bool both = false;
  for (std::uint64_t pass = 1; pass <= 20 && !both; ++pass) {
    std::vector<int> taken(nb, -1);
    sim::parallel_region(2, [&] {
      sim::for_blocks_shared(n, claims.data(), pass, [&](std::size_t b, std::size_t, std::size_t) {
        taken[b] = omp_get_thread_num();
        std::this_thread::sleep_for(std::chrono::microseconds(100));
      });
    });
    // Thread 0 holds a prefix and thread 1 the rest (0 … 0 1 … 1), whoever did more.
    CHECK(std::is_sorted(taken.begin(), taken.end()));
    CHECK(taken.front() >= 0);
    both = taken.front() == 0 && taken.back() == 1;
  }
  if (omp_get_max_threads() > 1) CHECK(both);  // in some pass, each thread did a part
}

}  // namespace
}  // namespace stalk::test
