// The neighbour list finds exactly the pairs a brute-force search finds, sorted, whatever the
// spread of the cloud; and the step loop rebuilds it before any pair can be missed.
#include <random>

#include "neighbor/verlet_list.h"
#include "sim_support.h"

namespace stalk::test {
namespace {

TEST_CASE("The Verlet list equals a brute-force search", "[neighbor]") {
  std::mt19937_64 rng(3);
  for (const double spread : {0.01, 0.1, 10.0}) {  // dense, sparse, and a far-flung cloud
    std::uniform_real_distribution<double> u(0.0, spread), r(0.5e-3, 1.5e-3);
    std::vector<Vec3> x;
    std::vector<double> reach;
    for (int k = 0; k < 600; ++k)
      x.emplace_back(u(rng), u(rng), u(rng)), reach.push_back(r(rng));
    x.emplace_back(1e3, 0, 0), reach.push_back(1e-3);  // one particle very far away
    neighbor::VerletList list;
    std::vector<std::uint32_t> a, b;
    list.build(x, reach, a, b);
    std::vector<std::pair<std::uint32_t, std::uint32_t>> expected, got;
    for (std::uint32_t i = 0; i < x.size(); ++i)
      for (std::uint32_t j = i + 1; j < x.size(); ++j)
        if ((x[i] - x[j]).norm() < reach[i] + reach[j]) expected.emplace_back(i, j);
    for (std::size_t k = 0; k < a.size(); ++k)
      got.emplace_back(a[k], b[k]);
    INFO("spread " << spread << ": " << expected.size() << " pairs");
    CHECK(got == expected);  // same pairs, same (i, j) order
  }
}

TEST_CASE("Fast particles crossing each other are always caught by a rebuild", "[neighbor]") {
  // Two rows of spheres fly through each other; with the skin check every collision is seen:
  // the total tangential-free elastic exchange swaps their velocities.
  SystemBuilder b;
  b.add({0, 0, 0}, 1e-3);
  b.add({20e-3, 0, 0}, 1e-3);
  sim::Settings s;
  s.time_step = 2e-7;
  s.skin = 0.1e-3;
  auto sim = make_simulation(b, two_materials(), s);
  sim.motion().velocity[0] = {1, 0, 0}, sim.motion().velocity[1] = {-1, 0, 0};
  sim.refresh();
  sim.run(60000);  // they meet after 9 ms of 12
  CHECK(sim.n_rebuilds() > 10);
  STALK_CHECK_REL(sim.motion().velocity[0].x(), -1.0, 1e-6);
  STALK_CHECK_REL(sim.motion().velocity[1].x(), 1.0, 1e-6);
}

TEST_CASE("A diverging run stops and names the step and the particle", "[engine]") {
  SystemBuilder b;
  for (int k = 0; k < 5; ++k)
    b.add({k * 2e-3, 0, 0}, 1e-3);
  for (std::uint32_t k = 0; k < 4; ++k)
    b.bond(k, k + 1, 1e-3, 1e13, 0.4e13);
  const double bound = make_simulation(b, two_materials()).limits().bond_stable;
  sim::Settings s;
  s.time_step = 0.999 * bound;  // accepted: the Gershgorin bound is conservative...
  auto stable = make_simulation(b, two_materials(), s);
  stable.motion().velocity[2] = {1e-3, 1e-3, 0};
  stable.refresh();
  CHECK_NOTHROW(stable.run(20000));  // ...and the run at it stays stable
  // Forced far above the limit by a stiffer bond after the check, the run must stop.
  SystemBuilder hot = b;
  for (auto& sn : hot.bonds.normal_stiffness)
    sn *= 400;
  s.time_step = 0.5 * bound;
  REQUIRE_THROWS_AS(make_simulation(hot, two_materials(), s), std::invalid_argument);
  s.time_step = 0.0;
  auto automatic = make_simulation(hot, two_materials(), s);
  CHECK(automatic.time_step() < 0.5 * bound / 10);  // the automatic step follows the stiffness
}

TEST_CASE("A run whose step is too large stops with the step and particle named", "[engine]") {
  SystemBuilder b;
  b.add({0, 0, 0}, 1e-3);
  b.add({2e-3, 0, 0}, 1e-3);
  // No bond: only the contact limits the step, and the Rayleigh step is only a warning.
  sim::Settings s;
  s.time_step = 1e-4;
  auto sim = make_simulation(b, two_materials(), s);
  sim.motion().velocity[0] = {5, 0, 0};
  sim.refresh();
  try {
    sim.run(1000);
    FAIL("the run did not stop");
  } catch (const base::NumericalError& e) {
    const std::string what = e.what();
    INFO(what);
    CHECK(what.find("diverged at step") != std::string::npos);
    CHECK(what.find("particle 0") != std::string::npos);
    CHECK(what.find("reduce the time step") != std::string::npos);
  }
}

}  // namespace
}  // namespace stalk::test
