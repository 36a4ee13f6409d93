// The fixtures of the four tests, placed from the specimen's extent (DESIGN §8). Axis z runs
// along the specimen; the tests across it load along −y.
#include <algorithm>
#include <numbers>

#include <fmt/format.h>

#include "loadcase/fixtures.h"

namespace stalk::loadcase {
namespace {

using base::Vec3;

constexpr double kMargin = 5e-3;  ///< m, supports reach this far past the specimen's ends

scene::ToolSpec tool(const LoadCase& lc, std::string name, std::string shape, const Vec3& at) {
  scene::ToolSpec t;
  t.name = std::move(name), t.shape = std::move(shape), t.material = lc.fixture.material;
  t.position = at;
  return t;
}

/// Turns a tool whose own axis z (cylinder axis, wedge length) should lie along world x.
void axis_along_x(scene::ToolSpec& t) {
  t.rotation_axis = Vec3::UnitY(), t.rotation_angle = 0.5 * std::numbers::pi;
}

/// The moving tool from the fixture's mesh file, if one is given: placed unturned with its
/// origin at `contact` (the built-in tool's contact point).
bool mesh_tool(const LoadCase& lc, scene::ToolSpec& t, const Vec3& contact) {
  if (lc.fixture.mesh.empty()) return false;
  t.shape = "mesh", t.file = lc.fixture.mesh, t.scale = lc.fixture.mesh_scale;
  t.position = contact, t.rotation_angle = 0.0, t.rotation_axis = Vec3::UnitZ();
  return true;
}

void require_within(const LoadCase& lc, std::string_view key, double lo, double hi,
                    const std::string& what) {
  const Geometry& g = lc.geometry;
  if (lo < g.lower.z() || hi > g.upper.z())
    lc.fail(key, fmt::format("expected {} on the specimen (z {:.4g} to {:.4g} mm), found z "
                             "{:.4g} to {:.4g} mm",
                             what, 1e3 * g.lower.z(), 1e3 * g.upper.z(), 1e3 * lo, 1e3 * hi));
}

}  // namespace

void place_shear(LoadCase& lc) {
  const Geometry& g = lc.geometry;
  const Fixture& f = lc.fixture;
  const double z = lc.position, width = g.upper.x() - g.lower.x();
  const double xc = 0.5 * (g.lower.x() + g.upper.x());
  require_within(lc, "position", z - 0.5 * f.insert_thickness, z + 0.5 * f.insert_thickness,
                 "the insert");
  const double bevel = 0.5 * f.insert_thickness / std::tan(0.5 * f.edge_angle);
  if (f.insert_height <= bevel)
    lc.fail("fixture.insert_height",
            fmt::format("expected more than the bevel height {:.4g} mm", 1e3 * bevel));

  scene::ToolSpec insert = tool(lc, "insert", "wedge", {xc, g.upper.y() + lc.gap, z});
  if (!mesh_tool(lc, insert, insert.position)) {
    insert.thickness = f.insert_thickness, insert.edge_angle = f.edge_angle;
    insert.height = f.insert_height, insert.length = 2.0 * width;
    axis_along_x(insert);
  }
  insert.velocity = {0, -lc.speed, 0};
  lc.scene.tools.push_back(insert);

  const double hy = 2.5e-3, hx = width;
  const auto support = [&](std::string name, double z0, double z1) {
    scene::ToolSpec t = tool(lc, std::move(name), "box", {xc, g.lower.y() - hy, 0.5 * (z0 + z1)});
    t.half_extents = {hx, hy, 0.5 * (z1 - z0)};
    lc.scene.tools.push_back(t);
  };
  const double z_lo = g.lower.z() - kMargin, z_hi = g.upper.z() + kMargin;
  if (f.type == "slotted") {
    require_within(lc, "fixture.slot_width", z - 0.5 * f.slot_width, z + 0.5 * f.slot_width,
                   "the slot");
    if (f.slot_width <= f.insert_thickness)
      lc.fail("fixture.slot_width", fmt::format("expected a slot wider than the insert ({:.4g} mm)",
                                                1e3 * f.insert_thickness));
    support("support_left", z_lo, z - 0.5 * f.slot_width);
    support("support_right", z + 0.5 * f.slot_width, z_hi);
    if (f.hold_down) {
      // Clamps resting on the specimen either side of the slot: its ends cannot lift.
      const auto clamp = [&](std::string name, double z0, double z1) {
        scene::ToolSpec t =
            tool(lc, std::move(name), "box", {xc, g.upper.y() + hy, 0.5 * (z0 + z1)});
        t.half_extents = {hx, hy, 0.5 * (z1 - z0)};
        lc.scene.tools.push_back(t);
      };
      clamp("clamp_left", z_lo, z - 0.5 * f.slot_width);
      clamp("clamp_right", z + 0.5 * f.slot_width, z_hi);
    }
  } else {
    support("anvil", z_lo, z_hi);
  }
  lc.loading = {Loading::Body::tool, 0, {0, -1, 0}};
  if (lc.stop.displacement <= 0) lc.stop.displacement = g.outer_diameter;
}

void place_bend(LoadCase& lc) {
  const Geometry& g = lc.geometry;
  Fixture& f = lc.fixture;
  const double z = lc.position, width = g.upper.x() - g.lower.x();
  const double xc = 0.5 * (g.lower.x() + g.upper.x());
  if (f.span <= 0) f.span = g.length() - 4.0 * f.support_radius - 10e-3;
  if (f.span <= 0)
    lc.fail("fixture.span",
            fmt::format("expected a span: the default (length − 4 support radii − 10 mm) is "
                        "{:.4g} mm for this specimen",
                        1e3 * f.span));
  require_within(lc, "fixture.span", z - 0.5 * f.span, z + 0.5 * f.span, "both supports");

  scene::ToolSpec indenter =
      tool(lc, "indenter", "cylinder", {xc, g.upper.y() + lc.gap + f.indenter_radius, z});
  if (!mesh_tool(lc, indenter, {xc, g.upper.y() + lc.gap, z})) {
    indenter.radius = f.indenter_radius, indenter.length = 2.0 * width;
    axis_along_x(indenter);
  }
  indenter.velocity = {0, -lc.speed, 0};
  lc.scene.tools.push_back(indenter);
  for (const double side : {-1.0, 1.0}) {
    scene::ToolSpec s = tool(lc, side < 0 ? "support_left" : "support_right", "cylinder",
                             {xc, g.lower.y() - f.support_radius, z + side * 0.5 * f.span});
    s.radius = f.support_radius, s.length = 2.0 * width;
    axis_along_x(s);
    lc.scene.tools.push_back(s);
  }
  lc.loading = {Loading::Body::tool, 0, {0, -1, 0}};
  if (lc.stop.displacement <= 0) lc.stop.displacement = 0.1 * f.span;
}

void place_tension(LoadCase& lc) {
  const Geometry& g = lc.geometry;
  const double grip = lc.fixture.grip_length;
  if (2.0 * grip >= g.length())
    lc.fail("fixture.grip_length",
            fmt::format("expected two grips shorter than the specimen ({:.4g} mm), found "
                        "2 × {:.4g} mm",
                        1e3 * g.length(), 1e3 * grip));
  scene::GripSpec fixed, pulled;
  fixed.name = "grip_fixed", pulled.name = "grip_pulled";
  const auto& p = lc.scene.particles;
  for (std::uint32_t k = 0; k < p.size(); ++k) {
    if (p.position[k].z() < g.lower.z() + grip) fixed.particles.push_back(k);
    if (p.position[k].z() > g.upper.z() - grip) pulled.particles.push_back(k);
  }
  if (fixed.particles.empty() || pulled.particles.empty())
    lc.fail("fixture.grip_length", "expected each grip to hold particles");
  pulled.velocity = {0, 0, lc.speed};
  lc.scene.grips = {fixed, pulled};
  lc.loading = {Loading::Body::grip, 1, {0, 0, 1}};
  if (lc.stop.displacement <= 0) lc.stop.displacement = 0.05 * g.length();
}

void place_compress(LoadCase& lc) {
  const Geometry& g = lc.geometry;
  const double xc = 0.5 * (g.lower.x() + g.upper.x()), yc = 0.5 * (g.lower.y() + g.upper.y());
  const double zc = 0.5 * (g.lower.z() + g.upper.z());
  const bool axial = lc.fixture.type == "platens";
  scene::ToolSpec top, bottom;
  if (axial) {
    top = tool(lc, "platen_top", "plane", {xc, yc, g.upper.z() + lc.gap});
    top.rotation_axis = Vec3::UnitX(), top.rotation_angle = std::numbers::pi;
    top.velocity = {0, 0, -lc.speed};
    bottom = tool(lc, "platen_bottom", "plane", {xc, yc, g.lower.z()});
  } else {
    top = tool(lc, "plate_top", "plane", {xc, g.upper.y() + lc.gap, zc});
    top.rotation_axis = Vec3::UnitX(), top.rotation_angle = 0.5 * std::numbers::pi;
    top.velocity = {0, -lc.speed, 0};
    bottom = tool(lc, "plate_bottom", "plane", {xc, g.lower.y(), zc});
    bottom.rotation_axis = Vec3::UnitX(), bottom.rotation_angle = -0.5 * std::numbers::pi;
  }
  const Vec3 velocity = top.velocity;
  mesh_tool(lc, top, top.position);
  top.velocity = velocity;
  lc.scene.tools = {top, bottom};
  lc.loading = {Loading::Body::tool, 0, velocity.normalized()};
  if (lc.stop.displacement <= 0)
    lc.stop.displacement = axial ? 0.3 * g.length() : 0.5 * g.outer_diameter;
}

}  // namespace stalk::loadcase
