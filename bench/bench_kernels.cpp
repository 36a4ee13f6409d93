// Micro-benchmarks of the laws on their own: one Hertz–Mindlin contact step and one parallel
// bond update, each scalar and in lanes, on prepared inputs (so the figures exclude gathers from
// the stores).
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "bond/parallel_bond.h"
#include "bond/parallel_bond_lanes.h"
#include "contact/hertz_mindlin.h"
#include "contact/hertz_mindlin_lanes.h"

namespace {

using stalk::base::Vec3;

std::vector<Vec3> random_vectors(std::size_t n, double scale, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-scale, scale);
  std::vector<Vec3> v(n);
  for (auto& x : v)
    x = {u(rng), u(rng), u(rng)};
  return v;
}

void BM_HertzMindlinContact(benchmark::State& state) {
  const auto pair = stalk::contact::make_pair(1.1e8, 0.2, 7.9e10, 0.3, 0.3, 0.5, 0.1);
  const std::size_t n = 4096;
  const auto velocities = random_vectors(n, 0.1, 1);
  std::vector<stalk::contact::ContactState> states(n);
  double sink = 0.0;
  for (auto _ : state) {
    for (std::size_t k = 0; k < n; ++k) {
      const stalk::contact::ContactKinematics kin{0.75e-3, 1.77e-6, 1e-6, Vec3::UnitZ(),
                                                  velocities[k]};
      sink += stalk::contact::hertz_mindlin(pair, kin, 1e-6, states[k]).normal_force;
    }
  }
  benchmark::DoNotOptimize(sink);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * n));
}
BENCHMARK(BM_HertzMindlinContact);

// Touching particle pairs in lanes of kContactLanes, loaded once: the vectorized contact kernel
// alone (kinematics, the law, loads, energy and dissipation of each row).
void BM_HertzMindlinLanes(benchmark::State& state) {
  const auto pair = stalk::contact::make_pair(1.1e8, 0.2, 7.9e10, 0.3, 0.3, 0.5, 0.1);
  constexpr int n = stalk::contact::kContactLanes;
  const auto velocities = random_vectors(n, 0.1, 1), spins = random_vectors(n, 10.0, 2);
  const auto offsets = random_vectors(n, 1e-5, 3);
  stalk::contact::ContactLanes lanes;
  using Lanes = stalk::contact::ContactLanes;
  for (int l = 0; l < n; ++l) {
    Lanes::set_row(lanes.d, l, Vec3(1.49e-3, 0, 0) + offsets[l]);
    lanes.ri[l] = lanes.rj[l] = 0.75e-3;
    Lanes::set_row(lanes.vi, l, velocities[l]), Lanes::set_row(lanes.vj, l, Vec3::Zero());
    Lanes::set_row(lanes.wi, l, spins[l]), Lanes::set_row(lanes.wj, l, -spins[l]);
    lanes.r_star[l] = 0.375e-3, lanes.m_star[l] = 1.77e-6;
    lanes.load_pair(l, pair);
    Lanes::set_row(lanes.spring, l, Vec3::Zero()), Lanes::set_row(lanes.old_force, l, Vec3::Zero());
    lanes.old_energy[l] = 0.0;
  }
  for (auto _ : state) {
    stalk::contact::update_contact_lanes(lanes, n, 1e-6, 1e-6);
    benchmark::DoNotOptimize(lanes.force);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * n));
}
BENCHMARK(BM_HertzMindlinLanes);

void BM_ParallelBondUpdate(benchmark::State& state) {
  const stalk::bond::BondParameters p{1.0611e-3, 1.0367e10, 7.5859e9, 24e6, 20e6, 0.0};
  const std::size_t n = 4096;
  const auto v = random_vectors(n, 1e-3, 2), w = random_vectors(n, 1.0, 3);
  const auto offsets = random_vectors(n, 1e-5, 4);
  std::vector<stalk::bond::BondState> states(n);
  std::vector<Vec3> normals(n, Vec3::Zero());
  double sink = 0.0;
  for (auto _ : state) {
    for (std::size_t k = 0; k < n; ++k) {
      const stalk::bond::BodyMotion i{Vec3::Zero(), Vec3::Zero(), w[k], 0.75e-3};
      const stalk::bond::BodyMotion j{Vec3(1.5e-3, 0, 0) + offsets[k], v[k], -w[k], 0.75e-3};
      const auto kin = stalk::bond::bond_kinematics(i, j, normals[k], 1e-6, false);
      const auto up = stalk::bond::update_parallel_bond(p, states[k], kin);
      states[k] = up.state, normals[k] = kin.normal;
      sink += up.failure.tensile_index;
    }
  }
  benchmark::DoNotOptimize(sink);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * n));
}
BENCHMARK(BM_ParallelBondUpdate);

// The same bonds in lanes of kLanes, loaded once: the vectorized kernel alone.
void BM_ParallelBondLanes(benchmark::State& state) {
  const stalk::bond::BondParameters p{1.0611e-3, 1.0367e10, 7.5859e9, 24e6, 20e6, 0.0};
  stalk::store::BondStore bonds;
  bonds.resize(1);
  bonds.radius[0] = p.radius, bonds.normal_stiffness[0] = p.normal_stiffness;
  bonds.shear_stiffness[0] = p.shear_stiffness;
  bonds.critical_normal_stress[0] = p.critical_normal_stress;
  bonds.critical_shear_stress[0] = p.critical_shear_stress;
  const stalk::bond::BondConstants constants(bonds);
  constexpr int n = stalk::bond::kLanes;
  const auto v = random_vectors(n, 1e-3, 2), w = random_vectors(n, 1.0, 3);
  const auto offsets = random_vectors(n, 1e-5, 4);
  stalk::bond::BondLanes lanes;
  for (int l = 0; l < n; ++l) {
    lanes.load_bodies(l, {Vec3::Zero(), Vec3::Zero(), w[l], 0.75e-3},
                      {Vec3(1.5e-3, 0, 0) + offsets[l], v[l], -w[l], 0.75e-3});
    lanes.load_state(l, {}, Vec3::UnitX());
    lanes.load_constants(l, constants, 0);
  }
  for (auto _ : state) {
    stalk::bond::update_lanes(lanes, n, 1e-6);
    benchmark::DoNotOptimize(lanes.tensile);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * n));
}
BENCHMARK(BM_ParallelBondLanes);

}  // namespace
