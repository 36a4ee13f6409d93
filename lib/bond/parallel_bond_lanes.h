// The parallel bond of parallel_bond.h for a chunk of bonds at once, in lanes: each input and
// output is one array per component with one entry per bond, so the compiler keeps kLanes
// bonds in SIMD registers through one loop body (the step loop's bond pass; DESIGN §6).
//
// Equations: those of parallel_bond.h, steps 1–4, each operation in the same order and grouping,
// with the section constants of each bond computed once (BondConstants: kn = Sn A, ks = St A,
// kt = St J, kb = Sn I, 1/A, 1/R, as the scalar kernel forms them). The file is built without
// contracting multiply–adds, so each lane gives the bits of update_parallel_bond, and the
// AVX-512, AVX2 and baseline versions of the kernel give the same bits: a run does not depend on
// the processor, nor on whether its bonds went through the lanes
// (tests/unit/parallel_bond_lanes_test.cpp). The spin is evaluated by its series in every
// lane; two kinds of lane take the scalar kernel instead (needs_reference, then
// update_lane_reference): a spin of θ ≥ 1e-3 in one step, whose Rodrigues coefficients need
// sin and cos, and a bond's first update (previous normal zero: nothing to carry yet).
//
// A run of consecutive bonds can also be updated in place (load_bodies_rows, update_rows): the
// same loop body then reads the state and constants from the store's columns and writes back
// into them, skipping the copies through the lanes' arrays.
//
// Dashpots (ζ > 0) are not in the lanes: the step loop keeps the scalar kernel for a damped run.
// Validity: that of parallel_bond.h.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "bond/parallel_bond.h"
#include "store/bond_store.h"

namespace stalk::bond {

inline constexpr int kLanes = 32;

/// Per-bond constants of the lanes, one column each, from a BondStore (same index).
struct BondConstants {
  std::vector<double> normal;                  ///< N/m, kn = Sn A
  std::vector<double> shear;                   ///< N/m, ks = St A
  std::vector<double> twisting;                ///< N·m, kt = St J
  std::vector<double> bending;                 ///< N·m, kb = Sn I
  std::vector<double> inv_area;                ///< 1/m², 1/A
  std::vector<double> inv_radius;              ///< 1/m, 1/R
  std::vector<double> critical_normal_stress;  ///< Pa, σc
  std::vector<double> critical_shear_stress;   ///< Pa, τc

  explicit BondConstants(const store::BondStore& bonds);

  /// J, the energy bond k's springs hold in state s: ½ (fn²/kn + |Fs|²/ks + Mt²/kt + |Mb|²/kb).
  double strain_energy(std::size_t k, const BondState& s) const {
    return 0.5 *
           (s.normal_force * s.normal_force / normal[k] + s.shear_force.squaredNorm() / shear[k] +
            s.twisting_moment * s.twisting_moment / twisting[k] +
            s.bending_moment.squaredNorm() / bending[k]);
  }
};

/// One chunk of bonds. Load lanes [0, n) (load_rows, or lane by lane with load_bodies,
/// load_state and load_constants), call update_lanes, then run update_lane_reference on each
/// lane with needs_reference.
struct BondLanes {
  // Inputs: the bodies (i and j), the state carried from the last step, the constants.
  double xi[3][kLanes], xj[3][kLanes];  ///< m, centres
  double vi[3][kLanes], vj[3][kLanes];  ///< m/s
  double wi[3][kLanes], wj[3][kLanes];  ///< rad/s
  double ri[kLanes], rj[kLanes];        ///< m, physical radii
  double previous_normal[3][kLanes];    ///< n of the last update; zero before the first
  double fn[kLanes], fs[3][kLanes], mt[kLanes], mb[3][kLanes];  ///< state (BondState)
  double kn[kLanes], ks[kLanes], kt[kLanes], kb[kLanes];
  double inv_area[kLanes], inv_radius[kLanes];
  double critical_normal_stress[kLanes], critical_shear_stress[kLanes];
  // Outputs: this step's normal, state, loads and failure indices.
  double normal[3][kLanes];
  double new_fn[kLanes], new_fs[3][kLanes], new_mt[kLanes], new_mb[3][kLanes];
  double force_i[3][kLanes], torque_i[3][kLanes], torque_j[3][kLanes];  ///< F_j = −F_i
  double tensile[kLanes], shearing[kLanes];                             ///< σ/σc and τ/τc
  double spin2[kLanes];                                                 ///< |ω̄ Δt|²

