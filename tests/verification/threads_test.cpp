// Verification 9: one thread and two threads give identical results, bit for bit — the default
// specimen pulled apart by grips until bonds break, and (with tools) pressed by a moving tool;
// and so does a run whose thread count changes between steps.
#include <algorithm>
#include <string>

#include "sim_support.h"
#include "tool/shape.h"

namespace stalk::test {
namespace {

/// The default specimen with its material table (specimen materials, then steel).
sim::Simulation default_specimen(int n_threads, bool bonded_pairs_contact = true) {
  // Weak bonds, so that the short run reaches failure (the paper's σc/Sn is 2.3 mm of stretch).
  auto spec = build_document(specimen_document(
      "tomato_shear_80mm.yaml",
      {"bonds.critical_normal_stress=0.5 MPa", "bonds.critical_shear_stress=0.5 MPa"}));
  material::Library library;
  auto materials = spec.spec.materials;
  materials.push_back(library.material("steel", kSourceDir / "specimens", {}, "steel"));
  auto table = sim::make_material_table(materials, library.interactions(kSourceDir / "specimens"));
  sim::Settings s;
  s.n_threads = n_threads;
  s.bonded_pairs_contact = bonded_pairs_contact;
  return sim::Simulation(std::move(spec.particles), std::move(spec.bonds), std::move(table), s);
}

/// Particles within `depth` of either end, as two lists.
std::pair<std::vector<std::uint32_t>, std::vector<std::uint32_t>> ends(const sim::Simulation& s,
                                                                       double depth) {
  double lo = 1e300, hi = -1e300;
  for (const auto& x : s.particles().position)
    lo = std::min(lo, x.z()), hi = std::max(hi, x.z());
  std::vector<std::uint32_t> a, b;
  for (std::uint32_t p = 0; p < s.particles().size(); ++p) {
    if (s.particles().position[p].z() < lo + depth) a.push_back(p);
    if (s.particles().position[p].z() > hi - depth) b.push_back(p);
  }
  return {a, b};
}

/// Grips on both ends, one of them pulled at 2 m/s; pull runs it 1500 steps.
void grip_ends(sim::Simulation& s) {
  const auto [a, b] = ends(s, 3e-3);
  s.add_grip("fixed end", a, Vec3::Zero());
  s.add_grip("pulled end", b, {0, 0, 2.0});
}

void pull(sim::Simulation& s) {
  grip_ends(s);
  s.run(1500);
}

/// The checks of two pulls to failure that must agree bit for bit, and the verification row
/// `quantity` recording whether they do.
void check_same_pull(const sim::Simulation& one, const sim::Simulation& other,
                     const std::string& quantity) {
  REQUIRE(one.n_broken_bonds() > 0);  // the run reached failure, the hardest part to keep
  CHECK(one.n_broken_bonds() == other.n_broken_bonds());
  CHECK(same_bits(one.particles().position, other.particles().position));
  CHECK(same_bits(one.motion().velocity, other.motion().velocity));
  CHECK(same_bits(one.motion().angular_velocity, other.motion().angular_velocity));
  CHECK(same_bits(one.bond_state().shear_force, other.bond_state().shear_force));
  CHECK(same_bits(one.bond_state().break_time, other.bond_state().break_time));
  CHECK(one.energy().balance() == other.energy().balance());
  const bool identical = same_bits(one.particles().position, other.particles().position) &&
                         same_bits(one.motion().velocity, other.motion().velocity);
  record_verification("9 threads", quantity, "bitwise equality of all columns", 0.0,
                      identical ? 0.0 : 1.0);
}

TEST_CASE("One and two threads pull the default specimen apart identically",
          "[verification][threads]") {
  auto one = default_specimen(1);
  auto two = default_specimen(2);
  pull(one), pull(two);
  check_same_pull(one, two, "tension to failure, 1 vs 2 threads");
}

TEST_CASE("A run whose thread count changes between steps, odd teams included, matches one thread",
          "[verification][threads]") {
  // Which thread does a block changes from step to step (blocks.h); the blocks and the order of
  // every sum do not. Teams of 3 take a pair and a thread alone.
  auto one = default_specimen(1);
  auto mixed = default_specimen(3);
  pull(one);
  grip_ends(mixed);
  const int teams[] = {3, 2, 1, 4};
  for (int k = 0; k < 15; ++k) {
    mixed.set_threads(teams[k % 4]);
    mixed.run(100);
  }
  check_same_pull(one, mixed, "tension to failure, 1 vs 3, 2, 1, 4 threads in turn");
}

/// Returns the most contacts the blade had at once (at 2 m/s it knocks particles clear, so at
/// the end it may touch none).
int press(sim::Simulation& s) {
  // The paper's shear insert (edge across the stalk: thickness along z after the turn)
  // descending at mid-length, the stalk lying on a fixed plane below.
  tool::Tool blade("blade", tool::make_wedge(15e-3, 30.0 * 3.14159265358979 / 180, 40e-3, 12e-3), 3,
                   {0, 5.05e-3, 40e-3},
                   Eigen::Quaterniond(Eigen::AngleAxisd(1.5707963267948966, Vec3::UnitY())));
  blade.motion().velocity = {0, -2.0, 0};
  tool::Tool floor("floor", tool::make_plane(), 3, {0, -5.0e-3, 0},
                   Eigen::Quaterniond(Eigen::AngleAxisd(-1.5707963267948966, Vec3::UnitX())));
  s.add_tool(std::move(blade));
  s.add_tool(std::move(floor));
  int most = 0;
  for (int k = 0; k < 2500; ++k) {
    s.step();
    most = std::max(most, static_cast<int>(s.tools()[0].sensor().n_contacts));
  }
  return most;
}

TEST_CASE("One and two threads press the default specimen with the blade identically",
          "[verification][threads]") {
  auto one = default_specimen(1);
  auto two = default_specimen(2);
  REQUIRE(press(one) > 0);
  press(two);
  REQUIRE(one.n_broken_bonds() > 0);
  CHECK(one.tools()[0].sensor().force == two.tools()[0].sensor().force);
  CHECK(one.tools()[1].sensor().torque == two.tools()[1].sensor().torque);
  CHECK(same_bits(one.contacts().tangential_spring, two.contacts().tangential_spring));
  CHECK(same_bits(one.tool_contacts().tangential_spring, two.tool_contacts().tangential_spring));
  const bool identical = same_bits(one.particles().position, two.particles().position) &&
                         same_bits(one.motion().angular_velocity, two.motion().angular_velocity);
  CHECK(identical);
  record_verification("9 threads", "blade pressing to failure, 1 vs 2 threads",
                      "bitwise equality of all columns", 0.0, identical ? 0.0 : 1.0);
}

TEST_CASE("Without Hertz-Mindlin between bonded spheres, one and two threads press identically",
          "[verification][threads]") {
  // Here the contact pass asks whether each pair's bond is intact while the bond pass, on the
  // other thread, breaks bonds: the answer must not depend on which ran first (a bond's status
  // changes only after both passes). The race this rules out is rare in this scene, at the
  // boundary of the threads' halves; the test checks the configuration as a whole.
  auto one = default_specimen(1, false);
  auto two = default_specimen(2, false);
  REQUIRE(press(one) > 0);
  press(two);
  REQUIRE(one.n_broken_bonds() > 0);
  CHECK(one.n_broken_bonds() == two.n_broken_bonds());
  CHECK(one.tools()[0].sensor().force == two.tools()[0].sensor().force);
  CHECK(same_bits(one.contacts().tangential_spring, two.contacts().tangential_spring));
  CHECK(same_bits(one.particles().position, two.particles().position));
  CHECK(same_bits(one.motion().angular_velocity, two.motion().angular_velocity));
  CHECK(one.energy().balance() == two.energy().balance());
}

}  // namespace
}  // namespace stalk::test
