// The bond lanes (lib/bond/parallel_bond_lanes.h) against the scalar parallel bond they must
// reproduce bit for bit, in the vectorized lanes and in those that take the scalar kernel.
#include <algorithm>
#include <cmath>
#include <random>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "bond/parallel_bond_lanes.h"
#include "store/bond_store.h"
#include "support.h"

using namespace stalk;
using base::Vec3;
using bond::BodyMotion;
using bond::BondLanes;
using bond::BondState;
using test::same_bits;

namespace {

constexpr double kR = 0.75e-3;  // particle radius, m

struct Case {
  BodyMotion i, j;
  BondState state;
  Vec3 previous;  // n of the last update
};

// Bonds as a loaded tube holds them: centres about 2r apart, velocities of cm/s, spins up to
// 50 rad/s, and in every fourth bond a common spin of 850 rad/s (θ = ω̄Δt = 8.5e-4 at
// Δt = 1e-6 s, near the end of the series, where its terms matter to 1e-11), a normal that
// turned by up to 1e-4 rad since the last step, loads of newtons and millinewton-metres in the
// old contact plane.
std::vector<Case> random_cases(std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const auto vec = [&](double s) { return Vec3(s * u(rng), s * u(rng), s * u(rng)); };
  std::vector<Case> out(n);
  for (std::size_t k = 0; k < n; ++k) {
    Case& c = out[k];
    const Vec3 axis = vec(1.0).normalized();
    c.i = {vec(1e-2), vec(1e-2), vec(50.0), kR * (1.0 + 0.1 * u(rng))};
    c.j = {c.i.position + (2 * kR + 1e-5 * u(rng)) * axis, vec(1e-2), vec(50.0),
           kR * (1.0 + 0.1 * u(rng))};
    if (k % 4 == 0) {
      const Vec3 spin = 850.0 * vec(1.0).normalized();
      c.i.angular_velocity += spin, c.j.angular_velocity += spin;
    }
    c.previous = (axis + vec(1e-4)).normalized();
    const auto in_plane = [&](const Vec3& v) { return v - v.dot(c.previous) * c.previous; };
    c.state = {2.0 * u(rng), in_plane(vec(2.0)), 1e-3 * u(rng), in_plane(vec(1e-3))};
  }
  return out;
}

bond::BondParameters bond_of(std::size_t k) {
  // The paper's bond with ±20 % scatter, so each lane carries its own constants.
  const double s = 1.0 + 0.2 * std::sin(1.0 + static_cast<double>(k));
  return {1.0611e-3 * s, 1.0367e10 / s, 7.5859e9 * s, 24e6 * s, 20e6 / s, 0.0};
}

store::BondStore store_of(std::size_t n) {
  store::BondStore bonds;
  bonds.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const auto p = bond_of(k);
    bonds.radius[k] = p.radius, bonds.normal_stiffness[k] = p.normal_stiffness;
    bonds.shear_stiffness[k] = p.shear_stiffness;
    bonds.critical_normal_stress[k] = p.critical_normal_stress;
    bonds.critical_shear_stress[k] = p.critical_shear_stress;
  }
  return bonds;
}

// |a − b| relative to the larger of |b| and the quantity's scale.
double deviation(const Vec3& a, const Vec3& b, double scale) {
  return (a - b).norm() / std::max(b.norm(), scale);
}

// The columns of a chain of bonds for load_rows, store_rows and update_rows: bond k joins
// particles 2k and 2k + 1; loads and indices start at values no update gives.
struct Columns {
  std::vector<std::uint32_t> pi, pj;
  std::vector<Vec3> x, v, w;
  std::vector<double> r, fn, mt, tensile, shear;
  std::vector<Vec3> fs, mb, previous, force_i, torque_i, torque_j;

