// The built-in material library: every value sourced and read in SI, every interaction pair of
// the stalk tissues and steel present, with the values Gao et al. 2024 fixed.
#include <algorithm>
#include <filesystem>
#include <fstream>

#include "config/reader.h"
#include "support.h"

using namespace stalk;

TEST_CASE("built-in materials load with sources and derived modulus", "[material]") {
  const material::Library library;
  const auto names = material::Library::builtin_names();
  CHECK(names == std::vector<std::string>{"steel", "tomato_bast", "tomato_core", "tomato_node"});
  for (const auto& name : names) {
    INFO(name);
    const auto m = library.material(name, {}, {"test"}, "material");
    CHECK(m.density > 0);
    STALK_CHECK_REL(m.youngs_modulus(), 2 * m.shear_modulus * (1 + m.poisson_ratio), 1e-15);
    const auto doc = config::Document::load_file(test::kSourceDir / "materials" / (name + ".yaml"));
    const config::Reader r(doc, material::material_schema());
    for (const char* key : {"density", "shear_modulus", "poisson_ratio"})
      CHECK(!r.source(key).empty());
  }
  const auto bast = library.material("tomato_bast", {}, {"test"}, "material");
  CHECK(bast.poisson_ratio == 0.2);  // Gao et al. 2024, Eq. (3)
  const auto steel = library.material("steel", {}, {"test"}, "material");
  CHECK(steel.density == 7850);
}

TEST_CASE("interaction pairs cover the stalk tissues and steel", "[material]") {
  const auto pairs = material::Library().interactions({});
  const std::vector<std::string> stalk = {"tomato_bast", "tomato_core", "tomato_node"};
  auto find = [&](std::string a, std::string b) {
    if (b < a) std::swap(a, b);
    return std::find_if(pairs.begin(), pairs.end(), [&](const material::InteractionPair& p) {
      return p.materials[0] == a && p.materials[1] == b;
    });
  };
  for (const auto& a : stalk) {
    for (const auto& b : stalk) {
      const auto p = find(a, b);
      REQUIRE(p != pairs.end());
      CHECK(p->restitution == 0.3);  // factors A, B, C
      CHECK(p->static_friction == 0.7);
      CHECK(p->rolling_friction == 0.1);
    }
    const auto s = find(a, "steel");
    REQUIRE(s != pairs.end());
    CHECK(s->restitution == 0.3);  // factors D, E, F
    CHECK(s->static_friction == 0.5);
    CHECK(s->rolling_friction == 0.1);
  }
  CHECK(pairs.size() == 9);
}

TEST_CASE("materials are found next to the file, then in ../materials, then built in",
          "[material]") {
  namespace fs = std::filesystem;
  const fs::path root = test::fresh_folder("lookup");
  fs::create_directories(root / "specimens");
  fs::create_directories(root / "materials");
  const auto write = [](const fs::path& p, double density) {
    std::ofstream(p) << "density: {value: " << density << ", source: test}\n"
                     << "shear_modulus: {value: 1e8, source: test}\n"
                     << "poisson_ratio: {value: 0.2, source: test}\n";
  };
  write(root / "materials" / "tomato_bast.yaml", 1111);
  write(root / "materials" / "tomato_core.yaml", 2222);
  write(root / "specimens" / "tomato_core.yaml", 3333);
  const material::Library library;
  const fs::path folder = root / "specimens";
  CHECK(library.material("tomato_bast", folder, {"t"}, "m").density == 1111);  // ../materials
  CHECK(library.material("tomato_core", folder, {"t"}, "m").density == 3333);  // beside the file
  CHECK(library.material("tomato_node", folder, {"t"}, "m").density == 1000);  // built in
  CHECK(library.material("tomato_node", folder, {"t"}, "m").origin ==
        "<built-in>/materials/tomato_node.yaml");
  CHECK_THROWS_WITH(library.material("interactions", folder, {"t"}, "m"),
                    Catch::Contains("unknown material 'interactions'"));
  fs::remove_all(root);
}

TEST_CASE("a specimen opened by a relative path finds ../materials", "[material]") {
  namespace fs = std::filesystem;
  const fs::path root = test::fresh_folder("relative");
  fs::create_directories(root / "specimens");
  fs::create_directories(root / "materials");
  fs::copy_file(test::kSourceDir / "specimens/tomato_bend_120mm.yaml", root / "specimens/s.yaml");
  std::ofstream(root / "materials/tomato_bast.yaml")
      << "density: {value: 9000, source: test}\nshear_modulus: {value: 1e8, source: test}\n"
      << "poisson_ratio: {value: 0.2, source: test}\n";
  const fs::path before = fs::current_path();
  fs::current_path(root / "specimens");
  const auto doc = config::Document::load_file("s.yaml");
  fs::current_path(before);
  const auto spec = specimen::read_spec(doc, material::Library());
  CHECK(spec.materials.at(spec.material_index("tomato_bast")).density == 9000);
  fs::remove_all(root);
}

TEST_CASE("a specimen without bonds says so", "[material]") {
  const auto s = test::build_document(
      test::specimen_document("tomato_bend_120mm.yaml", {"particle.contact_radius=0.75 mm"}));
  CHECK(s.bonds.size() == 0);
  REQUIRE(s.spec.warnings.size() == 1);
  CHECK_THAT(s.spec.warnings[0], Catch::Contains("warning: the specimen has no bonds"));
}

TEST_CASE("interaction overrides reach every pair their patterns match", "[material]") {
  const material::Library library;
  CHECK(material::matches_pattern("tomato_*", "tomato_core"));
  CHECK(material::matches_pattern("*", "steel"));
  CHECK(material::matches_pattern("t*_b*t", "tomato_bast"));
  CHECK_FALSE(material::matches_pattern("tomato_*", "steel"));
  CHECK_FALSE(material::matches_pattern("tomato", "tomato_core"));
  const auto pairs = library.interactions(
      {}, {"steel.tomato_*.restitution=0.45", "tomato_*.tomato_*.static_friction=0.2"});
  int steel = 0, tissue = 0;
  for (const auto& p : pairs) {
    const bool with_steel = p.materials[0] == "steel" || p.materials[1] == "steel";
    if (with_steel) {
      ++steel;
      CHECK(p.restitution == 0.45);
      CHECK(p.static_friction == 0.5);  // untouched
    } else {
      ++tissue;
      CHECK(p.static_friction == 0.2);
      CHECK(p.restitution == 0.3);
    }
  }
  CHECK(steel == 3);
  CHECK(tissue == 6);
  CHECK_THROWS_WITH(library.interactions({}, {"tomato_*.steel.restitution=1.5"}),
                    Catch::Contains("--set interactions.tomato_*.steel.restitution=1.5") &&
                        Catch::Contains("(0, 1]"));
  CHECK_THROWS_WITH(library.interactions({}, {"wood.steel.restitution=0.5"}),
                    Catch::Contains("expected a pair of materials matching wood and steel"));
  CHECK_THROWS_WITH(library.interactions({}, {"steel.steel.stiffness=5"}),
                    Catch::Contains("expected restitution, static_friction or rolling_friction"));
  CHECK_THROWS_WITH(library.interactions({}, {"steel.restitution=5"}),
                    Catch::Contains("interactions.MATERIAL.MATERIAL.KEY=VALUE"));
}
