// Parallel bond kernel (lib/bond/parallel_bond.h) against closed forms and its invariances.
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>

#include <Eigen/Geometry>

#include "bond/parallel_bond.h"
#include "support.h"

using namespace stalk;
using base::Vec3;
using bond::BodyMotion;
using bond::BondParameters;
using bond::BondState;
using bond::BondUpdate;
using bond::FailureMode;

namespace {

constexpr double kR = 0.75e-3;  // particle radius, m
constexpr double kD0 = 2 * kR;  // centre distance when formed (touching), m

// The paper's bond (Gao et al. 2024): R_B, Sn, St, σc, τc.
BondParameters paper_bond() {
  return {1.0611e-3, 1.0367e10, 7.5859e9, 24e6, 20e6};
}

BodyMotion body(const Vec3& x, const Vec3& v = Vec3::Zero(), const Vec3& w = Vec3::Zero(),
                double r = kR) {
  const double m = 1000.0 * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  return {x, v, w, r, m, 0.4 * m * r * r};
}

struct Pair {
  BodyMotion i, j;
};
using Motion = std::function<Pair(int)>;  // the bodies at the end of step k (k = 0: formed)

// Steps 1..n of a prescribed motion from s0; with failed_at, stops at the first failure.
BondUpdate run(const BondParameters& p, const Motion& motion, int n, double dt,
               const BondState& s0 = {}, int* failed_at = nullptr) {
  const Pair first = motion(0);
  Vec3 previous = (first.j.position - first.i.position).normalized();
  BondUpdate u{s0, {}, {}};
  for (int k = 1; k <= n; ++k) {
    const Pair now = motion(k);
    const auto kin = bond::bond_kinematics(now.i, now.j, previous, dt);
    u = bond::update_parallel_bond(p, u.state, kin);
    previous = kin.normal;
    if (failed_at && u.failure.mode != FailureMode::none) {
      *failed_at = k;
      return u;
    }
  }
  return u;
}

// An oblique frame, so no result hides behind a coordinate axis.
const Vec3 kN = Vec3(1, 2, 2) / 3.0;
const Vec3 kT = Vec3(2, 1, -2) / 3.0;  // ⊥ kN
const Vec3 kB = kN.cross(kT);

// j translates with velocity u from touching i, no spin.
Motion translate_j(const Vec3& u, double dt) {
  return [=](int k) { return Pair{body(Vec3::Zero()), body(kD0 * kN + u * (k * dt), u)}; };
}
// i spins at +w/2, j at −w/2, centres fixed: a pure relative rotation w = ω_i − ω_j.
Motion counter_spin(const Vec3& w) {
  return [=](int) {
    return Pair{body(Vec3::Zero(), Vec3::Zero(), 0.5 * w), body(kD0 * kN, Vec3::Zero(), -0.5 * w)};
  };
}
// Centres drift at constant velocities, spins constant: a generic motion.
Motion generic(const Eigen::Matrix3d& q, const Vec3& offset, double dt) {
  return [=](int k) {
    const Vec3 vi(0.01, -0.02, 0.005), vj(-0.015, 0.01, 0.02);
    const Vec3 wi(30, -10, 5), wj(-5, 20, 15);
    const Vec3 xi(1e-4, 0, 0), xj = xi + Vec3(0.9e-3, 1.1e-3, 0.6e-3);
    return Pair{body(offset + q * (xi + vi * (k * dt)), q * vi, q * wi, 0.7e-3),
                body(offset + q * (xj + vj * (k * dt)), q * vj, q * wj, 0.8e-3)};
  };
}

double relative_norm_error(const Vec3& measured, const Vec3& expected) {
  return (measured - expected).norm() / expected.norm();
}

}  // namespace

