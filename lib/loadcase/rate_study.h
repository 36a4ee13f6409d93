// The quasi-static check of a load case (DESIGN §8): the same test at speeds v, v/2 and v/4,
// each a full run folder (speed_1, speed_2, speed_4 under the study's folder), and how the peak
// force and the initial stiffness change as the speed halves. A speed is called converged when
// halving it changes the peak force and the stiffness by less than the tolerance (5 %) — the
// change from v to v/2, and from v/2 to v/4, are both reported.
//
// Writes rate_study.json, rate_study.md (the table) and rate_study.gp/.png/.svg (the curves
// overlaid).
#pragma once

#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

#include "loadcase/driver.h"

namespace stalk::loadcase {

inline constexpr double kRateTolerance = 0.05;

struct RatePoint {
  double speed = 0.0;  ///< m/s
  double peak_force = 0.0, stiffness = 0.0, peak_displacement = 0.0;
  double kinetic_ratio_at_peak = 0.0;
  double wall_seconds = 0.0;
  std::string status;
};

struct RateStudy {
  std::vector<RatePoint> points;  ///< v, v/2, v/4
  /// Relative changes |x(v_k) − x(v_{k+1})| / |x(v_{k+1})| of peak and stiffness.
  std::vector<double> peak_change, stiffness_change;
  bool converged = false;  ///< the first speed: both changes of the first halving below tolerance
};

RateStudy run_rate_study(const LoadCase& lc, const std::filesystem::path& out,
                         const RunControl& control);

nlohmann::json to_json(const RateStudy& s);

}  // namespace stalk::loadcase
