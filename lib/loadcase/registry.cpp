#include "loadcase/registry.h"

#include <cmath>
#include <numbers>

#include "loadcase/fixtures.h"

namespace stalk::loadcase {
namespace {

/// Nominal hollow-circle area π(d1² − (d1 − 2ω)²)/4 of the specimen (section_properties.h).
double nominal_area(const Geometry& g) {
  const double inner = g.outer_diameter - 2.0 * g.wall;
  return 0.25 * std::numbers::pi * (g.outer_diameter * g.outer_diameter - inner * inner);
}

nlohmann::json derive_shear(const LoadCase& lc, const Curve&, const Derived& d) {
  ShearSetup setup;
  setup.stem_diameter = lc.geometry.outer_diameter;
  setup.area = nominal_area(lc.geometry);
  setup.n_planes = 1;  // the insert's edge cuts the stem in one plane
  nlohmann::json j = to_json(d);
  j["shear"] = to_json(shear_results(d, setup));
  return j;
}

nlohmann::json derive_bend(const LoadCase& lc, const Curve&, const Derived& d) {
  BendSetup setup;
  setup.span = lc.fixture.span;
  setup.outer_diameter = lc.geometry.outer_diameter;
  setup.wall = std::min(lc.geometry.wall, 0.5 * lc.geometry.outer_diameter);
  setup.poisson_ratio = lc.poisson_ratio;
  nlohmann::json j = to_json(d);
  j["bend"] = to_json(bend_results(d, setup));
  return j;
}

nlohmann::json axial(const LoadCase& lc, const Derived& d, double gauge_length) {
  AxialSetup setup;
  setup.gauge_length = gauge_length;
  setup.area = nominal_area(lc.geometry);
  nlohmann::json j = to_json(d);
  j[lc.kind->name] = to_json(axial_results(d, setup));
  return j;
}

nlohmann::json derive_tension(const LoadCase& lc, const Curve&, const Derived& d) {
  return axial(lc, d, lc.geometry.length() - 2.0 * lc.fixture.grip_length);  // between grips
}

nlohmann::json derive_compress(const LoadCase& lc, const Curve&, const Derived& d) {
  if (lc.fixture.type == "platens") return axial(lc, d, lc.geometry.length());
  nlohmann::json j = to_json(d);  // across the stem: force and stiffness only
  j["compress"] = {{"diametral_strain_at_peak", d.peak_displacement / lc.geometry.outer_diameter}};
  return j;
}

nlohmann::json shear_fixture(const Fixture& f) {
  nlohmann::json j = {{"insert_thickness", f.insert_thickness},
                      {"edge_angle", f.edge_angle},
                      {"insert_height", f.insert_height}};
  if (f.type == "slotted") j["slot_width"] = f.slot_width, j["hold_down"] = f.hold_down;
  return j;
}

nlohmann::json bend_fixture(const Fixture& f) {
  return {{"span", f.span},
          {"support_radius", f.support_radius},
          {"indenter_radius", f.indenter_radius}};
}

nlohmann::json tension_fixture(const Fixture& f) {
  return {{"grip_length", f.grip_length}};
}

nlohmann::json compress_fixture(const Fixture&) {
  return nlohmann::json::object();
}

}  // namespace

const std::vector<TestKind>& registry() {
  static const std::vector<TestKind> kTests = {
      {"shear",
       "the paper's shear test: an insert with a 30° edge cuts the stem on a slotted support",
       {"slotted", "anvil"},
       "loadcases/shear.yaml",
       true,
       25e-3 / 60.0,
       "Gao et al. 2024: 25 mm/min",
       place_shear,
       derive_shear,
       shear_fixture},
      {"bend",
       "three-point bending on two cylindrical supports with a central indenter",
       {"three_point"},
       "loadcases/bend.yaml",
       false,
       1e-3 / 60.0,
       "Gao et al. 2024: 1 mm/min",
       place_bend,
       derive_bend,
       bend_fixture},
      {"tension",
       "both end zones gripped, one pulled along the stem",
       {"grips"},
       "loadcases/tension.yaml",
       false,
       0.0,
       "",
       place_tension,
       derive_tension,
       tension_fixture},
      {"compress",
       "axial (between platens) or radial (between flat plates) compression",
       {"platens", "plates"},
       "loadcases/compress.yaml",
       false,
       0.0,
       "",
       place_compress,
       derive_compress,
       compress_fixture},
  };
  return kTests;
}

const TestKind* find_test(const std::string& name) {
  for (const auto& t : registry())
    if (t.name == name) return &t;
  return nullptr;
}

}  // namespace stalk::loadcase
