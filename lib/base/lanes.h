// What the lane kernels (bond/parallel_bond_lanes, contact/hertz_mindlin_lanes) share.
//
// STALK_LANE_CLONES: the attribute that compiles a lane kernel three times on x86-64 with GCC,
// for x86-64-v4 (AVX-512: eight doubles per register), x86-64-v3 (AVX2: four) and the baseline
// (SSE2: two), the best one the processor supports chosen when the program loads; elsewhere
// nothing (one build for the target). The library is built with -ffp-contract=off
// (lib/CMakeLists.txt), so that no clone fuses a multiply–add another does not: all give the
// same bits (IEEE add, multiply, divide and square root round alike at any width, and the
// selects are exact). A build that defines STALK_LANE_ALONE compiles the kernels once, as one
// clone is compiled: for the level STALK_LANE_ARCH names (an -march name), or without it for
// the command line's target, as the "default" clone. The tests build each level so, and check
// every clone on any processor that can run it (tests/lanes/).
//
// lane_cross: a × b written out as Eigen evaluates Vector3d::cross, (a_y b_z − a_z b_y,
// a_z b_x − a_x b_z, a_x b_y − a_y b_x), so a lane gives the scalar kernels' bits.
#pragma once

#if defined(STALK_LANE_ALONE) && defined(STALK_LANE_ARCH)
#define STALK_LANE_CLONES __attribute__((target("arch=" STALK_LANE_ARCH)))
#elif defined(STALK_LANE_ALONE)
#define STALK_LANE_CLONES
#elif defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define STALK_LANE_CLONES \
  __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define STALK_LANE_CLONES
#endif

namespace stalk::base {

[[gnu::always_inline]] inline void lane_cross(double ax, double ay, double az, double bx, double by,
                                              double bz, double& cx, double& cy, double& cz) {
  cx = ay * bz - az * by, cy = az * bx - ax * bz, cz = ax * by - ay * bx;
}

}  // namespace stalk::base
