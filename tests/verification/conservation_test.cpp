// Verification 7: an undamped bonded cluster keeps its energy (relative drift < 1e-4 over 1e5
// steps), its linear and angular momentum to round-off, and a rotated scene gives the rotated
// results.
#include <cmath>
#include <random>

#include <Eigen/Geometry>

#include "sim_support.h"

namespace stalk::test {
namespace {

constexpr double kR = 1e-3;

/// A 4×4×4 cubic cluster at spacing 2.1 r (no sphere overlaps another), nearest neighbours
/// bonded, with random velocities and spins of a fixed seed; positions turned by `turn`.
sim::Simulation cluster(const Eigen::Matrix3d& turn = Eigen::Matrix3d::Identity(),
                        double time_step = 0.0) {
  SystemBuilder b;
  const int m = 4;
  const double a = 2.1 * kR;
  const auto id = [&](int x, int y, int z) {
    return static_cast<std::uint32_t>((x * m + y) * m + z);
  };
  for (int x = 0; x < m; ++x)
    for (int y = 0; y < m; ++y)
      for (int z = 0; z < m; ++z)
        b.add(turn * Vec3(x * a, y * a, z * a), kR);
  for (int x = 0; x < m; ++x)
    for (int y = 0; y < m; ++y)
      for (int z = 0; z < m; ++z) {  // neighbours with a higher id, in ascending id order
        if (z + 1 < m) b.bond(id(x, y, z), id(x, y, z + 1), 0.8 * kR, 1e12, 0.4e12);
        if (y + 1 < m) b.bond(id(x, y, z), id(x, y + 1, z), 0.8 * kR, 1e12, 0.4e12);
        if (x + 1 < m) b.bond(id(x, y, z), id(x + 1, y, z), 0.8 * kR, 1e12, 0.4e12);
      }
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  sim::Settings s;
  s.time_step = time_step;
  auto sim = make_simulation(std::move(b), two_materials(), s);
  for (std::size_t p = 0; p < sim.particles().size(); ++p) {
    sim.motion().velocity[p] = turn * Vec3(u(rng), u(rng), u(rng)) * 1e-2;
    sim.motion().angular_velocity[p] = turn * Vec3(u(rng), u(rng), u(rng)) * 10.0;
  }
  sim.refresh();
  return sim;
}

Vec3 linear_momentum(const sim::Simulation& s) {
  Vec3 p = Vec3::Zero();
  for (std::size_t k = 0; k < s.particles().size(); ++k)
    p += s.motion().velocity[k] / s.motion().inverse_mass[k];
  return p;
}

Vec3 angular_momentum(const sim::Simulation& s) {
  Vec3 l = Vec3::Zero();
  for (std::size_t k = 0; k < s.particles().size(); ++k)
    l += s.particles().position[k].cross(s.motion().velocity[k] / s.motion().inverse_mass[k]) +
         s.motion().angular_velocity[k] / s.motion().inverse_inertia[k];
  return l;
}

TEST_CASE("An undamped bonded cluster conserves energy and momentum",
          "[verification][conservation]") {
  // Velocity Verlet holds a nearby (shadow) energy exactly; the energy itself oscillates by
  // about (ω Δt)²/4 of each mode's share. Every mode of the cluster is excited here, so the
  // step is 1/50 of the bond stability bound (the default, 1/2, oscillates by about 2 %).
  auto sim = cluster(Eigen::Matrix3d::Identity(), 0.02 * cluster().limits().bond_stable);
  const double e0 = sim.energy().balance();
  const Vec3 p0 = linear_momentum(sim), l0 = angular_momentum(sim);
  double p_scale = 0.0, l_scale = 0.0;  // sums of magnitudes: the size of round-off
  for (std::size_t k = 0; k < sim.particles().size(); ++k) {
    const double m = 1.0 / sim.motion().inverse_mass[k];
    p_scale += m * sim.motion().velocity[k].norm();
    l_scale += (sim.particles().position[k].norm() * m * sim.motion().velocity[k].norm()) +
               sim.motion().angular_velocity[k].norm() / sim.motion().inverse_inertia[k];
  }
  double drift = 0.0;
  for (int chunk = 0; chunk < 100; ++chunk) {
    sim.run(1000);
    drift = std::max(drift, std::abs(sim.energy().balance() - e0) / e0);
  }
  REQUIRE(sim.step_count() == 100000);
  CHECK(sim.energy().bond_strain > 0.1 * e0);  // the bonds were working
  record_verification("7 conservation", "energy drift over 1e5 steps", "E(0)", 1e-4, drift);
  record_verification("7 conservation", "linear momentum", "P(0), per Σm|v|", 1e-12,
                      (linear_momentum(sim) - p0).norm() / p_scale);
  record_verification("7 conservation", "angular momentum", "L(0), per Σ|x||mv| + Iω", 1e-12,
                      (angular_momentum(sim) - l0).norm() / l_scale);
}

TEST_CASE("A rotated cluster gives the rotated motion", "[verification][conservation]") {
  const Eigen::Matrix3d turn =
      Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  auto plain = cluster();
  auto rotated = cluster(turn);
  plain.run(2000), rotated.run(2000);
  double worst = 0.0, scale = 0.0;
  for (std::size_t k = 0; k < plain.particles().size(); ++k) {
    worst = std::max(
        worst, (turn * plain.particles().position[k] - rotated.particles().position[k]).norm());
    scale = std::max(scale,
                     (plain.particles().position[k] - plain.motion().position_at_build[k]).norm());
  }
  double bond_force = 0.0, bond_scale = 0.0;
  for (std::size_t k = 0; k < plain.bonds().size(); ++k) {
    bond_force = std::max(
        bond_force,
        (turn * plain.bond_state().shear_force[k] - rotated.bond_state().shear_force[k]).norm());
    bond_scale = std::max(bond_scale, plain.bond_state().shear_force[k].norm());
  }
  record_verification("7 conservation", "rotated scene, positions", "R·x, per cluster size", 1e-10,
                      worst / (8.4 * kR));
  record_verification("7 conservation", "rotated scene, bond shear forces", "R·Fs, per max |Fs|",
                      1e-8, bond_force / bond_scale);
  (void)scale;
}

}  // namespace
}  // namespace stalk::test

