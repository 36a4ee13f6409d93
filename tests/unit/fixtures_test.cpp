// The fixtures of the four load tests stand where docs/theory.md §20 puts them, measured from
// the specimen's extent, and the test force has the sign it documents.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

#include "config/document.h"
#include "loadcase/driver.h"
#include "loadcase/registry.h"

namespace {

using namespace stalk;
using loadcase::LoadCase;

LoadCase built_in(const std::string& name, const std::vector<std::string>& overrides = {}) {
  config::Document doc = config::Document::load_file(std::filesystem::path(STALK_SOURCE_DIR) /
                                                     "loadcases" / (name + ".yaml"));
  for (const auto& o : overrides)
    doc.apply_override(o);
  return loadcase::read_load_case(doc, material::Library(std::vector<std::filesystem::path>{}));
}

const scene::ToolSpec& tool(const LoadCase& lc, const std::string& name) {
  for (const auto& t : lc.scene.tools)
    if (t.name == name) return t;
  FAIL("no tool " << name);
  throw std::logic_error("unreachable");
}

constexpr double kTol = 1e-12;

TEST_CASE("shear: the insert's edge a gap above the stalk, the slot centred under it",
          "[load][fixtures]") {
  const LoadCase lc = built_in("shear", {"fixture.hold_down=true"});
  const auto& g = lc.geometry;
  const double zl = 0.5 * (g.lower.z() + g.upper.z());
  const auto& insert = tool(lc, "insert");
  CHECK(insert.shape == "wedge");
  CHECK(insert.position.y() == Approx(g.upper.y() + lc.gap).margin(kTol));
  CHECK(insert.position.z() == Approx(zl).margin(kTol));
  CHECK(insert.velocity.y() == Approx(-lc.speed));
  const double w = lc.fixture.slot_width;
  CHECK(w == Approx(lc.fixture.insert_thickness + 1e-3));
  const auto& left = tool(lc, "support_left");
  const auto& right = tool(lc, "support_right");
  // Tops at the spheres' lowest surface; inner faces at the slot's edges.
  CHECK(left.position.y() + left.half_extents.y() == Approx(g.lower.y()).margin(kTol));
  CHECK(right.position.y() + right.half_extents.y() == Approx(g.lower.y()).margin(kTol));
  CHECK(left.position.z() + left.half_extents.z() == Approx(zl - 0.5 * w).margin(kTol));
  CHECK(right.position.z() - right.half_extents.z() == Approx(zl + 0.5 * w).margin(kTol));
  // Clamps rest on the top surface over the same lengths.
  const auto& clamp = tool(lc, "clamp_left");
  CHECK(clamp.position.y() - clamp.half_extents.y() == Approx(g.upper.y()).margin(kTol));
  CHECK(clamp.position.z() == Approx(left.position.z()).margin(kTol));
  CHECK(lc.loading.body == loadcase::Loading::Body::tool);
  CHECK(lc.scene.settings.gravity.isApprox(base::Vec3(0, -9.81, 0)));
}

TEST_CASE("bend: supports L1 apart under the stalk, the indenter a gap above it",
          "[load][fixtures]") {
  const LoadCase lc = built_in("bend");
  const auto& g = lc.geometry;
  const double zl = 0.5 * (g.lower.z() + g.upper.z()), rs = lc.fixture.support_radius;
  CHECK(lc.fixture.span == Approx(0.1));
  CHECK(tool(lc, "support_left").position.z() == Approx(zl - 0.05).margin(kTol));
  CHECK(tool(lc, "support_right").position.z() == Approx(zl + 0.05).margin(kTol));
  CHECK(tool(lc, "support_left").position.y() == Approx(g.lower.y() - rs).margin(kTol));
  const auto& indenter = tool(lc, "indenter");
  CHECK(indenter.position.y() ==
        Approx(g.upper.y() + lc.gap + lc.fixture.indenter_radius).margin(kTol));
  CHECK(indenter.radius == Approx(lc.fixture.indenter_radius));
}

TEST_CASE("tension: each grip holds the particles within its length of an end",
          "[load][fixtures]") {
  const LoadCase lc = built_in("tension");
  const auto& p = lc.scene.particles;
  const double lo = lc.geometry.lower.z() + lc.fixture.grip_length;
  const double hi = lc.geometry.upper.z() - lc.fixture.grip_length;
  std::size_t below = 0, above = 0;
  for (std::size_t k = 0; k < p.size(); ++k)
    below += p.position[k].z() < lo ? 1 : 0, above += p.position[k].z() > hi ? 1 : 0;
  REQUIRE(lc.scene.grips.size() == 2);
  CHECK(lc.scene.grips[0].particles.size() == below);
  CHECK(lc.scene.grips[1].particles.size() == above);
  CHECK(lc.scene.grips[1].velocity.z() == Approx(lc.speed));
  CHECK(lc.loading.body == loadcase::Loading::Body::grip);
  CHECK(lc.scene.settings.gravity.isApprox(base::Vec3(0, 0, -9.81)));
}

TEST_CASE("compress: platens across the ends, plates along the stalk", "[load][fixtures]") {
  const LoadCase axial = built_in("compress");
  CHECK(tool(axial, "platen_bottom").position.z() == Approx(axial.geometry.lower.z()));
  CHECK(tool(axial, "platen_top").position.z() ==
        Approx(axial.geometry.upper.z() + axial.gap).margin(kTol));
  CHECK(axial.loading.direction.isApprox(base::Vec3(0, 0, -1)));
  CHECK(axial.scene.settings.gravity.isApprox(base::Vec3(0, 0, -9.81)));
  const LoadCase radial = built_in("compress_radial");
  CHECK(tool(radial, "plate_bottom").position.y() == Approx(radial.geometry.lower.y()));
  CHECK(tool(radial, "plate_top").position.y() ==
        Approx(radial.geometry.upper.y() + radial.gap).margin(kTol));
  CHECK(radial.loading.direction.isApprox(base::Vec3(0, -1, 0)));
}

TEST_CASE("the test force is −L·d: positive when the specimen resists the tool",
          "[load][fixtures]") {
  const LoadCase lc = built_in("compress");
  sim::Simulation sim = scene::make_simulation(lc.scene);
  // The specimen pushes the descending top platen up (+z) with 5 N.
  sim.tools()[static_cast<std::size_t>(lc.loading.index)].sensor().force = {0.1, -0.2, 5.0};
  base::Vec3 components;
  CHECK(loadcase::loading_force(sim, lc.loading, &components) == Approx(5.0));
  CHECK(components.isApprox(base::Vec3(0.1, -0.2, 5.0)));
}

}  // namespace
