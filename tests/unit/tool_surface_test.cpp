// The triangulations the tool shapes draw themselves with (tool::Shape::surface): vertices on
// the surface, every triangle facing out, closed solids enclosing their volume, and the plane's
// square where the window puts it.
#include <cmath>
#include <numbers>

#include "shape_checks.h"

using namespace stalk;
using tool::Vec2;
using tool::Vec3;

namespace {

/// The diagonal of the triangulation's vertices' box: the length scale of its tolerances.
double size_of(const tool::Triangulation& t) {
  Vec3 lower = t.vertices[0], upper = t.vertices[0];
  for (const auto& v : t.vertices) {
    lower = lower.cwiseMin(v);
    upper = upper.cwiseMax(v);
  }
  return (upper - lower).norm();
}

/// Every vertex of a triangle lies on the surface; each triangle's normal (by its winding)
/// agrees with the shape's outward normal just below the triangle's centroid. (A hair inside,
/// 1e-9 of the size, so that the nearest face is the triangle's own: exactly on a face, the
/// rounding of the centroid can put it a hair outside, where the normal is the direction of
/// that rounding.)
void check_on_surface_and_outward(const tool::Shape& s, const tool::Triangulation& t) {
  const double size = size_of(t);
  for (const auto& tri : t.triangles) {
    for (const auto i : tri) {
      REQUIRE(i < t.vertices.size());
      const auto c = s.closest(t.vertices[i]);
      INFO(s.kind() << " vertex " << t.vertices[i].transpose() << ": distance " << c.distance);
      CHECK(std::abs(c.distance) <= 1e-12 * size);
    }
    const Vec3 &a = t.vertices[tri[0]], &b = t.vertices[tri[1]], &c = t.vertices[tri[2]];
    const Vec3 n = (b - a).cross(c - a).normalized();
    const Vec3 centroid = (a + b + c) / 3;
    const auto below = s.closest(centroid - 1e-9 * size * n);
    INFO(s.kind() << " triangle at " << centroid.transpose() << ": normal " << n.transpose()
                  << ", shape's " << below.normal.transpose());
    CHECK(below.distance < 0);
    CHECK(n.dot(below.normal) > 0);
  }
}

/// Volume enclosed by a closed, outward-wound triangle surface: Σ a·(b × c)/6 (divergence
/// theorem). An inward-wound surface gives the negative, a surface with a hole another number.
double enclosed_volume(const tool::Triangulation& t) {
  double v = 0;
  for (const auto& tri : t.triangles)
    v += t.vertices[tri[0]].dot(t.vertices[tri[1]].cross(t.vertices[tri[2]])) / 6;
  return v;
}

}  // namespace

TEST_CASE("box surface: 12 outward triangles on its faces, enclosing 8 hx hy hz",
          "[tool][surface]") {
  const Vec3 half(0.5, 1, 2);
  const auto box = tool::make_box(half);
  const auto t = box->surface({});
  CHECK(t.triangles.size() == 12);
  CHECK(t.vertices.size() == 8);
  check_on_surface_and_outward(*box, t);
  STALK_CHECK_REL(enclosed_volume(t), 8 * half.prod(), 1e-14);
}

TEST_CASE("cylinder surface: a 48-gon on the circle with caps, outward", "[tool][surface]") {
  const double r = 0.3, h = 0.7;
  const auto cylinder = tool::make_cylinder(r, h);
  const auto t = cylinder->surface({});
  const int n = tool::kCircleSegments;
  CHECK(t.triangles.size() == static_cast<std::size_t>(4 * n - 4));
  check_on_surface_and_outward(*cylinder, t);
  // The inscribed polygon: n triangles of area ½ r² sin(2π/n), times the length 2h.
  const double polygon = 0.5 * n * r * r * std::sin(2 * std::numbers::pi / n);
  STALK_CHECK_REL(enclosed_volume(t), polygon * 2 * h, 1e-13);
}

TEST_CASE("prism and wedge surfaces: the profile extruded, outward", "[tool][surface]") {
  // A pentagon: area by the shoelace formula, 4n − 4 = 16 triangles.
  const std::vector<Vec2> profile{{0, 0}, {2, 0}, {3, 1}, {1, 3}, {-1, 1}};
  const auto prism = tool::make_prism(profile, 0.25);
  const auto t = prism->surface({});
  CHECK(t.triangles.size() == 16);
  check_on_surface_and_outward(*prism, t);
  double area = 0;
  for (std::size_t k = 0; k < profile.size(); ++k) {
    const Vec2 &p = profile[k], &q = profile[(k + 1) % profile.size()];
    area += 0.5 * (p.x() * q.y() - p.y() * q.x());
  }
  STALK_CHECK_REL(enclosed_volume(t), area * 0.5, 1e-14);

  // Wedge of thickness t, angle θ, height H: the rectangle t·H less the two bevel corners
  // ½ (t/2) b each, b = (t/2)/tan(θ/2).
  const double thickness = 0.015, theta = std::numbers::pi / 6, height = 0.05, h = 0.02;
  const auto wedge = tool::make_wedge(thickness, theta, height, h);
  const auto w = wedge->surface({});
  CHECK(w.triangles.size() == 16);
  check_on_surface_and_outward(*wedge, w);
  const double bevel = thickness / 2 / std::tan(theta / 2);
  STALK_CHECK_REL(enclosed_volume(w), (thickness * height - thickness / 2 * bevel) * 2 * h, 1e-13);
}

TEST_CASE("mesh surface: its own triangles, as closest() sees them", "[tool][surface]") {
  const auto box = test::quad_box({1, 2, 3});
  auto vertices = box.vertices;
  auto triangles = box.triangles();
  // A repeated vertex and a degenerate triangle: merged and dropped.
  vertices.push_back(vertices[0]);
  triangles.push_back({0, 8, 1});
  const auto mesh = tool::make_mesh(vertices, triangles);
  const auto t = mesh->surface({});
  CHECK(t.triangles.size() == 12);
  CHECK(t.vertices.size() == 8);
  check_on_surface_and_outward(*mesh, t);
  STALK_CHECK_REL(enclosed_volume(t), 48.0, 1e-14);
}

TEST_CASE("plane surface: a square in z = 0 under the window's centre, facing +z",
          "[tool][surface]") {
  const auto plane = tool::make_plane();
  const auto t = plane->surface({Vec3(0.3, -0.2, 5.0), 2.0});
  REQUIRE(t.triangles.size() == 2);
  REQUIRE(t.vertices.size() == 4);
  check_on_surface_and_outward(*plane, t);
  Vec3 mean = Vec3::Zero();
  for (const auto& v : t.vertices) {
    CHECK(v.z() == 0.0);
    CHECK(std::abs(std::abs(v.x() - 0.3) - 2.0) <= 1e-15);
    CHECK(std::abs(std::abs(v.y() + 0.2) - 2.0) <= 1e-15);
    mean += v / 4;
  }
  test::check_vec(mean, Vec3(0.3, -0.2, 0.0), 1e-15);
  double area = 0;
  for (const auto& tri : t.triangles)
    area += 0.5 * (t.vertices[tri[1]] - t.vertices[tri[0]])
                      .cross(t.vertices[tri[2]] - t.vertices[tri[0]])
                      .z();
  CHECK(std::abs(area - 16.0) <= 1e-14);
}
