// Bond history and per-step loads, one row per bond of the BondStore (same index).
//
// Layout (index = bond id):
//   normal_force     double  N     fn, tension positive            (history)
//   shear_force      Vec3    N     Fs on j, in the contact plane   (history)
//   twisting_moment  double  N·m   Mt on i, about n                (history)
//   bending_moment   Vec3    N·m   Mb on i, in the contact plane   (history)
//   previous_normal  Vec3    -     n of the last update; zero before the first
//   force_i          Vec3    N     load on i of the last step (on j: −force_i)
//   torque_i         Vec3    N·m   about the centre of i
//   torque_j         Vec3    N·m   about the centre of j
//   break_time       double  s     time of failure; NaN while intact
//   break_mode       uint8   bond::FailureMode of the failure (0 while intact)
//   tensile_index    double  -     σ/σc of the last update
//   shear_index      double  -     τ/τc of the last update
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "base/vec3.h"

namespace stalk::store {

struct BondStateStore {
  std::vector<double> normal_force;
  std::vector<base::Vec3> shear_force;
  std::vector<double> twisting_moment;
  std::vector<base::Vec3> bending_moment;
  std::vector<base::Vec3> previous_normal;
  std::vector<base::Vec3> force_i;
  std::vector<base::Vec3> torque_i;
  std::vector<base::Vec3> torque_j;
  std::vector<double> break_time;
  std::vector<std::uint8_t> break_mode;
  std::vector<double> tensile_index;
  std::vector<double> shear_index;

  std::size_t size() const { return normal_force.size(); }

  void resize(std::size_t n) {
    const base::Vec3 zero = base::Vec3::Zero();
    normal_force.assign(n, 0.0), shear_force.assign(n, zero), twisting_moment.assign(n, 0.0);
    bending_moment.assign(n, zero), previous_normal.assign(n, zero), force_i.assign(n, zero);
    torque_i.assign(n, zero), torque_j.assign(n, zero);
    break_time.assign(n, std::numeric_limits<double>::quiet_NaN()), break_mode.assign(n, 0);
    tensile_index.assign(n, 0.0), shear_index.assign(n, 0.0);
  }
};

}  // namespace stalk::store
