#include "contact/hertz_mindlin.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace stalk::contact {

namespace {

// Step of the dimensionless integration (the contact lasts about 3.2 time units at α = 0). The
// x^(1/4) term is not smooth at x = 0, which drops a uniform RK4 to order ~1.3 (e off by 1e-7
// at this step); steps graded geometrically up from kOdeStep·1e-6 restore it: halving the step
// then changes e by about 1e-10. The clamped contact ends at x > 0, away from the singularity.
constexpr double kOdeStep = 1e-4;
constexpr double kOdeFirstStep = 1e-10;
constexpr double kOdeGrowth = 1.05;

struct OdeState {
  double x, v;
};

// Acceleration of the clamped dimensionless ODE x'' = −max(0, x^(3/2) + α x^(1/4) x').
double ode_acceleration(double alpha, const OdeState& s) {
  if (s.x <= 0) return 0.0;
  const double root = std::sqrt(s.x);
  return -std::max(0.0, s.x * root + alpha * std::sqrt(root) * s.v);
}

}  // namespace

double damping_ratio(double restitution) {
  const double l = std::log(restitution);
  return l / std::sqrt(l * l + std::numbers::pi * std::numbers::pi);
}

double restitution_of_damping(double alpha) {
  OdeState s{0.0, 1.0};
  double h = kOdeFirstStep;
  const auto f = [alpha](const OdeState& q) { return OdeState{q.v, ode_acceleration(alpha, q)}; };
  const auto add = [](const OdeState& q, const OdeState& d, double c) {
    return OdeState{q.x + c * d.x, q.v + c * d.v};
  };
  // Far beyond any contact duration (s ≈ 3.2 at α = 0; heavy damping lengthens the way out).
  constexpr int kMaxSteps = 100000000;
  for (int step = 0; step < kMaxSteps; ++step) {
    const OdeState k1 = f(s), k2 = f(add(s, k1, h / 2)), k3 = f(add(s, k2, h / 2)),
                   k4 = f(add(s, k3, h));
    const OdeState next{s.x + h / 6 * (k1.x + 2 * k2.x + 2 * k3.x + k4.x),
                        s.v + h / 6 * (k1.v + 2 * k2.v + 2 * k3.v + k4.v)};
    if (next.x <= 0) {
      // Separation: interpolate the velocity linearly at x = 0.
      const double w = s.x / (s.x - next.x);
      return -(s.v + w * (next.v - s.v));
    }
    // Once the clamp holds on the way out it holds to the end (x^(5/4) + α x' only falls), so
    // the velocity is final.
    if (next.v < 0 && ode_acceleration(alpha, next) == 0.0) return -next.v;
    s = next;
    h = std::min(kOdeStep, h * kOdeGrowth);
  }
  return 0.0;
}

double damping_for_restitution(double restitution) {
  if (!(restitution > 0 && restitution <= 1))
    throw std::invalid_argument("damping_for_restitution: restitution must lie in (0, 1], got " +
                                std::to_string(restitution));
  if (restitution == 1) return 0.0;
  // e(α) falls monotonically from 1 at α = 0. Bracket from EDEM's α = −√5 β, then refine by
  // false position with the Illinois modification.
  const auto g = [restitution](double a) { return restitution_of_damping(a) - restitution; };
  double lo = 0.0, g_lo = 1.0 - restitution;
  double hi = -std::sqrt(5.0) * damping_ratio(restitution), g_hi = g(hi);
  while (g_hi > 0) {
    lo = hi, g_lo = g_hi;
    hi *= 2;
    g_hi = g(hi);
  }
  int side = 0;
  for (int it = 0; it < 200 && hi - lo > 1e-12 * hi; ++it) {
    const double a = (lo * g_hi - hi * g_lo) / (g_hi - g_lo);
    const double g_a = g(a);
    if (std::abs(g_a) < 1e-12) return a;
    if (g_a > 0) {
      lo = a, g_lo = g_a;
      if (side == -1) g_hi /= 2;
      side = -1;
    } else {
      hi = a, g_hi = g_a;
      if (side == 1) g_lo /= 2;
      side = 1;
    }
  }
  return (lo + hi) / 2;
}

