// Hertz–Mindlin kernel (DESIGN §5) against closed forms and hand values.
#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Geometry>

#include "contact/hertz_mindlin.h"
#include "support.h"

using namespace stalk;
using contact::ContactKinematics;
using contact::ContactState;
using contact::Vec3;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A pair with round numbers: E* = 1e8 Pa, G* = 4e7 Pa, so that at R* = 1 mm, δ = 10 µm:
// √R* δ^(3/2) = 1e-9 m², Fn = 0.1333 N, Sn = 2e4 N/m, St = 3.2e4 N/m.
contact::HertzMindlinPair round_pair(double static_friction = 0.5) {
  contact::HertzMindlinPair p;
  p.youngs_modulus = 1e8;
  p.shear_modulus = 4e7;
  p.static_friction = static_friction;
  return p;
}

ContactKinematics round_kinematics(const Vec3& velocity = Vec3::Zero()) {
  return {.r_star = 1e-3,
          .m_star = 1e-6,
          .overlap = 1e-5,
          .normal = Vec3::UnitZ(),
          .relative_velocity = velocity};
}

void check_vec(const Vec3& measured, const Vec3& expected, double rel) {
  INFO("measured " << measured.transpose() << ", expected " << expected.transpose());
  CHECK((measured - expected).norm() <= rel * expected.norm());
}

}  // namespace

TEST_CASE("pair parameters of tomato-tomato and tomato-steel against hand values", "[contact]") {
  // Tomato: G = 110 MPa, ν = 0.2, E = 264 MPa; steel: G = 79 GPa, ν = 0.3, E = 205.4 GPa.
  const auto tt = contact::make_pair(1.1e8, 0.2, 1.1e8, 0.2, 0.5, 0.7, 0.1);
  STALK_CHECK_REL(tt.youngs_modulus, 1.375e8, 1e-12);        // 264e6 / (2 · 0.96)
  STALK_CHECK_REL(tt.shear_modulus, 3.0555555556e7, 1e-10);  // 110e6 / 3.6
  STALK_CHECK_REL(tt.beta, -0.215453762, 1e-8);              // ln 0.5 / √(ln² 0.5 + π²)
  STALK_CHECK_REL(tt.normal_damping, 0.3933629518, 1e-8);    // −2 √(5/6) β
  STALK_CHECK_REL(tt.tangential_damping, 0.3933629518, 1e-8);
  CHECK(tt.static_friction == 0.7);
  CHECK(tt.rolling_friction == 0.1);

  const auto ts = contact::make_pair(1.1e8, 0.2, 7.9e10, 0.3, 0.1, 0.5, 0.1);
  STALK_CHECK_REL(ts.youngs_modulus, 274665360.2, 1e-9);
  STALK_CHECK_REL(ts.shear_modulus, 61030852.54, 1e-9);
  STALK_CHECK_REL(ts.beta, -0.5911550338, 1e-9);
  // The pair is symmetric in its materials.
  const auto st = contact::make_pair(7.9e10, 0.3, 1.1e8, 0.2, 0.1, 0.5, 0.1);
  STALK_CHECK_REL(st.youngs_modulus, ts.youngs_modulus, 1e-14);
  STALK_CHECK_REL(st.shear_modulus, ts.shear_modulus, 1e-14);

  const auto elastic = contact::make_pair(1.1e8, 0.2, 1.1e8, 0.2, 1.0, 0.7, 0.1,
                                          contact::DampingForm::exact_restitution);
  CHECK(elastic.beta == 0.0);
  CHECK(elastic.normal_damping == 0.0);
  CHECK(elastic.tangential_damping == 0.0);
}

TEST_CASE("effective values allow walls of infinite radius and mass", "[contact]") {
  STALK_CHECK_REL(contact::effective(2.0, 2.0), 1.0, 1e-15);
  STALK_CHECK_REL(contact::effective(1.0, 3.0), 0.75, 1e-15);
  CHECK(contact::effective(0.75e-3, kInf) == 0.75e-3);
  CHECK(contact::effective(kInf, 2e-6) == 2e-6);
  CHECK(std::isinf(contact::effective(kInf, kInf)));
}