  explicit Columns(const std::vector<Case>& cs) {
    for (std::size_t k = 0; k < cs.size(); ++k) {
      pi.push_back(static_cast<std::uint32_t>(2 * k));
      pj.push_back(static_cast<std::uint32_t>(2 * k + 1));
      for (const BodyMotion* b : {&cs[k].i, &cs[k].j})
        x.push_back(b->position), v.push_back(b->velocity), w.push_back(b->angular_velocity),
            r.push_back(b->radius);
      fn.push_back(cs[k].state.normal_force), mt.push_back(cs[k].state.twisting_moment);
      fs.push_back(cs[k].state.shear_force), mb.push_back(cs[k].state.bending_moment);
      previous.push_back(cs[k].previous);
    }
    tensile.assign(cs.size(), -1.0), shear.assign(cs.size(), -1.0);
    force_i.assign(cs.size(), Vec3(-7.0, -7.0, -7.0)), torque_i = force_i, torque_j = force_i;
  }
  bond::BondColumns view(const bond::BondConstants& k) {
    return {pi.data(),
            pj.data(),
            x.data(),
            v.data(),
            w.data(),
            r.data(),
            &k,
            fn.data(),
            fs.data(),
            mt.data(),
            mb.data(),
            previous.data(),
            force_i.data(),
            torque_i.data(),
            torque_j.data(),
            tensile.data(),
            shear.data()};
  }
};

}  // namespace

TEST_CASE("the bond lanes give the scalar parallel bond's bits", "[bond][lanes]") {
  constexpr double dt = 1e-6;
  const std::size_t n_bonds = 1000;
  const auto cases = random_cases(n_bonds, 7);
  const store::BondStore bonds = store_of(n_bonds);
  const bond::BondConstants constants(bonds);
  double worst_force = 0, worst_moment = 0, worst_load = 0, worst_index = 0;
  std::size_t k = 0, n_reference = 0;
  // Chunks of several fills, the full one included, so the vector remainder is covered too.
  const int fills[] = {1, 3, bond::kLanes, 7, bond::kLanes - 1, 16, bond::kLanes};
  for (int chunk = 0; k < n_bonds; ++chunk) {
    BondLanes lanes;
    const int n = static_cast<int>(std::min<std::size_t>(fills[chunk % 7], n_bonds - k));
    for (int l = 0; l < n; ++l) {
      const Case& c = cases[k + l];
      lanes.load_bodies(l, c.i, c.j);
      lanes.load_state(l, c.state, c.previous);
      lanes.load_constants(l, constants, k + l);
    }
    bond::update_lanes(lanes, n, dt);
    for (int l = 0; l < n; ++l, ++k) {
      const Case& c = cases[k];
      n_reference += bond::needs_reference(lanes, l);
      const auto kin = bond::bond_kinematics(c.i, c.j, c.previous, dt, false);
      const auto ref = bond::update_parallel_bond(bond_of(k), c.state, kin);
      const BondState s = lanes.out_state(l);
      const bond::BondLoads loads = lanes.out_loads(l);
      CHECK(lanes.out_normal(l) == kin.normal);
      worst_force = std::max({worst_force, std::abs(s.normal_force - ref.state.normal_force) / 2.0,
                              deviation(s.shear_force, ref.state.shear_force, 2.0)});
      worst_moment =
          std::max({worst_moment, std::abs(s.twisting_moment - ref.state.twisting_moment) / 1e-3,
                    deviation(s.bending_moment, ref.state.bending_moment, 1e-3)});
      worst_load = std::max({worst_load, deviation(loads.force_i, ref.loads.force_i, 2.0),
                             deviation(loads.force_j, ref.loads.force_j, 2.0),
                             deviation(loads.torque_i, ref.loads.torque_i, 1e-3),
                             deviation(loads.torque_j, ref.loads.torque_j, 1e-3)});
      worst_index = std::max({worst_index,
                              std::abs(lanes.tensile[l] - ref.failure.tensile_index) /
                                  std::max(std::abs(ref.failure.tensile_index), 1e-3),
                              std::abs(lanes.shearing[l] - ref.failure.shear_index) /
                                  std::max(ref.failure.shear_index, 1e-3)});
    }
  }
  INFO("worst relative deviation: forces " << worst_force << ", moments " << worst_moment
                                           << ", loads " << worst_load << ", indices "
                                           << worst_index);
  CHECK(n_reference == 0);  // no lane of these needs the scalar kernel
  CHECK(worst_force == 0.0);
  CHECK(worst_moment == 0.0);
  CHECK(worst_load == 0.0);
  CHECK(worst_index == 0.0);
}

