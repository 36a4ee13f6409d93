// Parallel bond (`law: parallel_bond`): the elastic disc of cement between two bonded spheres,
// as EDEM Bonding V2 and the parallel bond of Potyondy & Cundall compute it (DESIGN §6).
//
// Sources: [PC 2004] Potyondy & Cundall, A bonded-particle model for rock, Int. J. Rock Mech.
// Min. Sci. 41 (2004) 1329–1364, the parallel-bond force–displacement law and strength;
// [PFC] Itasca PFC 3D manual, linear parallel bond model and the update of contact shear history
// (turned with the tilt of the contact plane and the mean spin about n); [EDEM] Altair EDEM
// Creator manual, Bonding V2 (the same law, with tension-positive normal force).
//
// Section of the bond disc, radius R:  A = πR²,  J = πR⁴/2 (polar),  I = J/2 = πR⁴/4.
// Kinematics (sign conventions):
//   n  = (x_j − x_i)/|x_j − x_i|, unit, from i to j;
//   x_c = x_i + (r_i + g/2) n, g = |x_j − x_i| − r_i − r_j: the middle of the gap (or overlap)
//        of the physical spheres, as PFC places a ball–ball contact point;
//   v  = (v_j + ω_j × (x_c − x_j)) − (v_i + ω_i × (x_c − x_i)), contact point on j minus on i,
//        vn = v·n > 0 separating, vs = v − vn n;
//   ω  = ω_i − ω_j (DESIGN §6), ωn = ω·n, ωb = ω − ωn n.
// Each step, for a state carried over from the previous step with normal n_prev:
//   1. carry Fs and Mb into the current contact plane by the rotation
//        Q = Q(n_prev' → n) · Q(ω̄ Δt),   ω̄ = (ω_i + ω_j)/2,   n_prev' = Q(ω̄ Δt) n_prev,
//      i.e. turn them with the pair's mean spin, then by the smallest rotation onto n. This is
//      [PFC]'s update (tilt of the plane plus mean spin about n) made exact for rigid-body
//      rotation, so a rigidly rotating pair carries its loads unchanged; projecting and
//      rescaling would lose the spin about n and is not objective. Both rotations are
//      evaluated without trigonometry: Q(θ) by Rodrigues with the series of sin θ/θ and
//      (1 − cos θ)/θ² below θ = 1e-3, and the tilt as d v + c × v + c (c·v)/(1 + d) with
//      c = n_prev' × n, d = n_prev'·n.
//   2. fn += Sn A vn Δt,  Fs += −St A vs Δt,  Mt += −St J ωn Δt,  Mb += −Sn I ωb Δt.
//   3. loads (Fs acts on j, M = Mt n + Mb acts on i, so each resists its relative motion):
//        F_j = −fn n + Fs,   F_i = −F_j,
//        T_i = (x_c − x_i) × F_i + M,   T_j = (x_c − x_j) × F_j − M.
//   4. failure, on the elastic loads only (fn > 0 is tension, so compression lowers σ and
//      never breaks a bond in tensile mode; PFC writes the same with compression-positive
//      F̄n as σ = −F̄n/A + |M̄s| R/I):
//        σ = fn/A + |Mb| R/I,   τ = |Fs|/A + |Mt| R/J;
//      indices σ/σc and τ/τc; mode tensile when σ/σc ≥ 1, shear when τ/τc ≥ 1, the larger
//      index deciding when both are (ties: tensile).
// Optional bond damping (off by default, as in EDEM): viscous dashpots at a fraction ζ of the
// critical damping of each spring with the pair's reduced mass m* and moment of inertia I*,
//   cn = 2ζ√(m* Sn A), cs = 2ζ√(m* St A), ct = 2ζ√(I* St J), cb = 2ζ√(I* Sn I),
// adding −cn vn n − cs vs to F_j (and its opposite to F_i) and −ct ωn n − cb ωb to M. Dashpot
// loads are not stored in the state and do not count toward failure. A bond between two driven
// spheres (a grip's own bonds: m* and I* infinite) has no dashpot.
//
// Parameters: BondParameters (one bond's row of BondStore, plus ζ). State (per bond, to become
// BondStore columns, not there yet): normal_force fn (N, tension positive), shear_force Fs
// (Vec3, N, on j, in the contact plane), twisting_moment Mt (N·m, on i, about n),
// bending_moment Mb (Vec3, N·m, on i, in the contact plane), all zero when the bond forms, and
// the normal of the last update (Vec3; the step loop keeps it and passes it back).
//
// Validity: linear elastic until failure; small change of n per step (the tilt rotation is
// undefined for a normal that flips in one step); stable only for Δt well below
// √(m*/(Sn A)) (DESIGN §7). The kernel never marks a bond broken: the step loop sets
// BondStatus::broken when mode != none, drops that step's bond loads (the bond is removed with
// its force and moment [PFC]) and never evaluates the bond again. The Hertz–Mindlin contact acting
// in parallel is not included.
//
// YAML (specimen file; `damping_ratio` is the proposed key of ζ, not yet in the schema):
//   bonds:
//     radius: 1.0611 mm
//     normal_stiffness: 1.0367e10 N/m^3
//     shear_stiffness: 7.5859e9 N/m^3
//     critical_normal_stress: 24 MPa
//     critical_shear_stress: 20 MPa
//     damping_ratio: 0
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>

