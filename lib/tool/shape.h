// Geometry of a rigid tool in its own frame: the signed distance from a point to the tool's
// surface and the outward normal there. The step loop places the shape in the world with the
// tool's pose and turns the distance into a sphere's overlap, δn = r − distance.
//
// Shapes (each in its own frame; a tool's pose moves and turns that frame):
//   plane     the half-space z ≤ 0; surface z = 0, outward normal +z.
//   box       |x| ≤ hx, |y| ≤ hy, |z| ≤ hz.
//   cylinder  x² + y² ≤ R², |z| ≤ h (flat caps; axis z).
//   prism     a convex polygon in the xy plane (counter-clockwise vertices), extruded over
//             |z| ≤ h. A wedge blade is a prism whose profile ends in the blade's edge.
//   mesh      a triangle surface (STL, OFF, OBJ via CGAL) queried through an AABB tree; the
//             triangles' winding gives the outside (counter-clockwise seen from outside).
// Signed distance: > 0 outside the solid, < 0 inside (the depth below the nearest face).
#pragma once

#include <array>
#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "base/vec3.h"

namespace stalk::tool {

using base::Vec2;
using base::Vec3;

/// Closest surface point of a query point p.
struct SurfacePoint {
  double distance = 0.0;        ///< m, signed: > 0 outside, < 0 inside
  Vec3 normal = Vec3::UnitZ();  ///< unit outward normal at the closest point; for p outside,
                                ///< (p − closest point)/distance
};

/// Axis-aligned bounds in the shape's frame (a plane is unbounded: ±infinity).
struct Bounds {
  Vec3 lower = Vec3::Zero();
  Vec3 upper = Vec3::Zero();
};

class Shape {
 public:
  virtual ~Shape() = default;
  /// Signed distance and outward normal for a point p in the shape's frame. Must not allocate.
  virtual SurfacePoint closest(const Vec3& p) const = 0;
  virtual Bounds bounds() const = 0;
  virtual std::string_view kind() const = 0;
};

std::unique_ptr<Shape> make_plane();
std::unique_ptr<Shape> make_box(const Vec3& half_extents);
std::unique_ptr<Shape> make_cylinder(double radius, double half_length);
/// profile: convex, counter-clockwise, at least 3 vertices (std::invalid_argument otherwise).
std::unique_ptr<Shape> make_prism(std::vector<Vec2> profile, double half_length);
/// The paper's shear insert: a blade of thickness t (along x) and height H (along y), whose
/// lower end is a symmetric edge of included angle θ with its tip at the origin, extruded over
/// |z| ≤ h. Above the bevel the faces are x = ±t/2.
std::unique_ptr<Shape> make_wedge(double thickness, double edge_angle, double height,
                                  double half_length);
/// Triangle surface; vertices and index triples (std::invalid_argument for bad indices or
/// no triangles).
std::unique_ptr<Shape> make_mesh(std::vector<Vec3> vertices,
                                 std::vector<std::array<std::size_t, 3>> triangles);
/// A mesh read from an STL, OFF or OBJ file (std::runtime_error naming the file on failure).
std::unique_ptr<Shape> read_mesh(const std::string& path, double scale = 1.0);

}  // namespace stalk::tool
