// Verification 5: one parallel bond driven through the whole engine (grips move the spheres)
// responds as an axial spring Sn·A, a shear spring St·A, a twisting spring St·J and a bending
// spring Sn·I, and breaks at σc in tension and at τc in shear, in the right mode.
#include <cmath>
#include <numbers>

#include "bond/parallel_bond.h"
#include "sim_support.h"

namespace stalk::test {
namespace {

constexpr double kR = 1e-3, kBondR = 0.5e-3, kSn = 1e12, kSt = 0.5e12;

struct Pair {
  sim::Simulation sim;
  double area, polar, bending;
};

Pair make_pair_system(double sigma_c = 1e30, double tau_c = 1e30) {
  SystemBuilder b;
  b.add({0, 0, 0}, kR);
  b.add({2 * kR, 0, 0}, kR);
  b.bond(0, 1, kBondR, kSn, kSt, sigma_c, tau_c);
  sim::Settings s;
  s.time_step = 1e-7;
  Pair p{make_simulation(b, two_materials()), 0, 0, 0};
  const bond::BondParameters par = bond::parameters_of(p.sim.bonds(), 0);
  p.area = par.area(), p.polar = par.polar_moment(), p.bending = par.bending_moment_of_area();
  p.sim.add_grip("fixed", {0}, Vec3::Zero());
  return p;
}

double rel(double measured, double expected) {
  return (measured - expected) / expected;
}

TEST_CASE("One bond pulled apart carries Sn*A times the stretch", "[verification][bond]") {
  auto p = make_pair_system();
  const double v = 1e-3;
  p.sim.add_grip("pulled", {1}, {v, 0, 0});
  p.sim.run(2000);
  const double stretch = p.sim.particles().position[1].x() - 2 * kR;
  record_verification("5 bond", "axial force", "Sn·A·Δ", 1e-3,
                      rel(p.sim.bond_state().normal_force[0], kSn * p.area * stretch));
  // The grip feels the bond pulling it back.
  STALK_CHECK_REL(p.sim.grips()[1].reaction.x(), -kSn * p.area * stretch, 1e-9);
}

TEST_CASE("One bond sheared carries St*A times the slide", "[verification][bond]") {
  auto p = make_pair_system();
  p.sim.add_grip("slid", {1}, {0, 1e-3, 0});
  p.sim.run(2000);
  const double slide = p.sim.particles().position[1].y();
  record_verification("5 bond", "shear force", "St·A·Δs", 1e-3,
                      rel(p.sim.bond_state().shear_force[0].norm(), kSt * p.area * slide));
  CHECK(p.sim.bond_state().shear_force[0].y() < 0);  // resists the slide of j
}

TEST_CASE("One bond twisted carries St*J times the twist", "[verification][bond]") {
  auto p = make_pair_system();
  const int g = p.sim.add_grip("twisted", {1}, Vec3::Zero());
  p.sim.grips()[static_cast<std::size_t>(g)].angular_velocity = {0.5, 0, 0};
  p.sim.run(2000);
  const double twist = 0.5 * p.sim.time();
  record_verification("5 bond", "twisting moment", "St·J·θ", 1e-3,
                      rel(std::abs(p.sim.bond_state().twisting_moment[0]), kSt * p.polar * twist));
}

TEST_CASE("One bond bent carries Sn*I times the relative rotation", "[verification][bond]") {
  auto p = make_pair_system();
  const int g = p.sim.add_grip("bent", {1}, Vec3::Zero());
  p.sim.grips()[static_cast<std::size_t>(g)].angular_velocity = {0, 0, 0.5};
  p.sim.run(2000);
  const double angle = 0.5 * p.sim.time();
  record_verification("5 bond", "bending moment", "Sn·I·θ", 1e-3,
                      rel(p.sim.bond_state().bending_moment[0].norm(), kSn * p.bending * angle));
  // The contact point of j swings with its spin: a shear of St·A·(r θ) comes with it.
  STALK_CHECK_REL(p.sim.bond_state().shear_force[0].norm(), kSt * p.area * kR * angle, 1e-3);
}

TEST_CASE("One bond breaks at the tensile strength, in tensile mode", "[verification][bond]") {
  const double sigma_c = 1e6, v = 1e-3;
  auto p = make_pair_system(sigma_c, 1e30);
  p.sim.add_grip("pulled", {1}, {v, 0, 0});
  const double dt = p.sim.time_step();
  while (p.sim.n_broken_bonds() == 0 && p.sim.time() < 1e-2)
    p.sim.step();
  REQUIRE(p.sim.n_broken_bonds() == 1);
  CHECK(p.sim.breaks()[0].mode == static_cast<std::uint8_t>(bond::FailureMode::tensile));
  CHECK(p.sim.bonds().status[0] == store::BondStatus::broken);
  const double expected = sigma_c / kSn / v;  // stretch σc/Sn reached at constant speed
  record_verification("5 bond", "tensile break time", "σc/(Sn·v), within one step", 1.0,
                      (p.sim.breaks()[0].time - expected) / dt);
  // Once broken, the bond carries nothing and the spheres pull apart freely.
  p.sim.run(10);
  CHECK(p.sim.grips()[1].reaction.norm() == 0.0);
}

TEST_CASE("One bond breaks at the shear strength, in shear mode", "[verification][bond]") {
  const double tau_c = 1e6, v = 1e-3;
  auto p = make_pair_system(1e30, tau_c);
  p.sim.add_grip("slid", {1}, {0, v, 0});
  const double dt = p.sim.time_step();
  while (p.sim.n_broken_bonds() == 0 && p.sim.time() < 1e-2)
    p.sim.step();
  REQUIRE(p.sim.n_broken_bonds() == 1);
  CHECK(p.sim.breaks()[0].mode == static_cast<std::uint8_t>(bond::FailureMode::shear));
  const double expected = tau_c / kSt / v;
  record_verification("5 bond", "shear break time", "τc/(St·v), within one step", 1.0,
                      (p.sim.breaks()[0].time - expected) / dt);
}

}  // namespace
}  // namespace stalk::test

