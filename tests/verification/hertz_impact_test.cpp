// Normal impacts driven by the Hertz–Mindlin kernel (DESIGN §5, §7) against Hertz theory and
// against an independent RK4 integration of the same damped ODE. Tomato-stalk particle
// (r = 0.75 mm, ρ = 1000 kg/m³, G = 110 MPa, ν = 0.2) on a steel wall (G = 79 GPa, ν = 0.3)
// or on a second tomato particle.
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "contact/hertz_mindlin.h"
#include "sim_support.h"

using namespace stalk;
using contact::HertzMindlinPair;
using contact::Vec3;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = std::numbers::pi;
constexpr double kRadius = 0.75e-3, kDensity = 1000, kShear = 1.1e8, kPoisson = 0.2;
constexpr double kSteelShear = 7.9e10, kSteelPoisson = 0.3;
const double kMass = 4.0 / 3.0 * kPi * kRadius * kRadius * kRadius * kDensity;

enum class Target { wall, sphere };

HertzMindlinPair pair_for(Target t, double e, contact::DampingForm form) {
  const double g = t == Target::wall ? kSteelShear : kShear;
  const double nu = t == Target::wall ? kSteelPoisson : kPoisson;
  return contact::make_pair(kShear, kPoisson, g, nu, e, 0.5, 0.1, form);
}

// E* written out here, apart from make_pair: E = 2G(1 + ν), 1/E* = Σ (1 − ν²)/E.
double e_star(Target t) {
  const auto compliance = [](double g, double nu) { return (1 - nu * nu) / (2 * g * (1 + nu)); };
  return 1.0 /
         (compliance(kShear, kPoisson) + (t == Target::wall ? compliance(kSteelShear, kSteelPoisson)
                                                            : compliance(kShear, kPoisson)));
}
double r_star(Target t) {
  return t == Target::wall ? kRadius : kRadius / 2;
}
double m_star(Target t) {
  return t == Target::wall ? kMass : kMass / 2;
}

// Hertz theory for an elastic impact at relative speed v.
double hertz_duration(Target t, double v) {
  return 2.87 * std::pow(m_star(t) * m_star(t) / (r_star(t) * e_star(t) * e_star(t) * v), 0.2);
}
double hertz_peak_overlap(Target t, double v) {
  return std::pow(15 * m_star(t) * v * v / (16 * e_star(t) * std::sqrt(r_star(t))), 0.4);
}

struct Impact {
  double duration = 0, peak_overlap = 0, restitution = 0;
};

// Velocity Verlet (kick, drift, force at the new positions with the half-step velocities,
// kick) of a head-on impact along a slanted line, the kernel giving the contact force. The
// wall is the plane through the origin normal to the line; a sphere target moves too.
Impact verlet_impact(Target t, const HertzMindlinPair& pair, double v, double steps) {
  const Vec3 line = Vec3(1, 2, 2) / 3;
  const bool is_wall = t == Target::wall;
  const double dt = hertz_duration(t, v) / steps;
  const double m_j = is_wall ? kInf : kMass;
  Vec3 xi = (kRadius + 2.3 * v * dt) * line, xj = is_wall ? Vec3::Zero() : Vec3(-kRadius * line);
  Vec3 vi = (is_wall ? -v : -v / 2) * line, vj = (is_wall ? 0 : v / 2) * line;
  Vec3 ai = Vec3::Zero(), aj = Vec3::Zero();
  contact::ContactState state;
  Impact out;
  double time = 0, previous = -2.3 * v * dt, start = -1;
  for (long step = 0; step < static_cast<long>(100 * steps); ++step) {
    const Vec3 hi = vi + 0.5 * dt * ai, hj = vj + 0.5 * dt * aj;
    xi += dt * hi, xj += dt * hj, time += dt;
    const Vec3 gap = is_wall ? Vec3(xi.dot(line) * line) : Vec3(xi - xj);
    const double overlap = (is_wall ? kRadius : 2 * kRadius) - gap.norm();
    const contact::ContactKinematics kin{
        .r_star = contact::effective(kRadius, is_wall ? kInf : kRadius),
        .m_star = contact::effective(kMass, m_j),
        .overlap = overlap,
        .normal = gap.normalized(),
        .relative_velocity = hi - hj};
    const Vec3 f = contact::hertz_mindlin(pair, kin, dt, state).force;
    ai = f / kMass, aj = is_wall ? Vec3(Vec3::Zero()) : Vec3(-f / m_j);
    vi = hi + 0.5 * dt * ai, vj = hj + 0.5 * dt * aj;
    const double crossing = time - dt * overlap / (overlap - previous);  // where overlap = 0
    if (overlap > 0 && previous <= 0) start = crossing;
    out.peak_overlap = std::max(out.peak_overlap, overlap);
    if (start >= 0 && overlap <= 0) {
      out.duration = crossing - start;
      out.restitution = (vi - vj).dot(line) / v;
      return out;
    }
    previous = overlap;
  }
  FAIL("the impact did not end");
  return out;
}

