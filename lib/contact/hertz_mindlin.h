// Hertz–Mindlin (no slip) contact law with Coulomb friction and EDEM standard rolling friction
// (DESIGN §5), as EDEM documents it, written as small pure kernels over three separate things:
// the parameters of a material pair (HertzMindlinPair), the history of one contact
// (ContactState) and the kinematics of one step (ContactKinematics).
//
// Equations (i, j the two bodies; δn the normal overlap of the physical spheres; n the unit
// normal from j to i; v = v_i − v_j the relative velocity of the contact points, vn = v·n,
// vt = v − vn n):
//   E = 2G(1 + ν),  1/E* = (1 − νi²)/Ei + (1 − νj²)/Ej,  1/G* = (2 − νi)/Gi + (2 − νj)/Gj,
//   1/R* = 1/Ri + 1/Rj,  1/m* = 1/mi + 1/mj   (walls and tools: R, m = ∞, see effective()),
//   Fn = 4/3 E* √R* δn^(3/2),  Sn = 2 E* √(R* δn) = dFn/dδn,  St = 8 G* √(R* δn),
//   β = ln e / √(ln² e + π²),
//   normal:     fn = max(0, Fn − γn √(Sn m*) vn)     (never attractive: clamped at zero),
//   tangential: δt ← |δt| · P(δt)/|P(δt)| + vt Δt,  P(x) = x − (x·n) n  (history rotated into
//               the current contact plane, magnitude kept),
//               ft = −St δt − γt √(St m*) vt;  if |ft| > μs fn:  ft ← μs fn ft/|ft| and
//               δt ← −(ft + γt √(St m*) vt)/St  (sliding; the history matches the Coulomb cap),
//   rolling (EDEM standard, type A): τi = −μr fn Ri ω̂i on each body, Ri the distance from the
//               contact point to the body's centre, ω̂i its own unit spin. All of a body's
//               rolling torques lie along its own spin, so they add to one torque of size
//               Ci = Σ μr fn Ri, resolved once per step as a set-valued (Coulomb-like) law
//               (rolling_torque below): it opposes ω* = ω + Δt τ_other/I, the spin the other
//               torques alone would give, with size min(Ci, I|ω*|/Δt), so it stops a spin it
//               can stop and never reverses one (Moreau's time stepping of dry friction).
//               Taken explicitly, −Ci ω̂(ω) chatters: below the capacity the spin flips by
//               Ci Δt/I every step, a first-order error in the step that drove the bonded
//               specimens' results and miscounted the energy (docs/theory.md §12).
//   Rayleigh step: T_R = π R √(ρ/G) / (0.1631 ν + 0.8766).
// Damping factors γ (DampingForm):
//   edem:              γn = γt = −2 √(5/6) β   (EDEM Creators theory reference guide, "Hertz-
//                      Mindlin (no slip)"; the Tsuji, Tanaka & Ishida 1992 form, Powder Technol.
//                      71, 239). Since √(Sn m*) = √(3/2) √(kn m*) δn^(1/4), kn = 4/3 E*√R*, it
//                      is c = α √(m* kn) δn^(1/4) with α = −√5 β: Antypov & Elliott's relation
//                      (EPL 94 (2011) 50004, eq. 17, as cited by YADE and Woo; paper not read).
//                      That relation gives e exactly for a contact that ends at δn = 0 with an
//                      attractive force allowed (reproduced to 1e-7 by a fine RK4); with the
//                      clamp the contact ends earlier, at fn = 0, and the measured restitution
//                      is higher: e = 0.1 → 0.2527, 0.3 → 0.3971, 0.5 → 0.5503, 0.9 → 0.9020
//                      (cf. Thornton, Cummins & Cleary 2013, Powder Technol. 233, 30, app. B).
//   exact_restitution: γn = √(2/3) α(e), α the root of e_ode(α) = e, where e_ode is the
//                      restitution of the dimensionless clamped ODE (same Tsuji form)
//                          x'' = −max(0, x^(3/2) + α x^(1/4) x'),  x(0) = 0,  x'(0) = 1,
//                      obtained with δ = δ0 x, t = τ s, τ = (m*/kn)^(2/5) v^(−1/5), δ0 = v τ:
//                      e depends on α only, never on the impact velocity, so the root is found
//                      once per pair (RK4 integration, false-position root find; this code's
//                      own derivation, not taken from a paper). Tangential damping stays EDEM's.
//
// Parameters (HertzMindlinPair): E*, G*, e, β, μs, μr, γn, γt; made once per material pair by
// make_pair(). State (ContactState, one row of a contact store): δt, the tangential spring.
// Validity: small overlaps (δn ≪ R*), elastic spheres, 0 < e ≤ 1; no slip in the Mindlin sense
// (St does not soften before sliding). The history is not rotated with the pair's common spin
// (only projected onto the new plane): first-order accurate in the rotation per step.
//
// YAML (interaction parameters live in materials/interactions.yaml, the law in a run file):
//   pairs:
//     - materials: [tomato_bast, steel]
//       restitution: {value: 0.3, source: "..."}
//       static_friction: {value: 0.5, source: "..."}
//       rolling_friction: {value: 0.1, source: "..."}
//   contact: {law: hertz_mindlin, damping: edem}   # or exact_restitution (key proposed, no schema
//   yet)
#pragma once

#include <algorithm>
#include <cmath>

#include "base/vec3.h"