TEST_CASE("a bond's first update and a large spin take the scalar kernel, bit for bit",
          "[bond][lanes]") {
  constexpr double dt = 1e-6;
  auto cases = random_cases(3, 11);
  cases[0].previous = Vec3::Zero(), cases[0].state = {};      // formed: the first update
  cases[1].i.angular_velocity = Vec3(1500.0, -800.0, 600.0);  // θ = 1.8e-3 rad in one step
  cases[1].j.angular_velocity = Vec3(1500.0, -800.0, 700.0);
  // cases[2]: an ordinary bond, in the vectorized lanes
  const store::BondStore bonds = store_of(3);
  const bond::BondConstants constants(bonds);
  BondLanes lanes;
  for (int l = 0; l < 3; ++l) {
    lanes.load_bodies(l, cases[l].i, cases[l].j);
    lanes.load_state(l, cases[l].state, cases[l].previous);
    lanes.load_constants(l, constants, l);
  }
  bond::update_lanes(lanes, 3, dt);
  CHECK(bond::needs_reference(lanes, 0));
  CHECK(bond::needs_reference(lanes, 1));
  CHECK_FALSE(bond::needs_reference(lanes, 2));
  for (int l = 0; l < 2; ++l) {
    bond::update_lane_reference(lanes, l, bond_of(l), dt);
    const auto kin = bond::bond_kinematics(cases[l].i, cases[l].j, cases[l].previous, dt, false);
    const auto ref = bond::update_parallel_bond(bond_of(l), cases[l].state, kin);
    const BondState s = lanes.out_state(l);
    const bond::BondLoads loads = lanes.out_loads(l);
    CHECK(lanes.out_normal(l) == kin.normal);
    CHECK(s.normal_force == ref.state.normal_force);
    CHECK(s.shear_force == ref.state.shear_force);
    CHECK(s.twisting_moment == ref.state.twisting_moment);
    CHECK(s.bending_moment == ref.state.bending_moment);
    CHECK(loads.force_i == ref.loads.force_i);
    CHECK(loads.torque_i == ref.loads.torque_i);
    CHECK(loads.torque_j == ref.loads.torque_j);
    CHECK(lanes.tensile[l] == ref.failure.tensile_index);
    CHECK(lanes.shearing[l] == ref.failure.shear_index);
  }
}

TEST_CASE("the lanes' constants are formed as the scalar kernel forms them", "[bond][lanes]") {
  const store::BondStore bonds = store_of(1);
  const bond::BondConstants c(bonds);
  const auto p = bond_of(0);
  CHECK(c.normal[0] == p.normal_stiffness * p.area());
  CHECK(c.shear[0] == p.shear_stiffness * p.area());
  CHECK(c.twisting[0] == p.shear_stiffness * p.polar_moment());
  CHECK(c.bending[0] == p.normal_stiffness * p.bending_moment_of_area());
  CHECK(c.inv_area[0] == 1.0 / p.area());
  CHECK(c.inv_radius[0] == 1.0 / p.radius);
  CHECK(c.critical_normal_stress[0] == p.critical_normal_stress);
  CHECK(c.critical_shear_stress[0] == p.critical_shear_stress);
}