TEST_CASE("restitution of the dimensionless ODE: limits and input checks", "[contact]") {
  STALK_CHECK_REL(contact::restitution_of_damping(0.0), 1.0, 1e-9);  // elastic Hertz impact
  CHECK(contact::damping_for_restitution(1.0) == 0.0);
  CHECK_THROWS_AS(contact::damping_for_restitution(0.0), std::invalid_argument);
  CHECK_THROWS_AS(contact::damping_for_restitution(1.5), std::invalid_argument);
  // More damping, less restitution.
  CHECK(contact::restitution_of_damping(0.5) < contact::restitution_of_damping(0.2));
}

TEST_CASE("normal force and stiffness against the closed forms", "[contact]") {
  STALK_CHECK_REL(contact::hertz_normal_force(1e8, 1e-3, 1e-5), 0.4 / 3, 1e-12);
  STALK_CHECK_REL(contact::normal_stiffness(1e8, 1e-3, 1e-5), 2e4, 1e-12);
  STALK_CHECK_REL(contact::tangential_stiffness(4e7, 1e-3, 1e-5), 3.2e4, 1e-12);

  ContactState state;
  const auto f = contact::hertz_mindlin(round_pair(), round_kinematics(), 1e-7, state);
  STALK_CHECK_REL(f.normal_force, 0.4 / 3, 1e-12);
  check_vec(f.force, Vec3(0, 0, 0.4 / 3), 1e-12);
  CHECK(f.tangential_force.norm() == 0.0);
  CHECK_FALSE(f.is_sliding);
}

TEST_CASE("normal stiffness is the derivative of the normal force", "[contact]") {
  for (const double overlap : {1e-7, 1e-6, 1e-5, 3e-5}) {
    const double h = overlap * 1e-4;
    const double derivative = (contact::hertz_normal_force(1.375e8, 0.375e-3, overlap + h) -
                               contact::hertz_normal_force(1.375e8, 0.375e-3, overlap - h)) /
                              (2 * h);
    STALK_CHECK_REL(contact::normal_stiffness(1.375e8, 0.375e-3, overlap), derivative, 1e-7);
  }
}

TEST_CASE("normal damping against a hand value, the normal force is never attractive",
          "[contact]") {
  auto pair = round_pair();
  pair.normal_damping = 0.3933629518;  // e = 0.5, EDEM form
  ContactState state;
  // Approaching at 0.1 m/s: 0.13333 + γn √(Sn m*) · 0.1 = 0.13333 + 0.0055630 N.
  const auto in = contact::hertz_mindlin(pair, round_kinematics(Vec3(0, 0, -0.1)), 1e-7, state);
  STALK_CHECK_REL(in.normal_force, 0.1388963255, 1e-9);
  // Separating at 5 m/s the dashpot (0.278 N) exceeds the spring: clamped at zero.
  const auto out = contact::hertz_mindlin(pair, round_kinematics(Vec3(0, 0, 5)), 1e-7, state);
  CHECK(out.normal_force == 0.0);
  CHECK(out.force.z() == 0.0);
}

TEST_CASE("tangential damping against a hand value", "[contact]") {
  auto pair = round_pair();
  pair.tangential_damping = 0.5;
  ContactState state;
  // −St · 1 nm − γt √(St m*) · 1 mm/s = −3.2e-5 − 0.5 · √0.032 · 1e-3 N.
  const auto f = contact::hertz_mindlin(pair, round_kinematics(Vec3(1e-3, 0, 0)), 1e-6, state);
  check_vec(f.tangential_force, Vec3(-1.214427191e-4, 0, 0), 1e-9);
  CHECK_FALSE(f.is_sliding);
}

TEST_CASE("zero overlap gives zero force and ends the contact", "[contact]") {
  const auto pair = contact::make_pair(1.1e8, 0.2, 7.9e10, 0.3, 0.3, 0.5, 0.1);
  for (const double overlap : {0.0, -1e-6}) {
    ContactState state{Vec3(1e-6, 0, 0)};
    auto kin = round_kinematics(Vec3(0.3, 0, -1));
    kin.overlap = overlap;
    const auto f = contact::hertz_mindlin(pair, kin, 1e-7, state);
    CHECK(f.force.norm() == 0.0);
    CHECK(f.normal_force == 0.0);
    CHECK(state.tangential_spring.norm() == 0.0);
  }
}

