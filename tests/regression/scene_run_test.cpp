// The example scenes of tests/scenes run through `stalk run` and give the physics they
// describe: the drop conserves its energy balance and bounces with the pair's restitution;
// the bonded pair breaks when its stretch reaches σc/Sn.
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "support.h"

namespace stalk::test {
namespace {

using Table = std::map<std::string, std::vector<double>>;

Table run_scene(const std::string& scene, const std::string& name, const std::string& args = "") {
  const auto out = fresh_folder(name);
  const std::string cmd = std::string(STALK_BINARY) + " run " +
                          (kSourceDir / "tests" / "scenes" / scene).string() + " --out " +
                          out.string() + " " + args + " > " + (out / "log.txt").string() + " 2>&1";
  REQUIRE(std::system(cmd.c_str()) == 0);
  std::ifstream in(out / "series.csv");
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  for (std::stringstream ss(line); std::getline(ss, line, ',');)
    names.push_back(line);
  Table t;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    for (const auto& n : names) {
      std::string cell;
      std::getline(ss, cell, ',');
      t[n].push_back(std::stod(cell));
    }
  }
  std::ifstream summary(out / "summary.json");
  const auto j = nlohmann::json::parse(summary);
  CHECK(j["status"] == "finished");
  return t;
}

TEST_CASE("The sphere-drop scene bounces and keeps its energy balance", "[scene]") {
  const Table t = run_scene("sphere_drop.yaml", "drop");
  const auto& z = t.at("particle.0.position.z");
  const auto& balance = t.at("energy.balance");
  REQUIRE(z.size() == 501);
  // It reaches the floor (overlap > 0 at the lowest point), bounces up, and comes to rest on
  // the floor at the overlap that carries its weight.
  const auto low = std::min_element(z.begin(), z.end());
  CHECK(*low < 1e-3);
  CHECK(*std::max_element(low, z.end()) > *low + 1e-5);
  CHECK(z.back() < 1e-3);
  CHECK(z.back() > 1e-3 - 1e-6);
  CHECK(t.at("energy.dissipated").back() > 0);  // the EDEM dashpot took its share
  STALK_CHECK_REL(balance.back(), balance.front(), 1e-6);
}

TEST_CASE("The bonded-pair scene breaks at the tensile strength", "[scene]") {
  const Table t = run_scene("bonded_pair_pull.yaml", "pull");
  const auto& broken = t.at("bonds.broken");
  const auto& time = t.at("time");
  const auto first = std::find(broken.begin(), broken.end(), 1.0) - broken.begin();
  REQUIRE(static_cast<std::size_t>(first) < broken.size());
  // σc/Sn = 1e-6 m of stretch at 1 mm/s: 1 ms, within one recording interval (0.02 ms).
  CHECK(std::abs(time[static_cast<std::size_t>(first)] - 1e-3) <= 2e-5 + 1e-12);
  // Before the break the grip feels Sn·A·stretch; after it, nothing.
  const std::size_t before = static_cast<std::size_t>(first) - 1;
  const double stretch = t.at("particle.1.position.x")[before] - 2e-3;
  const double area = 3.14159265358979 * 0.5e-3 * 0.5e-3;
  STALK_CHECK_REL(-t.at("grip.pulled.reaction.x")[before], 1e12 * area * stretch, 1e-6);
  CHECK(t.at("grip.pulled.reaction.x").back() == 0.0);
}

TEST_CASE("The blade scene presses the built-in specimen against its plate", "[scene]") {
  const Table t = run_scene("blade_on_stalk.yaml", "blade");
  const auto& blade = t.at("tool.blade.force.y");
  const auto& plate = t.at("tool.plate.force.y");
  // The blade touches after 0.02 mm of travel and is pushed back up (+y on the blade); the
  // plate is pushed down; the tools did work on the specimen.
  CHECK(t.at("tool.blade.contacts").back() > 0);
  CHECK(blade.back() > 0);
  CHECK(plate.back() < 0);
  CHECK(t.at("energy.tool_work").back() > 0);
  STALK_CHECK_REL(t.at("tool.blade.position.y").back(), 5.02e-3 - 1.0 * t.at("time").back(), 1e-9);
  // The energy balance closes up to the integration error of velocity Verlet, even in this
  // violent contact (1 m/s), at the default step and at a quarter of it (6.8e-7 and 5.3e-7 of
  // the tools' work when written; while rolling friction chattered, theory §12, it was up to
  // 0.1 and fell with the step).
  const auto balance_error = [](const Table& r) {
    return std::abs(r.at("energy.balance").back() - r.at("energy.balance").front()) /
           r.at("energy.tool_work").back();
  };
  const Table fine = run_scene("blade_on_stalk.yaml", "blade-fine", "--set bond_fraction=0.125");
  const double coarse_error = balance_error(t), fine_error = balance_error(fine);
  INFO("balance error per tool work: " << coarse_error << " at the default step, " << fine_error
                                       << " at a quarter of it");
  CHECK(coarse_error < 1e-5);
  CHECK(fine_error < 1e-5);
}

}  // namespace
}  // namespace stalk::test