namespace stalk::test {
namespace {

TEST_CASE("With every damping on, the energy bookkeeping still balances",
          "[verification][conservation]") {
  // Bond dashpots, local damping and a Hertz contact with EDEM damping: what the cluster loses
  // must appear as dissipation, term by term.
  SystemBuilder b;
  b.add({0, 0, 0}, kR), b.add({2.0 * kR, 0, 0}, kR), b.add({4.0 * kR, 0, 0}, kR);
  b.add({2.0 * kR, 1.99 * kR, 0}, kR);  // overlaps 1 and 2 slightly: a damped contact
  b.bond(0, 1, 0.8 * kR, 1e12, 0.4e12), b.bond(1, 2, 0.8 * kR, 1e12, 0.4e12);
  sim::Settings s;
  s.bond_damping = 0.2, s.local_damping = 0.1;
  auto base = make_simulation(b, two_materials(1e8, 0.3, 0.5, 0.3));
  s.time_step = 0.05 * base.limits().bond_stable;
  auto sim = make_simulation(b, two_materials(1e8, 0.3, 0.5, 0.3), s);
  sim.motion().velocity[0] = {0, 0.05, 0}, sim.motion().angular_velocity[2] = {0, 0, 30};
  sim.motion().velocity[3] = {0, -0.02, 0.01};
  sim.refresh();
  const double e0 = sim.energy().balance();
  sim.run(50000);
  const sim::Energy e = sim.energy();
  INFO("dissipated: bond " << e.dissipated_bond_damping / e0 << ", local "
                           << e.dissipated_damping / e0 << ", contact " << e.dissipated_contact / e0
                           << ", kinetic left " << e.kinetic / e0);
  CHECK(e.dissipated_bond_damping > 0.01 * e0);
  CHECK(e.dissipated_damping > 0.05 * e0);
  CHECK(e.dissipated_contact > 0.1 * e0);
  CHECK(e.kinetic < 0.6 * e0);  // what is left is mostly the free sphere flying off
  record_verification("7 conservation", "energy balance with bond, local and contact damping",
                      "E(0), all dissipation counted", 1e-3, (e.balance() - e0) / e0);
}

TEST_CASE("Density scaling lengthens the step and leaves the statics alone",
          "[verification][conservation]") {
  // A bonded column under its weight, settled with local damping, with and without 100×
  // density scaling: the same sag, a 10× longer automatic step.
  const auto column = [] {
    SystemBuilder b;
    for (int k = 0; k < 6; ++k)
      b.add({0, 0, 2.0 * kR * k}, kR);
    for (std::uint32_t k = 0; k < 5; ++k)
      b.bond(k, k + 1, 0.8 * kR, 1e10, 0.4e10);
    return b;
  };
  double sag[2], step[2];
  for (int scaled = 0; scaled < 2; ++scaled) {
    sim::Settings s;
    s.gravity = {0, 0, -9.81}, s.local_damping = 0.8, s.density_scaling = scaled ? 100 : 1;
    auto sim = make_simulation(column(), two_materials(), s);
    sim.add_grip("base", {0}, Vec3::Zero());
    sim.run(scaled ? 20000 : 200000);
    sag[scaled] = sim.particles().position[5].z() - 10 * kR;
    step[scaled] = sim.time_step();
  }
  STALK_CHECK_REL(step[1], 10 * step[0], 1e-9);
  record_verification("7 conservation", "static sag with density scaling 100", "unscaled run", 1e-6,
                      (sag[1] - sag[0]) / sag[0]);
}

}  // namespace
}  // namespace stalk::test