TEST_CASE("a small tangential displacement gives Ft = -St dt", "[contact]") {
  ContactState state;
  // 1 mm/s over 1 µs: δt = 1 nm along x, Ft = −3.2e4 · 1e-9 N; far below μs Fn = 0.0667 N.
  const auto f =
      contact::hertz_mindlin(round_pair(), round_kinematics(Vec3(1e-3, 0, 0)), 1e-6, state);
  check_vec(state.tangential_spring, Vec3(1e-9, 0, 0), 1e-12);
  check_vec(f.tangential_force, Vec3(-3.2e-5, 0, 0), 1e-12);
  check_vec(f.force, Vec3(-3.2e-5, 0, 0.4 / 3), 1e-12);
  CHECK_FALSE(f.is_sliding);
  // A second step adds to the history.
  const auto g =
      contact::hertz_mindlin(round_pair(), round_kinematics(Vec3(0, 2e-3, 0)), 1e-6, state);
  check_vec(g.tangential_force, Vec3(-3.2e-5, -6.4e-5, 0), 1e-12);
}

TEST_CASE("the Coulomb cap holds and the history is rescaled when sliding", "[contact]") {
  SECTION("without damping") {
    ContactState state;
    // δt = 10 µm would give 0.32 N > μs Fn = 0.5 · 0.13333 N.
    const auto f =
        contact::hertz_mindlin(round_pair(), round_kinematics(Vec3(1, 0, 0)), 1e-5, state);
    CHECK(f.is_sliding);
    check_vec(f.tangential_force, Vec3(-0.2 / 3, 0, 0), 1e-12);
    check_vec(state.tangential_spring, Vec3(0.2 / 3 / 3.2e4, 0, 0), 1e-12);  // μs Fn / St
  }
  SECTION("with damping: |Ft| = μs Fn, the spring carries the cap less the dashpot") {
    auto pair = round_pair(0.3);
    pair.tangential_damping = 0.5;
    ContactState state;
    const Vec3 v(0.6, -0.8, 0);
    const auto f = contact::hertz_mindlin(pair, round_kinematics(v), 1e-5, state);
    CHECK(f.is_sliding);
    STALK_CHECK_REL(f.tangential_force.norm(), 0.3 * 0.4 / 3, 1e-12);
    check_vec(f.tangential_force, -0.04 * v, 1e-12);
    const double dashpot = 0.5 * std::sqrt(3.2e4 * 1e-6);  // γt √(St m*)
    check_vec(state.tangential_spring, (0.04 - dashpot) * v / 3.2e4, 1e-12);
  }
}

TEST_CASE("the history is rotated into the new contact plane, keeping its magnitude", "[contact]") {
  ContactState state{Vec3(3e-9, 4e-9, 0)};
  auto kin = round_kinematics();
  kin.normal = Vec3(0, 0.6, 0.8);
  const auto f = contact::hertz_mindlin(round_pair(), kin, 1e-6, state);
  const Vec3& s = state.tangential_spring;
  CHECK(std::abs(s.dot(kin.normal)) <= 1e-12 * s.norm());
  STALK_CHECK_REL(s.norm(), 5e-9, 1e-12);
  // The projection (3, 2.56, −1.92) nm, rescaled to 5 nm.
  check_vec(s, Vec3(3.4197056444, 2.9181488166, -2.1886116124) * 1e-9, 1e-9);
  check_vec(f.tangential_force, -3.2e4 * s, 1e-12);
  CHECK_FALSE(f.is_sliding);
}

