// STALK_LANE_CLONES: the attribute that compiles a lane kernel twice on x86-64 with GCC, for
// x86-64-v3 (AVX2: four doubles per register) and for the baseline (SSE2: two), the one the
// processor supports chosen when the program loads; elsewhere nothing (one build for the
// target). The library is built with -ffp-contract=off (lib/CMakeLists.txt), so that no clone
// fuses a multiply–add the other does not: both give the same bits.
#pragma once

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define STALK_LANE_CLONES __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define STALK_LANE_CLONES
#endif