HertzMindlinPair make_pair(double shear_modulus_i, double poisson_ratio_i, double shear_modulus_j,
                           double poisson_ratio_j, double restitution, double static_friction,
                           double rolling_friction, DampingForm damping) {
  const double e_i = 2 * shear_modulus_i * (1 + poisson_ratio_i);
  const double e_j = 2 * shear_modulus_j * (1 + poisson_ratio_j);
  HertzMindlinPair p;
  p.youngs_modulus = 1.0 / ((1 - poisson_ratio_i * poisson_ratio_i) / e_i +
                            (1 - poisson_ratio_j * poisson_ratio_j) / e_j);
  p.shear_modulus =
      1.0 / ((2 - poisson_ratio_i) / shear_modulus_i + (2 - poisson_ratio_j) / shear_modulus_j);
  p.restitution = restitution;
  p.beta = damping_ratio(restitution);
  p.static_friction = static_friction;
  p.rolling_friction = rolling_friction;
  p.damping = damping;
  const double edem = -2 * std::sqrt(5.0 / 6.0) * p.beta;
  p.tangential_damping = edem;
  // √(Sn m*) = √(3/2) √(kn m*) δ^(1/4): α on the Tsuji form is √(2/3) α on EDEM's.
  p.normal_damping = damping == DampingForm::edem
                         ? edem
                         : std::sqrt(2.0 / 3.0) * damping_for_restitution(restitution);
  return p;
}

double hertz_normal_force(double youngs_modulus_eff, double r_star, double overlap) {
  if (overlap <= 0) return 0.0;
  return 4.0 / 3.0 * youngs_modulus_eff * std::sqrt(r_star) * overlap * std::sqrt(overlap);
}

double normal_stiffness(double youngs_modulus_eff, double r_star, double overlap) {
  return overlap <= 0 ? 0.0 : 2 * youngs_modulus_eff * std::sqrt(r_star * overlap);
}

double tangential_stiffness(double shear_modulus_eff, double r_star, double overlap) {
  return overlap <= 0 ? 0.0 : 8 * shear_modulus_eff * std::sqrt(r_star * overlap);
}

ContactForces hertz_mindlin(const HertzMindlinPair& pair, const ContactKinematics& kin, double dt,
                            ContactState& state) {
  ContactForces out;
  if (!(kin.overlap > 0)) {
    state.tangential_spring.setZero();
    return out;
  }
  const Vec3& n = kin.normal;
  const double sn = normal_stiffness(pair.youngs_modulus, kin.r_star, kin.overlap);
  const double st = tangential_stiffness(pair.shear_modulus, kin.r_star, kin.overlap);
  const double vn = kin.relative_velocity.dot(n);
  const Vec3 vt = kin.relative_velocity - vn * n;

  const double elastic = sn * kin.overlap * (2.0 / 3.0);  // = 4/3 E* √R* δ^(3/2)
  const double damper_n = pair.normal_damping * std::sqrt(sn * kin.m_star);
  out.normal_force = std::max(0.0, elastic - damper_n * vn);

  Vec3& spring = state.tangential_spring;
  const double length = spring.norm();
  spring -= spring.dot(n) * n;
  if (const double projected = spring.norm(); projected > 0) spring *= length / projected;
  spring += vt * dt;

  const double damper_t = pair.tangential_damping * std::sqrt(st * kin.m_star);
  Vec3 ft = -st * spring - damper_t * vt;
  const double cap = pair.static_friction * out.normal_force;
  if (const double magnitude = ft.norm(); magnitude > cap) {
    ft = magnitude > 0 ? Vec3(ft * (cap / magnitude)) : Vec3(Vec3::Zero());
    spring = -(ft + damper_t * vt) / st;
    out.is_sliding = true;
  }
  out.tangential_force = ft;
  out.elastic_normal_force = elastic;
  out.tangential_stiffness = st;
  out.force = out.normal_force * n + ft;
  return out;
}

double rayleigh_time_step(double radius, double density, double shear_modulus,
                          double poisson_ratio) {
  return std::numbers::pi * radius * std::sqrt(density / shear_modulus) /
         (0.1631 * poisson_ratio + 0.8766);
}

}  // namespace stalk::contact
