// Bond forming and parameter assignment (DESIGN §4).
#include <cmath>
#include <map>
#include <set>

#include "support.h"

using namespace stalk;

namespace {

const char* kTwoLayer = R"(
name: two-layer
length: 12 mm
particle: {radius: 0.75 mm, contact_radius: 0.9 mm}
outline: {diameter: 10 mm}
layers:
  - {name: bast, material: tomato_bast, rings: 1}
  - {name: core, material: tomato_core, rings: 1}
nodes:
  - position: 6 mm
    length: 3 mm
    layers: [{name: bast, material: tomato_bast, rings: 1}, {name: node, material: tomato_node, rings: 2}]
    bonds: {normal_stiffness: 3e10 N/m^3, disk_scale: 0.5}
bonds:
  radius: 1.0611 mm
  normal_stiffness: 1.0367e10 N/m^3
  shear_stiffness: 7.5859e9 N/m^3
  critical_normal_stress: 24 MPa
  critical_shear_stress: 20 MPa
  families:
    - {name: interface, materials: [tomato_core, tomato_bast], critical_shear_stress: 5 MPa}
)";

const specimen::BondFamily& family_of(const specimen::Specimen& s, std::size_t bond) {
  return s.families[s.bonds.family[bond]];
}

}  // namespace

TEST_CASE("a bond exists exactly for pairs within the contact radii", "[bonds]") {
  const std::vector<config::Document> docs = {
      test::specimen_document("tomato_shear_80mm.yaml"),
      test::specimen_document("tomato_compress_radial_20mm.yaml"),
      test::test_document("elliptic_tapered.yaml")};  // ellipse, taper, cavity fill
  for (const auto& doc : docs) {
    INFO(doc.name());
    const auto s = test::build_document(doc);
    const auto& P = s.particles;
    std::set<std::pair<std::uint32_t, std::uint32_t>> expected, found;
    for (std::uint32_t i = 0; i < P.size(); ++i)
      for (std::uint32_t j = i + 1; j < P.size(); ++j)
        if ((P.position[i] - P.position[j]).norm() <
            (P.contact_radius[i] + P.contact_radius[j]) * (1 - specimen::kBondTolerance))
          expected.insert({i, j});
    for (std::size_t k = 0; k < s.bonds.size(); ++k) {
      CHECK(s.bonds.i[k] < s.bonds.j[k]);
      if (k > 0)
        CHECK(std::make_pair(s.bonds.i[k - 1], s.bonds.j[k - 1]) <
              std::make_pair(s.bonds.i[k], s.bonds.j[k]));
      found.insert({s.bonds.i[k], s.bonds.j[k]});
      CHECK(s.bonds.status[k] == store::BondStatus::intact);
    }
    CHECK(found.size() == s.bonds.size());
    CHECK(found == expected);
  }
}

TEST_CASE("families, radii and strengths follow the YAML", "[bonds]") {
  const auto s = test::build_document(test::inline_document(kTwoLayer));
  const auto& P = s.particles;
  const auto& B = s.bonds;
  const int bast = s.spec.material_index("tomato_bast");
  const int core = s.spec.material_index("tomato_core");
  int n_interface = 0, n_node = 0;
  for (std::size_t k = 0; k < B.size(); ++k) {
    const auto& f = family_of(s, k);
    const int mi = P.material[B.i[k]], mj = P.material[B.j[k]];
    CHECK(f.materials[0] == std::min(mi, mj));
    CHECK(f.materials[1] == std::max(mi, mj));
    const int ni = s.station_node[P.station[B.i[k]]], nj = s.station_node[P.station[B.j[k]]];
    const bool in_node = ni >= 0 && ni == nj;
    CHECK(f.node == (in_node ? 0 : -1));
    if (in_node) {
      ++n_node;
      CHECK(B.normal_stiffness[k] == 3e10);
      CHECK(B.radius[k] == 0.5 * 0.75e-3);  // disk scale times the smaller radius
      CHECK(f.name.find("@node1") != std::string::npos);
    } else {
      CHECK(B.normal_stiffness[k] == 1.0367e10);
      CHECK(B.radius[k] == 1.0611e-3);
    }
    CHECK(B.shear_stiffness[k] == 7.5859e9);
    CHECK(B.critical_normal_stress[k] == 24e6);
    const bool is_interface = (mi == bast && mj == core) || (mi == core && mj == bast);
    n_interface += is_interface && !in_node;
    CHECK(B.critical_shear_stress[k] == (is_interface ? 5e6 : 20e6));
    if (is_interface && !in_node) CHECK(f.name == "interface");
  }
  CHECK(n_interface > 0);
  CHECK(n_node > 0);
}

