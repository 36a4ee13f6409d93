// The shared blocks of the step loop (sim/blocks.h): in every pass each block is done exactly
// once, by teams of any size, however unevenly the threads progress, for any number of blocks,
// and after the claims are re-created; of a pair, each thread keeps its own end of the run.
#include <catch2/catch.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <thread>
#include <vector>

#include "sim/blocks.h"

namespace stalk::test {
namespace {

using sim::kBlock;

/// Runs `passes` passes over n rows on a team of `team` threads, one of them (alternating) slow,
/// and returns how often each block was done; `moved` counts the passes in which some block
/// went to another thread than in the pass before.
std::vector<int> run_passes(sim::BlockClaims& claims, std::uint64_t& pass, std::size_t n, int team,
                            int passes, int& moved, int* granted = nullptr) {
  const std::size_t nb = sim::n_blocks(n);
  std::vector<std::atomic<int>> done(nb);
  std::vector<int> by(nb, -1), taken(nb, -1);
  moved = 0;
  for (int k = 0; k < passes; ++k) {
    ++pass;
    sim::parallel_region(team, [&] {
      if (granted && omp_get_thread_num() == 0) *granted = omp_get_num_threads();
      sim::for_blocks_shared(n, claims.data(), pass,
                             [&](std::size_t b, std::size_t begin, std::size_t end) {
                               done[b].fetch_add(1);
                               // Catch's checks are for the test's own thread: count here.
                               if (begin != b * kBlock || end != std::min(n, begin + kBlock))
                                 done[b].fetch_add(1000);
                               taken[b] = omp_get_thread_num();
                               if (omp_get_thread_num() == k % 2)
                                 std::this_thread::sleep_for(std::chrono::microseconds(20));
                             });
    });
    bool changed = false;
    for (std::size_t b = 0; b < nb; ++b)
      changed |= by[b] >= 0 && taken[b] != by[b];
    moved += changed;
    by = taken;
  }
  std::vector<int> counts;
  for (const auto& d : done)
    counts.push_back(d.load());
  return counts;
}

TEST_CASE("Shared blocks are each done once per pass, by teams of 1 to 5 threads",
          "[blocks][threads]") {
  sim::BlockClaims claims;
  std::uint64_t pass = 0;
  const std::size_t n = 23 * kBlock + 17;  // 24 blocks, the last one short
  claims.grow_to(sim::n_blocks(n));
  for (int team = 1; team <= 5; ++team) {
    int moved = 0, granted = 0;
    const std::vector<int> counts = run_passes(claims, pass, n, team, 200, moved, &granted);
    INFO("team of " << team << " (" << granted << " granted)");
    CHECK(counts == std::vector<int>(24, 200));
    // A pair's meeting point follows the slow thread, which alternates from pass to pass.
    if (granted > 1) CHECK(moved > 0);
  }
}

TEST_CASE("Shared blocks: no rows, one block, fewer blocks than threads, re-created claims",
          "[blocks][threads]") {
  sim::BlockClaims claims;
  std::uint64_t pass = 0;
  int moved = 0;
  claims.grow_to(3);
  for (int team = 1; team <= 5; ++team) {
    INFO("team of " << team);
    CHECK(run_passes(claims, pass, 0, team, 5, moved).empty());
    CHECK(run_passes(claims, pass, 1, team, 20, moved) == std::vector<int>(1, 20));
    CHECK(run_passes(claims, pass, 3 * kBlock, team, 20, moved) == std::vector<int>(3, 20));
  }
  // A longer array, new and unclaimed, under a pass count that has gone on.
  claims.grow_to(40);
  CHECK(run_passes(claims, pass, 40 * kBlock, 2, 20, moved) == std::vector<int>(40, 20));
  CHECK(run_passes(claims, pass, 40 * kBlock, 3, 20, moved) == std::vector<int>(40, 20));
}

TEST_CASE("A lone thread of an odd team does its own share of the blocks, in order",
          "[blocks][threads]") {
  // 24 blocks: a team of 3 gives the pair [0, 16) and thread 2 [16, 24); a team of 5 gives the
  // pairs [0, 9) and [9, 19) and thread 4 [19, 24).
  const std::size_t n = 24 * kBlock, nb = 24;
  sim::BlockClaims claims;
  claims.grow_to(nb);
  for (const auto& [team, first] : {std::pair{3, std::size_t{16}}, std::pair{5, std::size_t{19}}}) {
    std::vector<int> taken(nb, -1);
    int granted = 0;
    sim::parallel_region(team, [&] {
      if (omp_get_thread_num() == 0) granted = omp_get_num_threads();
      sim::for_blocks_shared(
          n, claims.data(), static_cast<std::uint64_t>(team),
          [&](std::size_t b, std::size_t, std::size_t) { taken[b] = omp_get_thread_num(); });
    });
    if (granted != team) continue;  // the runtime gave another team: nothing to pin
    INFO("team of " << team);
    for (std::size_t b = 0; b < nb; ++b)
      CHECK((taken[b] == team - 1) == (b >= first));
  }
}

TEST_CASE("Of a pair, one thread works up from the first block and the other down from the last",
          "[blocks][threads]") {
  const std::size_t n = 16 * kBlock, nb = 16;
  sim::BlockClaims claims;
  claims.grow_to(nb);
  std::vector<int> taken(nb, -1);
  std::atomic<bool> started[2] = {false, false};
  int team = 0;
  std::atomic<bool> waited_out{false};
  sim::parallel_region(2, [&] {
#pragma omp single
    team = omp_get_num_threads();
    sim::for_blocks_shared(n, claims.data(), 1, [&](std::size_t b, std::size_t, std::size_t) {
      const int me = omp_get_thread_num();
      taken[b] = me;
      // Each thread holds its first block until the other has claimed one, so that both take
      // part however late one of them starts.
      started[me] = true;
      const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
      while (omp_get_num_threads() > 1 && !started[1 - me] && !waited_out)
        if (std::chrono::steady_clock::now() > until) {
          waited_out = true;
          break;
        }
    });
  });
  if (team < 2) return;  // no second thread here: one thread does all, in order
  if (waited_out) WARN("a thread did not start within 5 s");
  // Thread 0 holds a prefix and thread 1 the rest: 0 … 0 1 … 1.
  CHECK(std::is_sorted(taken.begin(), taken.end()));
  if (!waited_out) CHECK((taken.front() == 0 && taken.back() == 1));
}

}  // namespace
}  // namespace stalk::test