TEST_CASE("parallel bond springs match Sn·A, St·A, Sn·I and St·J", "[bond]") {
  const auto p = paper_bond();
  const double dt = 1e-6, a = p.area(), i_b = p.bending_moment_of_area(), j = p.polar_moment();
  STALK_CHECK_REL(i_b, std::numbers::pi * std::pow(p.radius, 4) / 4, 1e-15);
  STALK_CHECK_REL(j, std::numbers::pi * std::pow(p.radius, 4) / 2, 1e-15);
  SECTION("axial: constant separation velocity") {
    const auto motion = translate_j(1e-3 * kN, dt);
    const auto u = run(p, motion, 1000, dt);
    const Pair end = motion(1000);
    const double dx = (end.j.position - end.i.position).norm() - kD0;
    STALK_CHECK_REL(u.state.normal_force, p.normal_stiffness * a * dx, 1e-3);
    STALK_CHECK_REL(u.loads.force_j.dot(kN), -p.normal_stiffness * a * dx, 1e-3);
    STALK_CHECK_REL(u.state.shear_force.norm() / (p.shear_stiffness * a * dx), 0.0, 1e-12);
  }
  SECTION("shear: tangential translation of j (small strain, Δs/d = 0.7 %)") {
    const auto u = run(p, translate_j(1e-2 * kT, dt), 1000, dt);
    const double ds = 1e-2 * 1000 * dt;
    STALK_CHECK_REL(u.state.shear_force.norm(), p.shear_stiffness * a * ds, 1e-3);
    CHECK(u.state.shear_force.dot(kT) < 0);  // resists the motion of j
  }
  SECTION("bending: relative rotation about a tangential axis") {
    const auto u = run(p, counter_spin(10.0 * kB), 1000, dt);
    const double dtheta = 10.0 * 1000 * dt;
    STALK_CHECK_REL(u.state.bending_moment.norm(), p.normal_stiffness * i_b * dtheta, 1e-3);
    CHECK(u.state.bending_moment.dot(kB) < 0);  // resists ω_i − ω_j
    CHECK(u.loads.force_j.norm() == 0.0);
    STALK_CHECK_REL((u.loads.torque_i + u.loads.torque_j).norm(), 0.0, 1e-18);
  }
  SECTION("twisting: relative rotation about n") {
    const auto u = run(p, counter_spin(10.0 * kN), 1000, dt);
    const double dtheta = 10.0 * 1000 * dt;
    STALK_CHECK_REL(-u.state.twisting_moment, p.shear_stiffness * j * dtheta, 1e-3);
    STALK_CHECK_REL(u.loads.torque_i.dot(kN), u.state.twisting_moment, 1e-12);
  }
}

TEST_CASE("parallel bond carries no load in its reference state", "[bond]") {
  auto p = paper_bond();
  p.damping_ratio = GENERATE(0.0, 0.3);
  const Motion at_rest = [](int) {  // a gap of 0.45 mm, unequal radii
    return Pair{body(Vec3(1e-3, 2e-3, 3e-3), Vec3::Zero(), Vec3::Zero(), 0.75e-3),
                body(Vec3(1e-3, 2e-3, 3e-3) + 1.8e-3 * kN, Vec3::Zero(), Vec3::Zero(), 0.6e-3)};
  };
  const auto u = run(p, at_rest, 500, 1e-6);
  CHECK(u.loads.force_i.norm() == 0.0);
  CHECK(u.loads.force_j.norm() == 0.0);
  CHECK(u.loads.torque_i.norm() == 0.0);
  CHECK(u.loads.torque_j.norm() == 0.0);
  CHECK(u.failure.tensile_index == 0.0);
  CHECK(u.failure.shear_index == 0.0);
  CHECK(u.failure.mode == FailureMode::none);
}

TEST_CASE("parallel bond loads are equal and opposite and balance moments", "[bond]") {
  auto p = paper_bond();
  p.damping_ratio = GENERATE(0.0, 0.5);
  const double dt = 1e-6;
  const auto motion = generic(Eigen::Matrix3d::Identity(), Vec3::Zero(), dt);
  const auto u = run(p, motion, 200, dt);
  const Pair end = motion(200);
  const auto& l = u.loads;
  const double f = l.force_j.norm();
  REQUIRE(f > 0.0);
  STALK_CHECK_REL((l.force_i + l.force_j).norm() / f, 0.0, 1e-15);
  // Total angular momentum is conserved: the torques about the origin sum to zero.
  const Vec3 total =
      l.torque_i + l.torque_j + end.i.position.cross(l.force_i) + end.j.position.cross(l.force_j);
  const double scale = f * end.j.position.norm() + l.torque_i.norm();
  STALK_CHECK_REL(total.norm() / scale, 0.0, 1e-13);
}

