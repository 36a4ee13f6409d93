// Verification 6: a straight chain of bonded spheres is a beam with E = Sn·L, G = St·L,
// A = πR², I = πR⁴/4 (DESIGN §6). Cantilever and three-point bending against Timoshenko's
// deflections, the axial wave speed √(E/ρ) of the fixed–free chain, and a bowed chain pressed
// along its chord against the imperfect column's deflection and Southwell's line.
#include <cmath>
#include <numbers>

#include "sim_support.h"

namespace stalk::test {
namespace {

constexpr double kR = 1e-3, kL = 2e-3, kSn = 1e11, kSt = 0.4e11;
constexpr int kBonds = 30;

struct Beam {
  double E = kSn * kL, G = kSt * kL;
  double A = std::numbers::pi * kR * kR, I = std::numbers::pi * kR * kR * kR * kR / 4;
};

/// A chain along x, its axis bowed by bow · sin(πx/ℓ) in y (0: straight), bonds of shear
/// stiffness st formed unstressed on it.
SystemBuilder chain(int n_bonds, double bow = 0.0, double st = kSt) {
  SystemBuilder b;
  for (int k = 0; k <= n_bonds; ++k)
    b.add({k * kL, bow * std::sin(std::numbers::pi * k / n_bonds), 0}, kR);
  for (int k = 0; k < n_bonds; ++k)
    b.bond(static_cast<std::uint32_t>(k), static_cast<std::uint32_t>(k + 1), kR, kSn, st);
  return b;
}

/// Runs with local damping until the watched displacement settles; returns it.
double settle(sim::Simulation& sim, std::uint32_t watched) {
  double last = 1e300;
  for (int chunk = 0; chunk < 400; ++chunk) {
    sim.run(5000);
    const double now = sim.particles().position[watched].y();
    if (std::abs(now - last) <= 1e-9 * std::abs(now)) return now;
    last = now;
  }
  FAIL("the beam did not settle");
  return last;
}

TEST_CASE("A bonded chain as a cantilever deflects as a Timoshenko beam", "[verification][beam]") {
  sim::Settings s;
  s.local_damping = 0.7;
  auto sim = make_simulation(chain(kBonds), two_materials(), s);
  sim.add_grip("clamp", {0}, Vec3::Zero());
  const double load = 2e-6;  // a tip deflection of ~1 µm: linear, small rotations
  sim.motion().external_force[kBonds] = {0, -load, 0};
  const double tip = settle(sim, kBonds);
  const Beam beam;
  const double length = kBonds * kL;
  const double expected = -(load * length * length * length / (3 * beam.E * beam.I) +
                            load * length / (beam.G * beam.A));
  record_verification("6 beam", "cantilever tip deflection", "Pℓ³/3EI + Pℓ/GA", 0.03,
                      (tip - expected) / expected);
}

TEST_CASE("A bonded chain in three-point bending deflects as a Timoshenko beam",
          "[verification][beam]") {
  sim::Settings s;
  s.local_damping = 0.7;
  auto sim = make_simulation(chain(kBonds), two_materials(), s);
  sim.add_grip("left pin", {0}, Vec3::Zero(), false);
  sim.add_grip("right pin", {kBonds}, Vec3::Zero(), false);
  // ~1 µm at midspan, far below the radius of gyration R/2: pinned ends fixed in x would
  // otherwise stretch the beam and stiffen it (membrane action).
  const double load = 3.5e-5;
  const std::uint32_t mid = kBonds / 2;
  sim.motion().external_force[mid] = {0, -load, 0};
  const double deflection = settle(sim, mid);
  const Beam beam;
  const double span = kBonds * kL;
  const double expected =
      -(load * span * span * span / (48 * beam.E * beam.I) + load * span / (4 * beam.G * beam.A));
  record_verification("6 beam", "three-point midspan deflection", "Pℓ³/48EI + Pℓ/4GA", 0.03,
                      (deflection - expected) / expected);
  // The supports carry half the load each.
  STALK_CHECK_REL(sim.grips()[0].reaction.y(), -load / 2, 1e-6);
}

// A pinned-pinned column bowed by e sin(πx/ℓ), bonds unstressed on the bowed axis, pressed
// along its chord: its midspan deflection is e/(1 − P/P_cr) (Timoshenko & Gere, *Theory of
// Elastic Stability*, 1961, §1.12), with Engesser's P_cr = P_e/(1 + P_e/GA) and P_e = π²EI/ℓ²
// (ibid. §2.17): the bond's shear force acts across the chord, P y′ as in Engesser's
// derivation, not across the spheres' rotated frames (Haringx). So the load that holds a
// deflection δ is P_cr (1 − e/δ), and Southwell's plot of (δ − e)/P against δ − e is a line of
// slope 1/P_cr and intercept e/P_cr. The chain's shear stiffness is made low (P_e/GA = 0.69),
// so that the shear term counts: plain P_e is 69 % off, Haringx's P_cr 15 %.
TEST_CASE("A bowed bonded chain pressed along its chord follows Southwell's line",
          "[verification][beam]") {
  constexpr double kSoftSt = 1e8;
  const double span = kBonds * kL, bow = span / 500;
  sim::Settings s;
  s.local_damping = 0.7;
  s.bonded_pairs_contact = false;  // the pressed spheres overlap: Hertz would stiffen the chain
  auto sim = make_simulation(chain(kBonds, bow, kSoftSt), two_materials(), s);
  sim.add_grip("left pin", {0}, Vec3::Zero(), false);
  const int right = sim.add_grip("right pin", {kBonds}, Vec3::Zero(), false);
  sim::Grip& pin = sim.grips()[static_cast<std::size_t>(right)];
  const Beam beam{.G = kSoftSt * kL};
  const double euler = std::numbers::pi * std::numbers::pi * beam.E * beam.I / (span * span);
  const double critical = euler / (1 + euler / (beam.G * beam.A));
  const std::uint32_t mid = kBonds / 2;

  // The right pin moves along the chord in small steps; after each the chain settles. A chain
  // softer than the theory would never reach 0.8 P_cr: the count of steps is capped.
  const double increment = 2e-6, speed = 1e-3;
  const auto steps = static_cast<std::int64_t>(increment / speed / sim.time_step());
  std::vector<double> load, bow_growth;  // P and δ − e at each settled state
  double worst = 0;                      // largest error of P against P_cr (1 − e/δ)
  while (load.empty() || load.back() < 0.8 * critical) {
    REQUIRE(load.size() < 60);
    pin.velocity = {-speed, 0, 0};
    sim.run(steps);
    pin.velocity = Vec3::Zero();
    const double deflection = settle(sim, mid);
    const double force = pin.reaction.x();
    REQUIRE(force > 0);
    load.push_back(force);
    bow_growth.push_back(deflection - bow);
    const double expected = critical * (1 - bow / deflection);
    worst = std::max(worst, std::abs(force - expected) / force);
  }
  REQUIRE(load.size() >= 8);
  record_verification("6 beam", "bowed column, load at its deflection, up to 0.8 P_cr",
                      "P_cr (1 − e/δ), P_cr = P_e/(1 + P_e/GA)", 0.01, worst);

  // Southwell's line through the settled states, by least squares.
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const auto n = static_cast<double>(load.size());
  for (std::size_t k = 0; k < load.size(); ++k) {
    const double x = bow_growth[k], y = bow_growth[k] / load[k];
    sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  const double intercept = (sy - slope * sx) / n;
  record_verification("6 beam", "bowed column, Southwell's critical load",
                      "P_e/(1 + P_e/GA), P_e = π²EI/ℓ²", 0.01, slope * critical - 1);
  record_verification("6 beam", "bowed column, Southwell's initial bow", "e", 0.01,
                      intercept / slope / bow - 1);
}

TEST_CASE("A bonded chain carries axial waves at sqrt(E/rho)", "[verification][beam]") {
  const int n = 60;
  auto sim = make_simulation(chain(n), two_materials());
  sim.add_grip("clamp", {0}, Vec3::Zero());
  const double length = n * kL;
  for (int k = 1; k <= n; ++k)  // the first mode of the fixed–free bar
    sim.motion().velocity[static_cast<std::size_t>(k)] = {
        1e-3 * std::sin(std::numbers::pi * k * kL / (2 * length)), 0, 0};
  sim.refresh();
  // Zero crossings of the tip velocity are half a period apart.
  std::vector<double> crossings;
  double last = sim.motion().velocity[n].x();
  while (crossings.size() < 5 && sim.step_count() < 2000000) {
    sim.step();
    const double now = sim.motion().velocity[n].x();
    if ((last > 0) != (now > 0)) {
      const double t = sim.time() - sim.time_step() * now / (now - last);
      crossings.push_back(t);
    }
    last = now;
  }
  REQUIRE(crossings.size() == 5);
  const double period = (crossings[4] - crossings[0]) / 2;
  const double speed = 4 * length / period;
  const double mass = sim.particles().mass[1];
  const Beam beam;
  const double expected = std::sqrt(beam.E / (mass / (beam.A * kL)));
  record_verification("6 beam", "axial wave speed", "√(E/ρ), ρ = m/(A L)", 0.03,
                      (speed - expected) / expected);
}

}  // namespace
}  // namespace stalk::test
