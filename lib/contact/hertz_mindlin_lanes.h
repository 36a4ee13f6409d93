// Hertz–Mindlin (hertz_mindlin.h) for a chunk of touching particle pairs at once, in lanes:
// each input and output is one array per component with one entry per contact, so the compiler
// keeps kContactLanes contacts in SIMD registers through one branch-free loop body (the step loop's
// contact pass).
//
// Equations: those of hertz_mindlin.h and of the step loop's contact row (sim/forces.cpp), each
// operation in the same order and grouping as the scalar code, so that every lane gives the bits
// of hertz_mindlin() and of the row's energy and dissipation:
//   d = x_i − x_j, δn = (Ri + Rj) − |d|, n = d/|d|,
//   a_i = −(Ri − δn/2) n, a_j = (Rj − δn/2) n   (contact point from each centre),
//   v = ((v_i + ω_i × a_i) − v_j) − ω_j × a_j,
//   the normal force, the tangential spring rotated into the plane, its increment, the Coulomb
//   cap and the force F = fn n + ft on i as in hertz_mindlin(); no force when δn ≤ 0,
//   T_i = a_i × F, T_j = a_j × (−F), rolling capacity per metre of arm μr fn,
//   stored energy E = 2/5 Fe δn + ½ St |δt|²  (Fe = 4/3 E* √R* δn^(3/2)),
//   dissipated over the step  D = −½ (F_old + F)·v Δt − (E − E_old).
// The Coulomb branch and the "no force" case are selects, not branches. The file is built
// without errno and floating-point traps, in a library that fuses no multiply–add, so the
// AVX-512, AVX2 and baseline clones give the same bits as the scalar kernel
// (tests/unit/hertz_mindlin_lanes_test.cpp).
//
// Parameters per lane: E*, G*, γn, γt, μs, μr of the pair (HertzMindlinPair), R*, m* (finite; 0
// for two driven bodies: no dashpot). State per lane: the tangential spring δt, and the force
// and energy of the last step. Validity: that of hertz_mindlin.h; particle pairs only (tools,
// few contacts, keep the scalar kernel).
#pragma once

#include "contact/hertz_mindlin.h"

namespace stalk::contact {

inline constexpr int kContactLanes = 32;

/// One chunk of touching particle pairs. Fill lanes [0, n) (set_row, load_pair and the scalar
/// fields), call update_contact_lanes, read the outputs.
struct ContactLanes {
  // Inputs.
  double d[3][kContactLanes];                         ///< m, x_i − x_j
  double ri[kContactLanes], rj[kContactLanes];        ///< m, physical radii
  double vi[3][kContactLanes], vj[3][kContactLanes];  ///< m/s
  double wi[3][kContactLanes], wj[3][kContactLanes];  ///< rad/s
  double r_star[kContactLanes], m_star[kContactLanes];
  double youngs[kContactLanes], shear[kContactLanes];                       ///< E*, G* (Pa)
  double normal_damping[kContactLanes], tangential_damping[kContactLanes];  ///< γn, γt
  double static_friction[kContactLanes], rolling_friction[kContactLanes];
  double spring[3][kContactLanes];     ///< δt: in, the last step's; out, this step's
  double old_force[3][kContactLanes];  ///< N, F of the last step
  double old_energy[kContactLanes];    ///< J
  // Outputs.
  double overlap[kContactLanes], normal_force[kContactLanes];
  double force[3][kContactLanes], torque_i[3][kContactLanes], torque_j[3][kContactLanes];
  double rolling[kContactLanes];     ///< N, μr fn
  double energy[kContactLanes];      ///< J, stored
  double dissipated[kContactLanes];  ///< J, over the step

  /// Lane l's pair parameters.
  void load_pair(int l, const HertzMindlinPair& p) {
    youngs[l] = p.youngs_modulus, shear[l] = p.shear_modulus;
    normal_damping[l] = p.normal_damping, tangential_damping[l] = p.tangential_damping;
    static_friction[l] = p.static_friction, rolling_friction[l] = p.rolling_friction;
  }
  static Vec3 row(const double (&a)[3][kContactLanes], int l) {
    return {a[0][l], a[1][l], a[2][l]};
  }
  static void set_row(double (&a)[3][kContactLanes], int l, const Vec3& v) {
    a[0][l] = v[0], a[1][l] = v[1], a[2][l] = v[2];
  }
};

/// Lanes [0, n): one step of each contact; dt is the increment step of the spring (0 while the
/// step loop refreshes its forces), step the Δt of the dissipation.
void update_contact_lanes(ContactLanes& c, int n, double dt, double step);

}  // namespace stalk::contact
