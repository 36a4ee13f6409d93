// The lane tests (unit/*_lanes_test.cpp) linked to lane kernels built as one clone alone
// (STALK_LANE_ALONE; lib/CMakeLists.txt), so that each clone the library carries is checked
// against the scalar kernels, whichever one the loader would pick here. A processor that cannot
// run the clone's level skips it (exit code 77, ctest's SKIP_RETURN_CODE).
#define CATCH_CONFIG_RUNNER
#include <cstdio>
#include <cstring>

#include <catch2/catch.hpp>

int main(int argc, char* argv[]) {
  // __builtin_cpu_supports needs a literal: one per level the build names.
  const bool runs =
      std::strcmp(STALK_LANE_CLONE, "x86-64-v4") == 0   ? __builtin_cpu_supports("x86-64-v4")
      : std::strcmp(STALK_LANE_CLONE, "x86-64-v3") == 0 ? __builtin_cpu_supports("x86-64-v3")
                                                        : true;
  if (!runs) {
    std::printf("this processor cannot run the %s clone: skipped\n", STALK_LANE_CLONE);
    return 77;
  }
  std::printf("lane kernels built as the %s clone alone\n", STALK_LANE_CLONE);
  const int failed = Catch::Session().run(argc, argv);  // Catch returns the failures, ≤ 255
  return failed == 77 ? 1 : failed;
}