namespace stalk::contact {

using base::Vec3;

/// How the normal damping coefficient follows from the restitution e.
enum class DampingForm {
  edem,               ///< EDEM's −2√(5/6) β √(Sn m*); measured e close to the input
  exact_restitution,  ///< factor calibrated so that a Hertzian impact gives e exactly
};

/// Interaction parameters of one material pair, computed once (make_pair).
struct HertzMindlinPair {
  double youngs_modulus = 0.0;  ///< E* (Pa)
  double shear_modulus = 0.0;   ///< G* (Pa)
  double restitution = 1.0;     ///< e
  double beta = 0.0;            ///< ln e / √(ln² e + π²), ≤ 0
  double static_friction = 0.0;
  double rolling_friction = 0.0;
  DampingForm damping = DampingForm::edem;
  double normal_damping = 0.0;      ///< γn: normal dashpot γn √(Sn m*)
  double tangential_damping = 0.0;  ///< γt: tangential dashpot γt √(St m*)
};

/// History of one contact: the tangential spring δt (m), in the contact plane.
struct ContactState {
  Vec3 tangential_spring = Vec3::Zero();
};

/// What one contact sees in one step. r_star and m_star are the pair's effective radius and
/// mass (effective(); a wall or tool enters with infinite radius and mass).
struct ContactKinematics {
  double r_star = 0.0;                    ///< R* (m)
  double m_star = 0.0;                    ///< m* (kg), finite
  double overlap = 0.0;                   ///< δn (m); ≤ 0 means no contact
  Vec3 normal = Vec3::UnitZ();            ///< unit normal from body j to body i
  Vec3 relative_velocity = Vec3::Zero();  ///< v_i − v_j at the contact point (m/s)
};

struct ContactForces {
  Vec3 force = Vec3::Zero();             ///< on body i (−force on j): fn n + ft (N)
  double normal_force = 0.0;             ///< fn ≥ 0, damped and clamped (N)
  Vec3 tangential_force = Vec3::Zero();  ///< ft (N)
  double elastic_normal_force = 0.0;     ///< 4/3 E* √R* δ^(3/2), undamped (N)
  double tangential_stiffness = 0.0;     ///< St = 8 G* √(R* δ) of this step (N/m)
  bool is_sliding = false;               ///< the Coulomb cap was reached this step
};

/// x with 1/x = 1/a + 1/b; an infinite argument drops out (a wall: effective(r, ∞) = r).
inline double effective(double a, double b) {
  if (std::isinf(a)) return b;
  if (std::isinf(b)) return a;
  return a * b / (a + b);
}

/// β = ln e / √(ln² e + π²) for 0 < e ≤ 1.
double damping_ratio(double restitution);

/// Restitution of a Hertzian impact with damping α √(m* kn) δ^(1/4) vn, clamped at zero force,
/// from an RK4 integration of the dimensionless ODE (velocity-independent). α ≥ 0.
double restitution_of_damping(double alpha);

/// The α ≥ 0 with restitution_of_damping(α) = e, 0 < e ≤ 1 (std::invalid_argument otherwise).
double damping_for_restitution(double restitution);

/// Parameters of a pair from the two materials (shear modulus G in Pa, Poisson ratio ν) and
/// the pair's restitution, static and rolling friction.
HertzMindlinPair make_pair(double shear_modulus_i, double poisson_ratio_i, double shear_modulus_j,
                           double poisson_ratio_j, double restitution, double static_friction,
                           double rolling_friction, DampingForm damping = DampingForm::edem);

/// Fn = 4/3 E* √R* δ^(3/2) (0 for δ ≤ 0).
double hertz_normal_force(double youngs_modulus_eff, double r_star, double overlap);
/// Sn = 2 E* √(R* δ).
double normal_stiffness(double youngs_modulus_eff, double r_star, double overlap);
/// St = 8 G* √(R* δ).
double tangential_stiffness(double shear_modulus_eff, double r_star, double overlap);

/// One step of one contact. Updates the tangential spring in `state`; with no overlap the
/// forces are zero and the spring is reset (the contact has ended).
ContactForces hertz_mindlin(const HertzMindlinPair& pair, const ContactKinematics& kin, double dt,
                            ContactState& state);

/// The rolling torque of one body over a step: −min(C, |ω*|/(Δt/I)) ω̂*, ω* = ω + (Δt/I) τ,
/// from its rolling capacity C = Σ μr fn R over its contacts (N·m), its spin ω at the half step,
/// the sum τ of its other torques and its inverse inertia (0, a held spin: no torque). Δt = 0
/// gives −C ω̂. Zero when ω* = 0.
/// Inline: the gather pass calls it once per particle and step.
inline Vec3 rolling_torque(double capacity, const Vec3& spin, const Vec3& other_torque,
                           double inverse_inertia, double dt) {
  if (!(capacity > 0) || inverse_inertia == 0) return Vec3::Zero();
  const double kick = dt * inverse_inertia;  // Δω per unit torque over the step
  const Vec3 free = spin + kick * other_torque;
  const double w = free.norm();
  if (w == 0) return Vec3::Zero();
  const double size = std::min(capacity, w / kick);  // no step (kick 0): w/0 = ∞, the capacity
  return -(size / w) * free;
}

/// Rayleigh time step T_R = π R √(ρ/G) / (0.1631 ν + 0.8766) (s).
double rayleigh_time_step(double radius, double density, double shear_modulus,
                          double poisson_ratio);

}  // namespace stalk::contact