TEST_CASE("scatter is reproducible from the seed and has the stated distribution", "[bonds]") {
  const auto build = [](const std::string& seed) {
    return test::build_document(test::specimen_document(
        "tomato_shear_80mm.yaml",
        {"bonds.scatter.stiffness_range=0.2", "bonds.scatter.strength_weibull_modulus=5",
         "bonds.scatter.seed=" + seed}));
  };
  const auto a = build("7"), b = build("7"), c = build("8");
  REQUIRE(a.bonds.size() == c.bonds.size());
  CHECK(a.bonds.normal_stiffness == b.bonds.normal_stiffness);
  CHECK(a.bonds.critical_shear_stress == b.bonds.critical_shear_stress);
  CHECK(a.bonds.normal_stiffness != c.bonds.normal_stiffness);
  CHECK(a.bonds.critical_normal_stress != c.bonds.critical_normal_stress);

  const std::size_t n = a.bonds.size();
  double sum_f = 0, sum_w = 0, sum_w2 = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double f = a.bonds.normal_stiffness[k] / 1.0367e10;
    CHECK(f >= 0.8);
    CHECK(f <= 1.2);
    STALK_CHECK_REL(a.bonds.shear_stiffness[k] / 7.5859e9, f, 1e-12);  // one factor per bond
    const double w = a.bonds.critical_normal_stress[k] / 24e6;
    STALK_CHECK_REL(a.bonds.critical_shear_stress[k] / 20e6, w, 1e-12);
    sum_f += f, sum_w += w, sum_w2 += w * w;
  }
  const double mean_f = sum_f / n, mean_w = sum_w / n;
  const double sd_w = std::sqrt(sum_w2 / n - mean_w * mean_w);
  // U(0.8, 1.2): mean 1, SD of the mean 0.2/√3/√n.
  CHECK(std::abs(mean_f - 1) < 4 * 0.2 / std::sqrt(3.0 * n));
  // Weibull(m = 5) scaled to mean 1: CV = √(Γ(1 + 2/m) / Γ(1 + 1/m)² − 1) = 0.2291.
  const double cv = std::sqrt(std::tgamma(1.4) / std::pow(std::tgamma(1.2), 2) - 1);
  CHECK(std::abs(mean_w - 1) < 4 * cv / std::sqrt(static_cast<double>(n)));
  STALK_CHECK_REL(sd_w, cv, 0.08);
}

TEST_CASE("anisotropy scales each bond by its direction to the axis", "[bonds]") {
  // Ratio ρ: a bond with axial cosine c takes ρ^(c² − 1/3); along z ρ^(2/3), across ρ^(−1/3).
  const auto iso = test::build_document(test::specimen_document("tomato_shear_80mm.yaml"));
  const auto a = test::build_document(test::specimen_document(
      "tomato_shear_80mm.yaml",
      {"bonds.anisotropy.stiffness_ratio=4", "bonds.anisotropy.strength_ratio=0.5"}));
  REQUIRE(a.bonds.size() == iso.bonds.size());
  int along = 0, across = 0;
  for (std::size_t k = 0; k < a.bonds.size(); ++k) {
    const base::Vec3 d = a.particles.position[a.bonds.j[k]] - a.particles.position[a.bonds.i[k]];
    const double c = d.z() / d.norm();
    const double w = c * c - 1.0 / 3.0;
    STALK_CHECK_REL(a.bonds.normal_stiffness[k], iso.bonds.normal_stiffness[k] * std::pow(4.0, w),
                    1e-12);
    STALK_CHECK_REL(a.bonds.shear_stiffness[k], iso.bonds.shear_stiffness[k] * std::pow(4.0, w),
                    1e-12);
    STALK_CHECK_REL(a.bonds.critical_normal_stress[k],
                    iso.bonds.critical_normal_stress[k] * std::pow(0.5, w), 1e-12);
    STALK_CHECK_REL(a.bonds.critical_shear_stress[k],
                    iso.bonds.critical_shear_stress[k] * std::pow(0.5, w), 1e-12);
    if (std::abs(c) > 1 - 1e-9) {  // along z: 4^(2/3)
      ++along;
      STALK_CHECK_REL(a.bonds.normal_stiffness[k] / iso.bonds.normal_stiffness[k], std::cbrt(16.0),
                      1e-12);
    }
    if (std::abs(c) < 1e-9) {  // in the section: 4^(−1/3)
      ++across;
      STALK_CHECK_REL(a.bonds.normal_stiffness[k] / iso.bonds.normal_stiffness[k],
                      1 / std::cbrt(4.0), 1e-12);
    }
  }
  CHECK(along > 100);  // the tube holds both kinds
  CHECK(across > 100);
}