TEST_CASE("load_rows and store_rows carry a block's intact bonds through the lanes",
          "[bond][lanes]") {
  // A block as the step loop sees it: every third bond broken (the rows of a chunk are then not
  // consecutive), then one chunk of consecutive rows. Each intact row must come out as the
  // scalar kernel gives it for the same inputs, bit for bit, and no broken row may change.
  constexpr double dt = 1e-6;
  const std::size_t n_bonds = 3 * bond::kLanes + bond::kLanes;
  const auto cases = random_cases(n_bonds, 5);
  const store::BondStore bonds = store_of(n_bonds);
  const bond::BondConstants constants(bonds);
  Columns cols(cases);
  const bond::BondColumns columns = cols.view(constants);
  const Vec3 untouched(-7.0, -7.0, -7.0);
  const auto is_intact = [](std::size_t k) { return k >= 3 * bond::kLanes || k % 3 != 0; };
  std::size_t k = 0;
  int n_chunks = 0, n_consecutive = 0;
  while (k < n_bonds) {
    std::uint32_t row[bond::kLanes];
    int n = 0;
    for (; k < n_bonds && n < bond::kLanes; ++k)
      if (is_intact(k)) row[n++] = static_cast<std::uint32_t>(k);
    BondLanes lanes;
    bond::load_rows(lanes, n, row, columns);
    bond::update_lanes(lanes, n, dt);
    for (int l = 0; l < n; ++l)
      if (bond::needs_reference(lanes, l))
        bond::update_lane_reference(lanes, l, bond_of(row[l]), dt);
    bond::store_rows(lanes, n, row, columns);
    ++n_chunks, n_consecutive += row[n - 1] - row[0] == static_cast<std::uint32_t>(n - 1);
  }
  CHECK(n_chunks == 3);  // 64 intact of the first 96, then 32 in a run
  CHECK(n_consecutive == 1);
  double worst = 0;
  for (std::size_t b = 0; b < n_bonds; ++b) {
    const Case& c = cases[b];
    if (!is_intact(b)) {
      CHECK(cols.fn[b] == c.state.normal_force);
      CHECK(cols.fs[b] == c.state.shear_force);
      CHECK(cols.previous[b] == c.previous);
      CHECK(cols.force_i[b] == untouched);
      CHECK(cols.tensile[b] == -1.0);
      continue;
    }
    const auto kin = bond::bond_kinematics(c.i, c.j, c.previous, dt, false);
    const auto ref = bond::update_parallel_bond(bond_of(b), c.state, kin);
    worst = std::max({worst, std::abs(cols.fn[b] - ref.state.normal_force) / 2.0,
                      deviation(cols.fs[b], ref.state.shear_force, 2.0),
                      std::abs(cols.mt[b] - ref.state.twisting_moment) / 1e-3,
                      deviation(cols.mb[b], ref.state.bending_moment, 1e-3),
                      deviation(cols.previous[b], kin.normal, 1.0),
                      deviation(cols.force_i[b], ref.loads.force_i, 2.0),
                      deviation(cols.torque_i[b], ref.loads.torque_i, 1e-3),
                      deviation(cols.torque_j[b], ref.loads.torque_j, 1e-3),
                      std::abs(cols.tensile[b] - ref.failure.tensile_index) /
                          std::max(std::abs(ref.failure.tensile_index), 1e-3),
                      std::abs(cols.shear[b] - ref.failure.shear_index) /
                          std::max(ref.failure.shear_index, 1e-3)});
  }
  INFO("worst relative deviation of a row: " << worst);
  CHECK(worst == 0.0);
}