namespace stalk::test {
namespace {

TEST_CASE("Bonded spheres pressed together also feel Hertz, unless switched off",
          "[verification][bond]") {
  double force[2];
  for (int on = 0; on < 2; ++on) {
    SystemBuilder b;
    b.add({0, 0, 0}, kR);
    b.add({2 * kR, 0, 0}, kR);
    b.bond(0, 1, kBondR, kSn, kSt);
    sim::Settings s;
    s.time_step = 1e-7;
    s.bonded_pairs_contact = on == 1;
    auto sim = make_simulation(b, two_materials(), s);
    sim.add_grip("fixed", {0}, Vec3::Zero());
    sim.add_grip("pushed", {1}, {-1e-3, 0, 0});
    sim.run(2000);
    const double overlap = 2 * kR - sim.particles().position[1].x();
    const double bond_part = kSn * bond::parameters_of(sim.bonds(), 0).area() * overlap;
    force[on] = sim.grips()[1].reaction.x() - bond_part;  // what the bond does not explain
    if (on) {
      const auto& pair = sim.materials().pair(0, 0);
      const double hertz = contact::hertz_normal_force(pair.youngs_modulus, kR / 2, overlap);
      STALK_CHECK_REL(force[on], hertz, 1e-6);
    }
  }
  CHECK(std::abs(force[0]) < 1e-6 * std::abs(force[1]));
}

}  // namespace
}  // namespace stalk::test

namespace stalk::test {
namespace {

TEST_CASE("Bond damping decays an axial oscillation at the set fraction of critical",
          "[verification][bond]") {
  // One sphere held, the other free on an axial bond: a mass on a spring k = Sn·A with the
  // dashpot 2ζ√(m k) (the held sphere is infinitely heavy, so m* = m). The logarithmic
  // decrement per period is 2πζ/√(1 − ζ²).
  const double zeta = 0.05;
  SystemBuilder b;
  b.add({0, 0, 0}, kR);
  b.add({2 * kR, 0, 0}, kR);
  b.bond(0, 1, kBondR, kSn, kSt);
  sim::Settings s;
  s.bond_damping = zeta;
  s.bonded_pairs_contact = false;
  auto probe = make_simulation(b, two_materials());
  s.time_step = 0.01 * probe.limits().bond_stable;
  auto sim = make_simulation(b, two_materials(), s);
  sim.add_grip("held", {0}, Vec3::Zero());
  sim.motion().velocity[1] = {1e-3, 0, 0};
  sim.refresh();
  // Successive maxima of the stretch.
  std::vector<double> peaks;
  double before = 0, now = 0;
  while (peaks.size() < 6 && sim.step_count() < 10000000) {
    sim.step();
    const double next = sim.particles().position[1].x() - 2 * kR;
    if (now > before && now >= next && now > 0) peaks.push_back(now);
    before = now, now = next;
  }
  REQUIRE(peaks.size() == 6);
  const double decrement = std::log(peaks[0] / peaks[5]) / 5;
  const double expected = 2 * std::numbers::pi * zeta / std::sqrt(1 - zeta * zeta);
  record_verification("5 bond", "damping: logarithmic decrement, ζ = 0.05", "2πζ/√(1 − ζ²)", 0.01,
                      (decrement - expected) / expected);
}

}  // namespace
}  // namespace stalk::test