TEST_CASE("moisture scales every bond by the log-linear law", "[bonds]") {
  // 3 percentage points wetter than the reference, k_E = 0.05, k_σ = 0.1: Sn, St × e^(−0.15),
  // σc, τc × e^(−0.3), in families and nodes alike.
  const auto dry = test::build_document(test::inline_document(kTwoLayer));
  const auto wet =
      test::build_document(test::inline_document(
          std::string(kTwoLayer) + "moisture: {content: 0.86, reference: 0.83, "
                                   "stiffness_sensitivity: 0.05, strength_sensitivity: 0.1}\n"));
  REQUIRE(wet.bonds.size() == dry.bonds.size());
  for (std::size_t k = 0; k < wet.bonds.size(); ++k) {
    STALK_CHECK_REL(wet.bonds.normal_stiffness[k], dry.bonds.normal_stiffness[k] * std::exp(-0.15),
                    1e-9);
    STALK_CHECK_REL(wet.bonds.shear_stiffness[k], dry.bonds.shear_stiffness[k] * std::exp(-0.15),
                    1e-9);
    STALK_CHECK_REL(wet.bonds.critical_normal_stress[k],
                    dry.bonds.critical_normal_stress[k] * std::exp(-0.3), 1e-9);
    STALK_CHECK_REL(wet.bonds.critical_shear_stress[k],
                    dry.bonds.critical_shear_stress[k] * std::exp(-0.3), 1e-9);
  }
  // At its reference (the default) the specimen keeps its values bit for bit.
  const auto same = test::build_document(test::inline_document(
      std::string(kTwoLayer) + "moisture: {content: 0.86, stiffness_sensitivity: 0.05}\n"));
  CHECK(same.bonds.normal_stiffness == dry.bonds.normal_stiffness);
  CHECK(same.bonds.critical_shear_stress == dry.bonds.critical_shear_stress);
}

TEST_CASE("node overrides beat family values, which nodes inherit", "[bonds]") {
  // The node holds bast, core and node rings, so the bast-core interface forms inside it too.
  const auto s = test::build_document(test::inline_document(R"(
name: precedence
length: 12 mm
particle: {radius: 0.75 mm, contact_radius: 0.9 mm}
outline: {diameter: 10 mm}
layers: [{name: bast, material: tomato_bast}, {name: core, material: tomato_core}]
nodes:
  - position: 9 mm
    length: 3 mm
    layers: [{name: bast, material: tomato_bast}, {name: core, material: tomato_core}, {name: node, material: tomato_node}]
    bonds: {normal_stiffness: 3e10}
  - position: 3 mm
    length: 3 mm
    layers: [{name: bast, material: tomato_bast}, {name: core, material: tomato_core}]
    bonds: {critical_normal_stress: 30 MPa}
bonds:
  radius: 1 mm
  normal_stiffness: 1e10
  shear_stiffness: 7e9
  critical_normal_stress: 24 MPa
  critical_shear_stress: 20 MPa
  families:
    - {name: interface, materials: [tomato_bast, tomato_core], normal_stiffness: 2e10, critical_shear_stress: 5 MPa}
)"));
  std::map<std::string, const specimen::BondFamily*> by_name;
  for (const auto& f : s.families)
    by_name[f.name] = &f;
  // Node families are named by the node's place in the file, not by position along z.
  REQUIRE(by_name.count("interface@node1") == 1);
  REQUIRE(by_name.count("interface@node2") == 1);
  REQUIRE(by_name.count("interface") == 1);
  const auto& in_first = *by_name["interface@node1"];   // the node at 9 mm
  const auto& in_second = *by_name["interface@node2"];  // the node at 3 mm
  CHECK(in_first.normal_stiffness == 3e10);             // the node beats the family
  CHECK(in_first.critical_shear_stress == 5e6);         // inherited from the family
  CHECK(in_first.critical_normal_stress == 24e6);       // inherited from the defaults
  CHECK(in_second.normal_stiffness == 2e10);            // the family, untouched by this node
  CHECK(in_second.critical_normal_stress == 30e6);
  CHECK(by_name["interface"]->normal_stiffness == 2e10);
  for (std::size_t k = 0; k < s.bonds.size(); ++k) {
    const auto& f = s.families[s.bonds.family[k]];
    if (f.node < 0) continue;
    const double z = s.particles.position[s.bonds.i[k]].z();
    CHECK(std::abs(z - s.spec.nodes[f.node].position) <= s.spec.nodes[f.node].length / 2 + 1e-12);
    CHECK(f.name.find("@node" + std::to_string(s.spec.nodes[f.node].index + 1)) !=
          std::string::npos);
  }
}