// Restitution from a fine fixed-step RK4 of m* δ'' = −max(0, kn δ^(3/2) + c δ^(1/4) δ'),
// c = −2 √(5/6) β √(2 E* √R* m*), written apart from the kernel; `clamp` = false lets the
// force turn attractive and ends the contact at δ = 0 instead.
double rk4_restitution(Target t, double e, double v, bool clamp) {
  const double l = std::log(e), beta = l / std::sqrt(l * l + kPi * kPi);
  const double es = e_star(t), rs = r_star(t), ms = m_star(t);
  const double kn = 4.0 / 3.0 * es * std::sqrt(rs);
  const double c = -2 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(2 * es * std::sqrt(rs) * ms);
  const auto acc = [&](double d, double dv) {
    if (d <= 0) return 0.0;
    const double f = kn * std::pow(d, 1.5) + c * std::pow(d, 0.25) * dv;
    return -(clamp ? std::max(0.0, f) : f) / ms;
  };
  const double h = hertz_duration(t, v) / 2e5;
  double d = 0, dv = v;
  for (long step = 0; step < 4000000; ++step) {
    const double k1x = dv, k1v = acc(d, dv);
    const double k2x = dv + h / 2 * k1v, k2v = acc(d + h / 2 * k1x, k2x);
    const double k3x = dv + h / 2 * k2v, k3v = acc(d + h / 2 * k2x, k3x);
    const double k4x = dv + h * k3v, k4v = acc(d + h * k3x, k4x);
    const double nd = d + h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    const double nv = dv + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (nd <= 0) return -(dv + (nv - dv) * d / (d - nd)) / v;
    d = nd, dv = nv;
  }
  return -1;
}

}  // namespace

TEST_CASE("elastic impacts follow Hertz theory: contact duration and peak overlap",
          "[contact][verification]") {
  // 2.87 is a rounding of 2 √π Γ(7/5)/Γ(9/10) (15/16)^(2/5) = 2.868; both are shown.
  const double exact_factor = 2 * std::sqrt(kPi) * std::tgamma(1.4) / std::tgamma(0.9);
  for (const Target t : {Target::wall, Target::sphere}) {
    for (const double v : {0.2, 2.0}) {
      const auto pair = pair_for(t, 1.0, contact::DampingForm::edem);
      const Impact m = verlet_impact(t, pair, v, 4000);
      const double tc = hertz_duration(t, v), dmax = hertz_peak_overlap(t, v);
      const double tc_exact = exact_factor * dmax / v;
      std::printf(
          "[hertz impact] %-6s v = %.1f m/s: t_c = %.5e s (theory 2.87: %.5e, error %+.3f %%; "
          "exact: %+.1e), delta_max = %.5e m (theory %.5e, error %+.1e), e = %.6f\n",
          t == Target::wall ? "wall" : "sphere", v, m.duration, tc, 100 * (m.duration / tc - 1),
          100 * (m.duration / tc_exact - 1), m.peak_overlap, dmax,
          100 * (m.peak_overlap / dmax - 1), m.restitution);
      STALK_CHECK_REL(m.duration, tc, 0.01);
      STALK_CHECK_REL(m.peak_overlap, dmax, 0.01);
      STALK_CHECK_REL(m.peak_overlap, dmax, 1e-4);
      STALK_CHECK_REL(m.duration, tc_exact, 1e-4);  // the step's own error
      STALK_CHECK_REL(m.restitution, 1.0, 1e-4);    // no damping: no energy lost
    }
  }
}

TEST_CASE("the reference RK4 reproduces Antypov and Elliott's relation without the clamp",
          "[contact][verification]") {
  // α = −√5 β is EDEM's factor on √(m* kn) δ^(1/4); for a contact that ends at δ = 0 with an
  // attractive force allowed it gives e exactly (Antypov & Elliott 2011).
  for (const double e : {0.1, 0.5, 0.9})
    STALK_CHECK_REL(rk4_restitution(Target::wall, e, 1.0, false), e, 1e-4);
}

TEST_CASE("EDEM-damped impacts match an independent RK4 integration of the same ODE",
          "[contact][verification]") {
  double worst = 0.0;
  for (const Target t : {Target::wall, Target::sphere}) {
    for (int k = 1; k <= 9; ++k) {
      const double e = 0.1 * k, v = 1.0;
      const auto pair = pair_for(t, e, contact::DampingForm::edem);
      const double kernel = verlet_impact(t, pair, v, 4000).restitution;
      const double reference = rk4_restitution(t, e, v, true);
      std::printf(
          "[hertz edem]   %-6s input e = %.1f: measured e = %.5f (RK4 %.5f, kernel vs RK4 "
          "%+.4f %%)\n",
          t == Target::wall ? "wall" : "sphere", e, kernel, reference,
          100 * (kernel / reference - 1));
      STALK_CHECK_REL(kernel, reference, 5e-3);
      worst = std::max(worst, std::abs(kernel / reference - 1));
    }
  }
  test::record_verification("2 restitution", "EDEM form, e = 0.1…0.9, wall and sphere (worst)",
                            "RK4 of the same clamped ODE", 5e-3, worst);
}

TEST_CASE("the exact-restitution damping gives the input restitution at any speed",
          "[contact][verification]") {
  double worst = 0.0;
  for (const Target t : {Target::wall, Target::sphere}) {
    for (const double e : {0.1, 0.3, 0.5, 0.7, 0.9}) {
      const auto pair = pair_for(t, e, contact::DampingForm::exact_restitution);
      for (const double v : {0.1, 3.0}) {
        const double measured = verlet_impact(t, pair, v, 4000).restitution;
        std::printf(
            "[hertz exact]  %-6s v = %.1f m/s, input e = %.1f: measured e = %.5f "
            "(error %+.4f %%)\n",
            t == Target::wall ? "wall" : "sphere", v, e, measured, 100 * (measured / e - 1));
        STALK_CHECK_REL(measured, e, 0.01);
        worst = std::max(worst, std::abs(measured / e - 1));
      }
    }
  }
  test::record_verification("2 restitution",
                            "exact option, e = 0.1…0.9, v = 0.1 and 3 m/s, wall and sphere (worst)",
                            "input e", 0.01, worst);
}
