// Runs a load case and writes its run folder (DESIGN §9):
//   curve.csv     the force–displacement curve (curve.h), plus radial_strain for shear
//   summary.json  inputs as resolved, derived results, status, step, steps, wall time,
//                 particle-steps per second, the quasi-static ratio, tool and version
//   curve.gp, curve.png, curve.svg   the plot and the gnuplot script that drew it
//   particles.pvd, bonds.pvd, tools.pvd with frames/*.vtp, and breaks.vtp
//
// The loop: the moving tool (or grip) starts `gap` clear of the specimen; every row of tool
// travel (curve_interval, a whole number of steps) the force along the loading direction,
// averaged over the row's steps, is recorded. The curve starts at the first row whose force reaches
// the preload (displacement zero there). Frames come at the frame interval of displacement, and,
// with on_break, at the first row after bonds have broken (at most one per tenth of the interval),
// up to the cap less one (curve.csv is rewritten with each, so a long run can be watched); the last
// frame is always written when the run ends. The run ends at the displacement limit, when the force
// falls below drop_to of a peak above drop_after, when the tool has travelled the gap plus the
// limit without reaching the preload, on an interrupt (files complete, status "interrupted"), or
// when the simulation diverges (files complete, status "diverged", and the NumericalError is thrown
// again after writing).
#pragma once

#include <atomic>
#include <filesystem>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "loadcase/curve.h"
#include "loadcase/load_case.h"

namespace stalk::loadcase {

/// (kinetic + bond strain energy) / external work at any row above which a run is warned
/// that energy was created (summary.json stored_over_work_max). No state can hold more than the
/// work done on it; the incremental bonds' strain energy is not exactly their work over large
/// rotations, so the limit leaves 20 %. Measured on the default shear test to 10 mm: 0.82 at
/// 3.9e-7 s, 1.14 at 7.85e-7 s, 0.98 / 1.30 / 1.95 at the automatic 8.26e-7 s and 100 / 50 /
/// 25 mm/s (the gain grows with the number of steps), 11.4 at the paper's 1.57e-6 s.
inline constexpr double kStoredOverWorkLimit = 1.2;

struct Progress {
  bool preloaded = false;
  double travel = 0.0;        ///< m since the start
  double displacement = 0.0;  ///< m since the preload
  double limit = 0.0;         ///< m, the stop displacement
  double force = 0.0, peak = 0.0;
  std::size_t broken = 0;
  double wall = 0.0;  ///< s so far
};

struct RunControl {
  const std::atomic<bool>* interrupt = nullptr;   ///< set (e.g. by SIGINT) to stop cleanly
  std::function<void(const Progress&)> progress;  ///< called after every row
  bool frames = true;                             ///< VTK frames and breaks.vtp
  bool plot = true;                               ///< curve.gp / .png / .svg
};

struct RunResult {
  Curve curve;
  std::string status;  ///< finished, interrupted, diverged
  std::string reason;  ///< why it stopped
  nlohmann::json summary;
  std::vector<std::string> warnings;
};

/// Runs `lc` and writes its folder `out` (created; a frames/ folder of an earlier run there is
/// replaced).
RunResult run_load_case(const LoadCase& lc, const std::filesystem::path& out,
                        const RunControl& control = {});

/// The load on the moving body along the loading direction, positive in the loading sense.
double loading_force(const sim::Simulation& sim, const Loading& loading, base::Vec3* components);

}  // namespace stalk::loadcase