TEST_CASE("forces are frame invariant: rotating all vectors rotates the results", "[contact]") {
  const auto pair = contact::make_pair(1.1e8, 0.2, 1.1e8, 0.2, 0.5, 0.3, 0.1);
  const Eigen::Matrix3d rot =
      Eigen::AngleAxisd(1.1, Vec3(1, -2, 0.5).normalized()).toRotationMatrix();
  const Vec3 n = Vec3(0.2, 0.3, 0.9).normalized();
  // Sticking (small tangential speed) and sliding (large), each with a history off-plane.
  for (const double speed : {1e-3, 2.0}) {
    INFO("tangential speed " << speed);
    ContactKinematics a{.r_star = 0.375e-3,
                        .m_star = 0.9e-6,
                        .overlap = 4e-6,
                        .normal = n,
                        .relative_velocity = Vec3(speed, -0.4 * speed, -0.05)};
    ContactKinematics b = a;
    b.normal = rot * a.normal;
    b.relative_velocity = rot * a.relative_velocity;
    ContactState sa{Vec3(2e-8, 1e-8, -3e-8)}, sb{rot * sa.tangential_spring};
    const auto fa = contact::hertz_mindlin(pair, a, 1e-6, sa);
    const auto fb = contact::hertz_mindlin(pair, b, 1e-6, sb);
    CHECK(fa.is_sliding == (speed > 1));
    CHECK(fb.is_sliding == fa.is_sliding);
    STALK_CHECK_REL(fb.normal_force, fa.normal_force, 1e-12);
    check_vec(fb.force, rot * fa.force, 1e-12);
    check_vec(fb.tangential_force, rot * fa.tangential_force, 1e-12);
    check_vec(sb.tangential_spring, rot * sa.tangential_spring, 1e-12);
  }
}

TEST_CASE("rolling torque opposes the spin with magnitude mu_r Fn R while the body turns",
          "[contact]") {
  // Capacity μr Fn R = 0.1 · 2 N · 1 mm = 2e-4 N·m; I = 1e-12 kg·m², Δt = 1e-7 s, so the
  // torque can take at most 2e-4 · 1e-7 / 1e-12 = 20 rad/s off the spin in one step.
  const double c = 0.1 * 2.0 * 1e-3, ii = 1e12, dt = 1e-7;
  // Turning fast: the full capacity against the spin, whatever its rate.
  check_vec(contact::rolling_torque(c, Vec3(0, 0, -500), Vec3::Zero(), ii, dt), Vec3(0, 0, 2e-4),
            1e-12);
  check_vec(contact::rolling_torque(c, Vec3(0, 300, 400), Vec3::Zero(), ii, dt),
            Vec3(0, -1.2e-4, -1.6e-4), 1e-12);
  // Against the spin the other torques would give (ω* = (0, 0, 50) rad/s from ω = 0).
  check_vec(contact::rolling_torque(c, Vec3::Zero(), Vec3(0, 0, 5e-4), ii, dt), Vec3(0, 0, -2e-4),
            1e-12);
  // Slow: exactly what stops the spin in this step, never reversing it (ω* = (0, 8, 0) rad/s).
  const Vec3 w(0, 10, 0), other(0, -2e-5, 0);
  const Vec3 t = contact::rolling_torque(c, w, other, ii, dt);
  check_vec(t, Vec3(0, -8e-5, 0), 1e-12);
  CHECK((w + dt * ii * (other + t)).norm() < 1e-12);
  // A torque below the capacity on a body at rest is held: it stays at rest.
  check_vec(contact::rolling_torque(c, Vec3::Zero(), Vec3(1e-4, 0, 0), ii, dt), Vec3(-1e-4, 0, 0),
            1e-12);
  CHECK(contact::rolling_torque(c, Vec3::Zero(), Vec3::Zero(), ii, dt).norm() == 0.0);
  CHECK(contact::rolling_torque(0.0, Vec3(1, 0, 0), Vec3::Zero(), ii, dt).norm() == 0.0);
  CHECK(contact::rolling_torque(c, Vec3(1, 0, 0), Vec3::Zero(), 0.0, dt).norm() == 0.0);
  // No step (a refresh of the loads): the full capacity along the present spin.
  check_vec(contact::rolling_torque(c, Vec3(1, 0, 0), Vec3::Zero(), ii, 0.0), Vec3(-2e-4, 0, 0),
            1e-12);
}

TEST_CASE("Rayleigh time step of a tomato particle against a hand value", "[contact]") {
  // π · 0.75e-3 · √(1000 / 1.1e8) / (0.1631 · 0.2 + 0.8766)
  STALK_CHECK_REL(contact::rayleigh_time_step(0.75e-3, 1000, 1.1e8, 0.2), 7.81350354e-6, 1e-8);
}