#include "base/vec3.h"
#include "store/bond_store.h"

namespace stalk::bond {

using base::Vec3;

struct BondParameters {
  double radius = 0.0;                  ///< m, R
  double normal_stiffness = 0.0;        ///< N/m^3, Sn
  double shear_stiffness = 0.0;         ///< N/m^3, St
  double critical_normal_stress = 0.0;  ///< Pa, σc
  double critical_shear_stress = 0.0;   ///< Pa, τc
  double damping_ratio = 0.0;           ///< ζ, fraction of critical; 0: no bond damping

  double area() const { return std::numbers::pi * radius * radius; }
  double polar_moment() const { return 0.5 * std::numbers::pi * radius * radius * radius * radius; }
  double bending_moment_of_area() const { return 0.5 * polar_moment(); }
};

/// Bond k of a store; ζ is not a column (it belongs to the run, not the bond).
inline BondParameters parameters_of(const store::BondStore& bonds, std::size_t k,
                                    double damping_ratio = 0.0) {
  return {bonds.radius[k],
          bonds.normal_stiffness[k],
          bonds.shear_stiffness[k],
          bonds.critical_normal_stress[k],
          bonds.critical_shear_stress[k],
          damping_ratio};
}

struct BondState {
  double normal_force = 0.0;           ///< N, fn, tension positive
  Vec3 shear_force = Vec3::Zero();     ///< N, Fs, acting on j, in the contact plane
  double twisting_moment = 0.0;        ///< N·m, Mt, acting on i, about n
  Vec3 bending_moment = Vec3::Zero();  ///< N·m, Mb, acting on i, in the contact plane
};

/// One sphere as the bond sees it. Tools and grips: mass and inertia infinite.
struct BodyMotion {
  Vec3 position = Vec3::Zero();          ///< m, centre
  Vec3 velocity = Vec3::Zero();          ///< m/s
  Vec3 angular_velocity = Vec3::Zero();  ///< rad/s
  double radius = 0.0;                   ///< m, physical radius
  double mass = 0.0;                     ///< kg (damping only)
  double moment_of_inertia = 0.0;        ///< kg·m² (damping only)
};

struct BondKinematics {
  Vec3 normal = Vec3::Zero();                     ///< n, unit, i → j, now
  Vec3 previous_normal = Vec3::Zero();            ///< n of the last update; zero: first update
  Vec3 arm_i = Vec3::Zero();                      ///< m, x_c − x_i
  Vec3 arm_j = Vec3::Zero();                      ///< m, x_c − x_j
  Vec3 relative_velocity = Vec3::Zero();          ///< m/s, v (contact point, j minus i)
  Vec3 relative_angular_velocity = Vec3::Zero();  ///< rad/s, ω = ω_i − ω_j
  Vec3 mean_angular_velocity = Vec3::Zero();      ///< rad/s, ω̄ = (ω_i + ω_j)/2
  double reduced_mass = 0.0;                      ///< kg, m* (damping only)
  double reduced_inertia = 0.0;                   ///< kg·m², I* (damping only)
  double dt = 0.0;                                ///< s
};

/// The kinematics above from two bodies (velocities at the time the step loop evaluates the
/// bond; the half-step velocities of velocity Verlet are the ones that moved the centres).
/// with_inertia false leaves m* and I* at zero (they serve only the bond dashpots).
inline BondKinematics bond_kinematics(const BodyMotion& i, const BodyMotion& j,
                                      const Vec3& previous_normal, double dt,
                                      bool with_inertia = true);

struct BondLoads {
  Vec3 force_i = Vec3::Zero(), force_j = Vec3::Zero();    ///< N
  Vec3 torque_i = Vec3::Zero(), torque_j = Vec3::Zero();  ///< N·m, about each centre
};

enum class FailureMode : std::uint8_t { none = 0, tensile = 1, shear = 2 };

struct BondFailure {
  double tensile_stress = 0.0;  ///< Pa, σ (negative in compression)
  double shear_stress = 0.0;    ///< Pa, τ
  double tensile_index = 0.0;   ///< σ/σc
  double shear_index = 0.0;     ///< τ/τc
  FailureMode mode = FailureMode::none;
};

struct BondUpdate {
  BondState state;
  BondLoads loads;
  BondFailure failure;
};

/// Step 1: the state carried into the current contact plane.
inline BondState rotate_into_plane(const BondState& s, const BondKinematics& k);
/// Steps 1–2: the state after this step's increments.
inline BondState advance(const BondParameters& p, const BondState& s, const BondKinematics& k);
/// Step 3: loads on both bodies of a state (plus dashpots when ζ > 0).
inline BondLoads bond_loads(const BondParameters& p, const BondState& s, const BondKinematics& k);
/// The mode of step 4 from the two indices σ/σc and τ/τc.
inline FailureMode failure_mode(double tensile_index, double shear_index) {
  if (tensile_index >= 1.0 && tensile_index >= shear_index) return FailureMode::tensile;
  if (shear_index >= 1.0) return FailureMode::shear;
  return FailureMode::none;
}
/// Step 4: stresses, failure indices and mode of a state.
inline BondFailure bond_failure(const BondParameters& p, const BondState& s);
/// Steps 1–4.
inline BondUpdate update_parallel_bond(const BondParameters& p, const BondState& s,
                                       const BondKinematics& k);

// Definitions, inline so that the step loop's bond pass compiles into one loop body.

namespace detail {

/// 1/(1/a + 1/b): the reduced value of two bodies, infinite ones (tools) included.
inline double reduced(double a, double b) {
  return 1.0 / (1.0 / a + 1.0 / b);
}

inline Vec3 in_plane(const Vec3& v, const Vec3& n) {
  return v - v.dot(n) * n;
}

/// |θ|² below which Spin takes the series of its coefficients (θ = 1e-3).
inline constexpr double kSpinSeriesLimit = 1e-6;

/// The rotation by the vector θ (Rodrigues): v ↦ v + a θ×v + b θ×(θ×v), a = sin θ/θ,
/// b = (1 − cos θ)/θ², by their series below θ = 1e-3 (truncation below 1e-19): no
/// trigonometry in the usual case.
struct Spin {
  Vec3 theta;
  double a = 1.0, b = 0.5;
  explicit Spin(const Vec3& t) : theta(t) {
    const double t2 = t.squaredNorm();
    if (t2 < kSpinSeriesLimit) {
      a = 1.0 - t2 / 6.0 * (1.0 - t2 / 20.0);
      b = 0.5 - t2 / 24.0 * (1.0 - t2 / 30.0);
    } else {
      const double r = std::sqrt(t2);
      a = std::sin(r) / r;
      b = (1.0 - std::cos(r)) / t2;
    }
  }
  Vec3 operator()(const Vec3& v) const {
    const Vec3 c = theta.cross(v);
    return v + a * c + b * theta.cross(c);
  }
};

/// The smallest rotation taking unit u onto unit w: with c = u × w, d = u · w,
/// R v = d v + c × v + c (c · v)/(1 + d) (Rodrigues with sin φ = |c|, cos φ = d). Undefined
/// for w = −u; a normal never flips in one step.
struct Tilt {
  Vec3 c;
  double d, e;
  Tilt(const Vec3& u, const Vec3& w) : c(u.cross(w)), d(u.dot(w)), e(1.0 / (1.0 + d)) {}
  Vec3 operator()(const Vec3& v) const { return d * v + c.cross(v) + (c.dot(v) * e) * c; }
};

}  // namespace detail

inline BondKinematics bond_kinematics(const BodyMotion& i, const BodyMotion& j,
                                      const Vec3& previous_normal, double dt, bool with_inertia) {
  const Vec3 d = j.position - i.position;
  const double distance = d.norm();
  const double gap = distance - i.radius - j.radius;
  BondKinematics k;
  k.normal = d / distance;
  k.previous_normal = previous_normal;
  k.arm_i = (i.radius + 0.5 * gap) * k.normal;
  k.arm_j = -(j.radius + 0.5 * gap) * k.normal;
  k.relative_velocity = (j.velocity + j.angular_velocity.cross(k.arm_j)) -
                        (i.velocity + i.angular_velocity.cross(k.arm_i));
  k.relative_angular_velocity = i.angular_velocity - j.angular_velocity;
  k.mean_angular_velocity = 0.5 * (i.angular_velocity + j.angular_velocity);
  if (with_inertia) {
    k.reduced_mass = detail::reduced(i.mass, j.mass);
    k.reduced_inertia = detail::reduced(i.moment_of_inertia, j.moment_of_inertia);
  }
  k.dt = dt;
  return k;
}

inline BondState rotate_into_plane(const BondState& s, const BondKinematics& k) {
  if (k.previous_normal.squaredNorm() == 0.0) return s;  // formed this step: nothing to carry
  // Turn with the mean spin first: for a rigidly rotating pair that alone takes n_prev to n,
  // and the tilt that follows is the identity, so no spurious load builds up.
  const detail::Spin spin(k.mean_angular_velocity * k.dt);
  const detail::Tilt tilt(spin(k.previous_normal), k.normal);
  BondState out = s;
  // The projection only removes round-off; the rotation already keeps both in the plane.
  out.shear_force = detail::in_plane(tilt(spin(s.shear_force)), k.normal);
  out.bending_moment = detail::in_plane(tilt(spin(s.bending_moment)), k.normal);
  return out;
}

inline BondState advance(const BondParameters& p, const BondState& s, const BondKinematics& k) {
  const Vec3& n = k.normal;
  const double vn = k.relative_velocity.dot(n);
  const Vec3 vs = k.relative_velocity - vn * n;
  const double wn = k.relative_angular_velocity.dot(n);
  const Vec3 wb = k.relative_angular_velocity - wn * n;
  BondState out = rotate_into_plane(s, k);
  out.normal_force += p.normal_stiffness * p.area() * vn * k.dt;
  out.shear_force -= p.shear_stiffness * p.area() * k.dt * vs;
  out.twisting_moment -= p.shear_stiffness * p.polar_moment() * wn * k.dt;
  out.bending_moment -= p.normal_stiffness * p.bending_moment_of_area() * k.dt * wb;
  return out;
}

inline BondLoads bond_loads(const BondParameters& p, const BondState& s, const BondKinematics& k) {
  const Vec3& n = k.normal;
  Vec3 force_j = -s.normal_force * n + s.shear_force;
  Vec3 moment_i = s.twisting_moment * n + s.bending_moment;
  // Between two driven spheres (m* and I* infinite) both ends move as prescribed: the dashpot
  // cannot act, and ∞ · 0 must not reach the loads.
  if (p.damping_ratio > 0.0 && std::isfinite(k.reduced_mass) && std::isfinite(k.reduced_inertia)) {
    const double zeta2 = 2.0 * p.damping_ratio;
    const double m = k.reduced_mass, inertia = k.reduced_inertia;
    const double cn = zeta2 * std::sqrt(m * p.normal_stiffness * p.area());
    const double cs = zeta2 * std::sqrt(m * p.shear_stiffness * p.area());
    const double ct = zeta2 * std::sqrt(inertia * p.shear_stiffness * p.polar_moment());
    const double cb = zeta2 * std::sqrt(inertia * p.normal_stiffness * p.bending_moment_of_area());
    const double vn = k.relative_velocity.dot(n);
    const double wn = k.relative_angular_velocity.dot(n);
    force_j -= cn * vn * n + cs * (k.relative_velocity - vn * n);
    moment_i -= ct * wn * n + cb * (k.relative_angular_velocity - wn * n);
  }
  BondLoads out;
  out.force_j = force_j;
  out.force_i = -force_j;
  out.torque_i = k.arm_i.cross(out.force_i) + moment_i;
  out.torque_j = k.arm_j.cross(out.force_j) - moment_i;
  return out;
}

inline BondFailure bond_failure(const BondParameters& p, const BondState& s) {
  // With A = πR², I = πR⁴/4, J = πR⁴/2: R/I = 4/(A R) and R/J = 2/(A R), so both stresses
  // share the factor 1/A (two divisions instead of four).
  const double inv_area = 1.0 / p.area(), inv_radius = 1.0 / p.radius;
  BondFailure f;
  f.tensile_stress = (s.normal_force + 4.0 * s.bending_moment.norm() * inv_radius) * inv_area;
  f.shear_stress =
      (s.shear_force.norm() + 2.0 * std::abs(s.twisting_moment) * inv_radius) * inv_area;
  f.tensile_index = f.tensile_stress / p.critical_normal_stress;
  f.shear_index = f.shear_stress / p.critical_shear_stress;
  f.mode = failure_mode(f.tensile_index, f.shear_index);
  return f;
}

inline BondUpdate update_parallel_bond(const BondParameters& p, const BondState& s,
                                       const BondKinematics& k) {
  BondUpdate u;
  u.state = advance(p, s, k);
  u.loads = bond_loads(p, u.state, k);
  u.failure = bond_failure(p, u.state);
  return u;
}

}  // namespace stalk::bond