TEST_CASE("parallel bond is frame invariant", "[bond]") {
  auto p = paper_bond();
  p.damping_ratio = 0.2;
  const double dt = 1e-6;
  const Eigen::Matrix3d q = Eigen::AngleAxisd(0.7, Vec3(1, -2, 3).normalized()).matrix();
  const auto a = run(p, generic(Eigen::Matrix3d::Identity(), Vec3::Zero(), dt), 300, dt);
  const auto b = run(p, generic(q, Vec3(0.1, -0.2, 0.05), dt), 300, dt);
  CHECK(relative_norm_error(b.loads.force_j, q * a.loads.force_j) < 1e-9);
  CHECK(relative_norm_error(b.loads.torque_i, q * a.loads.torque_i) < 1e-9);
  CHECK(relative_norm_error(b.loads.torque_j, q * a.loads.torque_j) < 1e-9);
  CHECK(relative_norm_error(b.state.shear_force, q * a.state.shear_force) < 1e-9);
  CHECK(relative_norm_error(b.state.bending_moment, q * a.state.bending_moment) < 1e-9);
  STALK_CHECK_REL(b.failure.tensile_index, a.failure.tensile_index, 1e-9);
  STALK_CHECK_REL(b.failure.shear_index, a.failure.shear_index, 1e-9);
}

TEST_CASE("a rigidly moving bonded pair keeps its bond loads, turned with it", "[bond]") {
  const auto p = paper_bond();
  // 2000 steps turn 6e-4 rad each (the series branch of the spin rotation), 200 steps 6e-3 rad
  // (its sine and cosine branch).
  const int steps = GENERATE(2000, 200);
  const double dt = 2e-2 / steps;
  // Spin with parts along and across kN, about an off-centre point, plus a drift: 1.2 rad.
  const Vec3 omega = Vec3(3, -1, 2).normalized() * (1.2 / (steps * dt));
  const Vec3 centre(2e-3, -1e-3, 0.5e-3), drift(0.05, 0.02, -0.03);
  const Vec3 xi0(0, 0, 0), xj0 = kD0 * kN;
  const auto rotation = [&](double t) {
    return Eigen::AngleAxisd(omega.norm() * t, omega.normalized()).matrix();
  };
  const Motion rigid = [&](int k) {
    const double t = k * dt;
    const Vec3 ri = rotation(t) * (xi0 - centre), rj = rotation(t) * (xj0 - centre);
    return Pair{body(centre + drift * t + ri, drift + omega.cross(ri), omega),
                body(centre + drift * t + rj, drift + omega.cross(rj), omega)};
  };
  const Eigen::Matrix3d r_end = rotation(steps * dt);
  SECTION("a loaded bond") {
    const BondState s0{5.0, 3.0 * kT, -2e-3, 4e-3 * kB};
    const auto u = run(p, rigid, steps, dt, s0);
    STALK_CHECK_REL(u.state.normal_force, s0.normal_force, 1e-12);
    STALK_CHECK_REL(u.state.twisting_moment, s0.twisting_moment, 1e-12);
    CHECK(relative_norm_error(u.state.shear_force, r_end * s0.shear_force) < 1e-10);
    CHECK(relative_norm_error(u.state.bending_moment, r_end * s0.bending_moment) < 1e-10);
    const Vec3 f0 = -s0.normal_force * kN + s0.shear_force;
    CHECK(relative_norm_error(u.loads.force_j, r_end * f0) < 1e-10);
  }
  SECTION("a fresh bond stays unloaded") {
    const auto u = run(p, rigid, steps, dt);
    CHECK(std::abs(u.state.normal_force) < 1e-12 * p.normal_stiffness * p.area() * kD0);
    CHECK(u.state.shear_force.norm() < 1e-12 * p.shear_stiffness * p.area() * kD0);
    CHECK(u.state.bending_moment.norm() < 1e-12 * p.normal_stiffness * p.polar_moment());
    CHECK(std::abs(u.state.twisting_moment) < 1e-12 * p.shear_stiffness * p.polar_moment());
  }
}