  // Lane by lane (tests, benchmarks); the step loop loads whole chunks with load_rows.
  void load_bodies(int l, const BodyMotion& i, const BodyMotion& j) {
    for (int c = 0; c < 3; ++c) {
      xi[c][l] = i.position[c], vi[c][l] = i.velocity[c], wi[c][l] = i.angular_velocity[c];
      xj[c][l] = j.position[c], vj[c][l] = j.velocity[c], wj[c][l] = j.angular_velocity[c];
    }
    ri[l] = i.radius, rj[l] = j.radius;
  }
  void load_state(int l, const BondState& s, const Vec3& previous) {
    fn[l] = s.normal_force, mt[l] = s.twisting_moment;
    for (int c = 0; c < 3; ++c) {
      fs[c][l] = s.shear_force[c], mb[c][l] = s.bending_moment[c];
      previous_normal[c][l] = previous[c];
    }
  }
  void load_constants(int l, const BondConstants& c, std::size_t bond) {
    kn[l] = c.normal[bond], ks[l] = c.shear[bond], kt[l] = c.twisting[bond];
    kb[l] = c.bending[bond];
    inv_area[l] = c.inv_area[bond], inv_radius[l] = c.inv_radius[bond];
    critical_normal_stress[l] = c.critical_normal_stress[bond];
    critical_shear_stress[l] = c.critical_shear_stress[bond];
  }

  static Vec3 row(const double (&a)[3][kLanes], int l) { return {a[0][l], a[1][l], a[2][l]}; }
  Vec3 out_normal(int l) const { return row(normal, l); }
  BondState out_state(int l) const {
    return {new_fn[l], row(new_fs, l), new_mt[l], row(new_mb, l)};
  }
  BondLoads out_loads(int l) const {
    return {row(force_i, l), -row(force_i, l), row(torque_i, l), row(torque_j, l)};
  }
};

/// The columns a step's bond pass reads and writes (the stores' arrays, by bond or particle id),
/// for load_rows and store_rows.
struct BondColumns {
  const std::uint32_t* i;  ///< per bond: particle ids
  const std::uint32_t* j;
  const Vec3* position;  ///< per particle
  const Vec3* velocity;
  const Vec3* angular_velocity;
  const double* radius;
  const BondConstants* constants;
  double* normal_force;  ///< per bond: the state, the normal of the last update, the loads
  Vec3* shear_force;
  double* twisting_moment;
  Vec3* bending_moment;
  Vec3* previous_normal;
  Vec3* force_i;
  Vec3* torque_i;
  Vec3* torque_j;
  double* tensile_index;
  double* shear_index;
};

/// Lanes [0, n) from bonds row[0..n) of the columns, field by field.
void load_rows(BondLanes& b, int n, const std::uint32_t* row, const BondColumns& c);
/// The outputs of lanes [0, n) into bonds row[0..n): state, normal, loads, indices.
void store_rows(const BondLanes& b, int n, const std::uint32_t* row, const BondColumns& c);

/// Steps 1–4 for lanes [0, n), increments over dt (s).
void update_lanes(BondLanes& b, int n, double dt);

/// The step loop's usual chunk, n consecutive intact bonds from `first`, without copies: the
/// bodies into the lanes (load_bodies_rows; true when a lane needs the scalar kernel, and then
/// the chunk takes load_rows, update_lanes and store_rows instead), then steps 1–4 reading the
/// state and constants from the columns and writing the state, normal, loads and indices back
/// into them (update_rows), with update_lanes' bits.
bool load_bodies_rows(BondLanes& b, int n, std::size_t first, const BondColumns& c, double dt);
void update_rows(BondLanes& b, int n, std::size_t first, const BondColumns& c, double dt);

inline bool needs_reference(const BondLanes& b, int l) {
  return !(b.spin2[l] < detail::kSpinSeriesLimit) ||
         (b.previous_normal[0][l] == 0.0 && b.previous_normal[1][l] == 0.0 &&
          b.previous_normal[2][l] == 0.0);
}

/// Lane l's outputs from update_parallel_bond (p: the bond's parameters, ζ = 0).
void update_lane_reference(BondLanes& b, int l, const BondParameters& p, double dt);

}  // namespace stalk::bond