TEST_CASE("a run of intact bonds updated in place gives the lanes' bits", "[bond][lanes]") {
  // update_rows reads and writes the columns themselves; it must leave them exactly as
  // load_rows, update_lanes and store_rows do, rows outside the run untouched: a full run in
  // the middle of the columns and a short one at their end, as the step loop makes them.
  constexpr double dt = 1e-6;
  const std::size_t n_bonds = 3 * bond::kLanes;
  const auto cases = random_cases(n_bonds, 13);
  const store::BondStore bonds = store_of(n_bonds);
  const bond::BondConstants constants(bonds);
  Columns buffered(cases), in_place(cases);
  for (const auto& [first, n] :
       {std::pair{std::size_t{37}, bond::kLanes}, std::pair{n_bonds - 11, 11}}) {
    std::uint32_t row[bond::kLanes];
    for (int l = 0; l < n; ++l)
      row[l] = static_cast<std::uint32_t>(first + l);
    BondLanes a, b;
    bond::load_rows(a, n, row, buffered.view(constants));
    bond::update_lanes(a, n, dt);
    for (int l = 0; l < n; ++l)
      REQUIRE_FALSE(bond::needs_reference(a, l));
    bond::store_rows(a, n, row, buffered.view(constants));
    REQUIRE_FALSE(bond::load_bodies_rows(b, n, first, in_place.view(constants), dt));
    bond::update_rows(b, n, first, in_place.view(constants), dt);
  }
  CHECK(same_bits(in_place.fn, buffered.fn));
  CHECK(same_bits(in_place.mt, buffered.mt));
  CHECK(same_bits(in_place.fs, buffered.fs));
  CHECK(same_bits(in_place.mb, buffered.mb));
  CHECK(same_bits(in_place.previous, buffered.previous));
  CHECK(same_bits(in_place.force_i, buffered.force_i));
  CHECK(same_bits(in_place.torque_i, buffered.torque_i));
  CHECK(same_bits(in_place.torque_j, buffered.torque_j));
  CHECK(same_bits(in_place.tensile, buffered.tensile));
  CHECK(same_bits(in_place.shear, buffered.shear));
  CHECK(in_place.fn[36] == cases[36].state.normal_force);  // before the first run
  CHECK(in_place.tensile[36] == -1.0);
  CHECK(in_place.fn[37] != cases[37].state.normal_force);  // in it
}

TEST_CASE("load_bodies_rows sends a run to the scalar kernel exactly when a lane needs it",
          "[bond][lanes]") {
  // Spins that put θ² = |ω̄ Δt|² within a few roundings of the series' limit, in one lane of
  // each run, and a bond's first update: the pre-check must agree with needs_reference on the
  // kernel's own output, lane for lane.
  constexpr double dt = 1e-6;
  constexpr int n = bond::kLanes;
  const store::BondStore bonds = store_of(n);
  const bond::BondConstants constants(bonds);
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int n_sent = 0, n_runs = 0;
  for (int trial = 0; trial < 400; ++trial, ++n_runs) {
    auto cases = random_cases(n, 100 + static_cast<unsigned>(trial));
    const int l0 = trial % n;
    if (trial % 40 == 39) {
      cases[l0].previous = Vec3::Zero(), cases[l0].state = {};
    } else {
      // |θ| = 1e-3 (1 + ε), ε of a few 1e-16: just inside or just outside the series.
      const Vec3 axis = Vec3(u(rng), u(rng), u(rng)).normalized();
      const double theta = 1e-3 * (1.0 + 4e-16 * u(rng));
      cases[l0].i.angular_velocity = cases[l0].j.angular_velocity = theta / dt * axis;
    }
    Columns c(cases);
    BondLanes a, b;
    std::uint32_t row[n];
    for (int l = 0; l < n; ++l)
      row[l] = static_cast<std::uint32_t>(l);
    bond::load_rows(a, n, row, c.view(constants));
    bond::update_lanes(a, n, dt);
    bool any = false;
    for (int l = 0; l < n; ++l)
      any = any || bond::needs_reference(a, l);
    const bool sent = bond::load_bodies_rows(b, n, 0, c.view(constants), dt);
    CHECK(sent == any);
    n_sent += sent;
  }
  INFO(n_sent << " of " << n_runs << " runs sent to the scalar kernel");
  CHECK(n_sent > 20);  // the threshold is crossed both ways
  CHECK(n_sent < n_runs - 20);
}