TEST_CASE("parallel bond fails at its strength, in the right mode", "[bond]") {
  auto p = paper_bond();
  const double dt = 1e-6;
  int failed_at = -1;
  SECTION("pulled apart: tensile when fn/A = σc") {
    const double step = 2e-6;  // separation per step, m
    const auto u = run(p, translate_j(step / dt * kN, dt), 5000, dt, {}, &failed_at);
    const double k_exact = p.critical_normal_stress / (p.normal_stiffness * step);
    INFO("failed at step " << failed_at << ", closed form " << k_exact);
    CHECK(u.failure.mode == FailureMode::tensile);
    CHECK(std::abs(failed_at - k_exact) <= 1.0);
    CHECK(std::abs(u.failure.tensile_stress - p.critical_normal_stress) <=
          p.normal_stiffness * step);
  }
  SECTION("sheared: shear when |Fs|/A = τc (τc = 0.2 MPa keeps the strain small)") {
    p.critical_shear_stress = 0.2e6;
    const double step = 2.5e-8;  // tangential displacement per step, m
    const auto u = run(p, translate_j(step / dt * kT, dt), 5000, dt, {}, &failed_at);
    const double k_exact = p.critical_shear_stress / (p.shear_stiffness * step);
    INFO("failed at step " << failed_at << ", closed form " << k_exact);
    CHECK(u.failure.mode == FailureMode::shear);
    CHECK(std::abs(failed_at - k_exact) <= 1.0);
  }
  SECTION("bent: tensile when |Mb|·R/I = σc") {
    const double step = 2e-3;  // relative rotation per step, rad
    const auto u = run(p, counter_spin(step / dt * kB), 5000, dt, {}, &failed_at);
    const double k_exact = p.critical_normal_stress / (p.normal_stiffness * p.radius * step);
    INFO("failed at step " << failed_at << ", closed form " << k_exact);
    CHECK(u.failure.mode == FailureMode::tensile);
    CHECK(std::abs(failed_at - k_exact) <= 1.0);
  }
  SECTION("twisted: shear when |Mt|·R/J = τc") {
    const double step = 2e-3;
    const auto u = run(p, counter_spin(step / dt * kN), 5000, dt, {}, &failed_at);
    const double k_exact = p.critical_shear_stress / (p.shear_stiffness * p.radius * step);
    INFO("failed at step " << failed_at << ", closed form " << k_exact);
    CHECK(u.failure.mode == FailureMode::shear);
    CHECK(std::abs(failed_at - k_exact) <= 1.0);
  }
  SECTION("compressed to 2.5 σc: no tensile failure") {
    p.critical_normal_stress = 5e6;
    const double step = -2e-6;
    const auto u = run(p, translate_j(step / dt * kN, dt), 600, dt, {}, &failed_at);
    CHECK(failed_at == -1);
    CHECK(u.failure.mode == FailureMode::none);
    STALK_CHECK_REL(u.failure.tensile_stress, p.normal_stiffness * step * 600, 1e-3);
    CHECK(u.failure.tensile_index < -2.4);
  }
}

TEST_CASE("parallel bond damping adds dashpots outside the state", "[bond]") {
  auto p = paper_bond();
  p.damping_ratio = 0.4;
  const double dt = 1e-6, speed = 1e-3, spin = 10.0;
  const Motion motion = [&](int k) {
    return Pair{body(Vec3::Zero(), Vec3::Zero(), 0.5 * spin * kN),
                body(kD0 * kN + speed * k * dt * kN, speed * kN, -0.5 * spin * kN)};
  };
  const auto u = run(p, motion, 1000, dt);
  const BodyMotion one = body(Vec3::Zero());
  const double m = 0.5 * one.mass, inertia = 0.5 * one.moment_of_inertia;  // reduced
  const double a = p.area(), j = p.polar_moment(), dx = speed * 1000 * dt;
  const double cn = 2 * 0.4 * std::sqrt(m * p.normal_stiffness * a);
  const double ct = 2 * 0.4 * std::sqrt(inertia * p.shear_stiffness * j);
  STALK_CHECK_REL(u.loads.force_j.dot(kN), -(p.normal_stiffness * a * dx + cn * speed), 1e-3);
  STALK_CHECK_REL(u.loads.torque_i.dot(kN), -(p.shear_stiffness * j * spin * 1000 * dt + ct * spin),
                  1e-3);
  // Failure sees the elastic bond only.
  STALK_CHECK_REL(u.failure.tensile_stress, p.normal_stiffness * dx, 1e-3);
}

TEST_CASE("a damped bond between two driven spheres has no dashpot", "[bond]") {
  // Both ends of a grip's own bond move as prescribed (mass and inertia infinite): the loads
  // are the elastic bond's, finite, whatever ζ is.
  auto p = paper_bond();
  const double dt = 1e-6, speed = 1e-3;
  const auto driven = [](BodyMotion b) {
    b.mass = b.moment_of_inertia = std::numeric_limits<double>::infinity();
    return b;
  };
  const Motion motion = [&](int k) {
    return Pair{driven(body(speed * k * dt * kN, speed * kN)),
                driven(body(kD0 * kN + speed * k * dt * kN, speed * kN))};
  };
  p.damping_ratio = 0.0;
  const auto elastic = run(p, motion, 100, dt);
  p.damping_ratio = 0.3;
  const auto damped = run(p, motion, 100, dt);
  CHECK(damped.loads.force_j.allFinite());
  CHECK(damped.loads.torque_i.allFinite());
  CHECK((damped.loads.force_j - elastic.loads.force_j).norm() == 0.0);
}
