// Analytic tool shapes (plane, box, cylinder, prism, wedge) against hand-computed distances and
// normals, their common properties, and closest() making no allocation.
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "allocation_counter.h"
#include "shape_checks.h"

using namespace stalk;
using test::allocation_count;
using test::check_closest;
using test::check_vec;
using tool::Vec2;
using tool::Vec3;

namespace {

const double kRoot2 = std::sqrt(2.0), kRoot3 = std::sqrt(3.0);

/// Properties every shape has at any point p: a unit normal, p − d n on the surface, and
/// |distance| not more than the distance to any surface point found by stepping from p.
void check_properties(const tool::Shape& s, const std::vector<Vec3>& points) {
  for (const auto& p : points) {
    const auto c = s.closest(p);
    INFO(s.kind() << " at " << p.transpose() << ": distance " << c.distance);
    CHECK(std::abs(c.normal.norm() - 1) <= 1e-14);
    const Vec3 foot = p - c.distance * c.normal;
    CHECK(std::abs(s.closest(foot).distance) <= 1e-12);
  }
}

}  // namespace

TEST_CASE("plane: height above z = 0, normal +z on both sides", "[tool]") {
  const auto s = tool::make_plane();
  CHECK(s->kind() == "plane");
  check_closest(*s, {3, -7, 0.25}, 0.25, Vec3::UnitZ());
  check_closest(*s, {-1e3, 2, -4}, -4, Vec3::UnitZ());
  CHECK(s->bounds().upper.z() == 0);
  CHECK(std::isinf(s->bounds().lower.z()));
}

TEST_CASE("box: faces, edges and corners outside, nearest face inside", "[tool]") {
  const auto s = tool::make_box({1, 2, 3});
  CHECK(s->kind() == "box");
  check_closest(*s, {1.5, 0.3, -0.2}, 0.5, Vec3::UnitX());          // face
  check_closest(*s, {0.2, -2.25, 1}, 0.25, -Vec3::UnitY());         // face
  check_closest(*s, {1.3, 2.4, 0}, 0.5, {0.6, 0.8, 0});             // edge: 3-4-5 triangle
  check_closest(*s, {0.9, -2.3, -3.4}, 0.5, {0, -0.6, -0.8});       // edge
  check_closest(*s, {-1.2, -2.2, 3.2}, 0.2 * kRoot3, {-1, -1, 1});  // corner
  check_closest(*s, {0.8, 0, 0}, -0.2, Vec3::UnitX());              // inside: nearest x face
  check_closest(*s, {0.1, -1.7, 0.5}, -0.3, -Vec3::UnitY());        // faces at 0.9, 0.3, 2.5
  check_closest(*s, {0, 0, -2.9}, -0.1, -Vec3::UnitZ());
  check_closest(*s, {1, 0.5, 0}, 0, Vec3::UnitX());  // on a face
  check_vec(s->bounds().upper, {1, 2, 3}, 0);
  CHECK_THROWS_AS(tool::make_box({1, 0, 1}), std::invalid_argument);
  CHECK_THROWS_WITH(tool::make_box({1, 1, -1}), "box: half extents must be positive and finite");
}

TEST_CASE("cylinder: side, caps, rim and inside", "[tool]") {
  const auto s = tool::make_cylinder(1, 2);
  CHECK(s->kind() == "cylinder");
  check_closest(*s, {0.9, 1.2, 0.5}, 0.5, {0.6, 0.8, 0});          // side: r = 1.5
  check_closest(*s, {0.3, 0.4, 2.7}, 0.7, Vec3::UnitZ());          // top cap
  check_closest(*s, {0, -0.9, -2.1}, 0.1, -Vec3::UnitZ());         // bottom cap
  check_closest(*s, {0.78, 1.04, -2.4}, 0.5, {0.36, 0.48, -0.8});  // rim: r − R = 0.3, 0.4
  check_closest(*s, {0.5, 0, 0.1}, -0.5, Vec3::UnitX());           // inside, side nearest
  check_closest(*s, {0, 0.2, 1.9}, -0.1, Vec3::UnitZ());           // inside, cap nearest
  check_closest(*s, {0, 0, 0}, -1, Vec3::UnitX());                 // on the axis: +x by rule
  check_vec(s->bounds().lower, {-1, -1, -2}, 0);
  CHECK_THROWS_WITH(tool::make_cylinder(0, 1), "cylinder: radius must be positive and finite");
  CHECK_THROWS_AS(tool::make_cylinder(1, -1), std::invalid_argument);
}

TEST_CASE("prism: a rectangular profile is the box", "[tool]") {
  const auto prism = tool::make_prism({{-1, -2}, {1, -2}, {1, 2}, {-1, 2}}, 3);
  const auto box = tool::make_box({1, 2, 3});
  for (const auto& p : test::random_points(2000, Vec3::Constant(-5), Vec3::Constant(5), 7)) {
    const auto a = prism->closest(p), b = box->closest(p);
    INFO("p = " << p.transpose());
    CHECK(std::abs(a.distance - b.distance) <= 1e-14);
    check_vec(a.normal, b.normal, 1e-14);
  }
  check_vec(prism->bounds().lower, {-1, -2, -3}, 0);
  CHECK(prism->kind() == "prism");
}

TEST_CASE("prism: a right triangle against hand values", "[tool]") {
  const auto s = tool::make_prism({{0, 0}, {2, 0}, {0, 2}}, 1);
  check_closest(*s, {1.5, 1.5, 0}, 1 / kRoot2, {1, 1, 0});        // beyond x + y = 2
  check_closest(*s, {3, -1, 0}, kRoot2, {1, -1, 0});              // vertex (2, 0)
  check_closest(*s, {3, -1, 2}, kRoot3, {1, -1, 1});              // vertex and cap: corner
  check_closest(*s, {0.5, -0.3, 1.4}, 0.5, {0, -0.6, 0.8});       // bottom edge and cap
  check_closest(*s, {0.5, 0.2, 0}, -0.2, -Vec3::UnitY());         // inside: lines at 0.2, 0.5, 0.92
  check_closest(*s, {0.5, 0.6, 0.9}, -0.1, Vec3::UnitZ());        // inside: cap nearest
  check_closest(*s, {0.7, 0.8, -0.2}, -0.5 / kRoot2, {1, 1, 0});  // inside: hypotenuse
}

TEST_CASE("prism: profiles that are not convex and counter-clockwise are refused", "[tool]") {
  using V = std::vector<Vec2>;
  CHECK_THROWS_WITH(tool::make_prism(V{{0, 0}, {1, 0}}, 1),
                    "prism profile: needs at least 3 vertices, got 2");
  CHECK_THROWS_WITH(tool::make_prism(V{{0, 0}, {0, 1}, {1, 0}}, 1),
                    Catch::Contains("counter-clockwise") && Catch::Contains("is clockwise"));
  // A dart: one reflex vertex.
  CHECK_THROWS_WITH(tool::make_prism(V{{0, 0}, {2, 1}, {0, 2}, {1, 1}}, 1),
                    Catch::Contains("turn at vertex 3 is clockwise"));
  CHECK_THROWS_WITH(tool::make_prism(V{{0, 0}, {1, 0}, {2, 0}, {1, 1}}, 1),
                    Catch::Contains("turn at vertex 1 is straight or repeated"));
  CHECK_THROWS_WITH(tool::make_prism(V{{0, 0}, {1, 0}, {1, 0}, {0, 1}}, 1),
                    Catch::Contains("straight or repeated"));
  // A pentagram turns left at every vertex but winds twice.
  V star;
  for (int k = 0; k < 5; ++k)
    star.emplace_back(std::cos(4 * std::numbers::pi * k / 5),
                      std::sin(4 * std::numbers::pi * k / 5));
  CHECK_THROWS_WITH(tool::make_prism(star, 1), Catch::Contains("winds 2 times"));
  CHECK_THROWS_WITH(tool::make_prism(V{{0, 0}, {1, 0}, {0, 1}}, 0),
                    "prism: half_length must be positive and finite");
  CHECK_THROWS_AS(tool::make_prism(V{{0, 0}, {1, 0}, {0, NAN}}, 1), std::invalid_argument);
}

TEST_CASE("wedge: tip, bevel and vertical faces against hand values", "[tool]") {
  // θ = 90°, t = 2: bevel faces x = ±y up to y = 1, faces x = ±1 up to y = H = 5.
  const auto s = tool::make_wedge(2, std::numbers::pi / 2, 5, 1);
  CHECK(s->kind() == "wedge");
  check_closest(*s, {0, -1, 0}, 1, -Vec3::UnitY(), 1e-15);                          // below the tip
  check_closest(*s, {0.5 + 0.3 / kRoot2, 0.5 - 0.3 / kRoot2, 0}, 0.3, {1, -1, 0});  // bevel
  check_closest(*s, {1.4, 0.7, 0}, std::hypot(0.4, 0.3), {0.4, -0.3, 0});           // bevel / side
  check_closest(*s, {-1.25, 3, 0.5}, 0.25, -Vec3::UnitX());                         // side face
  check_closest(*s, {0.2, 5.5, 0}, 0.5, Vec3::UnitY());                             // top
  check_closest(*s, {0.1, 0.5, 0}, -0.4 / kRoot2, {1, -1, 0});  // inside: bevel lines 0.28, 0.42
  check_closest(*s, {0.5, 3, 0.2}, -0.5, Vec3::UnitX());        // inside: side face
  check_vec(s->bounds().lower, {-1, 0, -1}, 0);
  check_vec(s->bounds().upper, {1, 5, 1}, 0);

  // A sharp insert: t = 1 mm, θ = 30°, bevel height (t/2)/tan 15° = 1.866 mm.
  const double t = 1e-3, theta = std::numbers::pi / 6, half = theta / 2;
  const double bevel = 0.5e-3 / std::tan(half);
  const auto blade = tool::make_wedge(t, theta, 10e-3, 5e-3);
  const Vec3 bevel_normal(std::cos(half), -std::sin(half), 0);
  check_closest(*blade, {0, -0.2e-3, 0}, 0.2e-3, -Vec3::UnitY(), 1e-15);  // below the tip
  check_closest(*blade, {0, 0.2e-3, 0}, -0.2e-3 * std::sin(half), bevel_normal, 1e-15);
  // Out from the middle of the right bevel along its normal.
  const Vec3 mid(0.25e-3, bevel / 2, 0);
  check_closest(*blade, mid + 0.1e-3 * bevel_normal, 0.1e-3, bevel_normal, 1e-15);
  check_closest(*blade, mid - 0.1e-3 * bevel_normal, -0.1e-3, bevel_normal, 1e-15);
  // Out from the top of the bevel, between the bevel's and the side's normals.
  const Vec3 corner(0.5e-3, bevel, 0), out(1, -0.1, 0);
  check_closest(*blade, corner + 0.1e-3 * out.normalized(), 0.1e-3, out, 1e-15);
}

TEST_CASE("wedge: bad angle, height or size is refused", "[tool]") {
  CHECK_THROWS_WITH(tool::make_wedge(1, 0, 5, 1), Catch::Contains("edge_angle must lie in (0, π)"));
  CHECK_THROWS_AS(tool::make_wedge(1, std::numbers::pi, 5, 1), std::invalid_argument);
  // θ = 90°, t = 2: the bevel reaches y = 1, so H = 1 is too low.
  CHECK_THROWS_WITH(tool::make_wedge(2, std::numbers::pi / 2, 1, 1),
                    Catch::Contains("height must exceed the bevel height"));
  CHECK_THROWS_AS(tool::make_wedge(0, 1, 5, 1), std::invalid_argument);
  CHECK_THROWS_AS(tool::make_wedge(1, 1, 5, 0), std::invalid_argument);
}

TEST_CASE("every shape: unit normals, and p - d n lies on the surface", "[tool]") {
  const auto points = test::random_points(3000, Vec3::Constant(-4), Vec3::Constant(6), 11);
  check_properties(*tool::make_plane(), points);
  check_properties(*tool::make_box({1, 2, 3}), points);
  check_properties(*tool::make_cylinder(1.5, 2), points);
  check_properties(*tool::make_prism({{0, -1}, {3, 0}, {2, 2}, {-1, 1.5}}, 1), points);
  check_properties(*tool::make_wedge(1, std::numbers::pi / 6, 4, 2), points);
  const auto box = test::quad_box({1, 2, 3});
  check_properties(*tool::make_mesh(box.vertices, box.triangles()), points);
}

TEST_CASE("closest() allocates nothing", "[tool]") {
  const auto box = test::quad_box({1, 2, 3});
  std::vector<std::unique_ptr<tool::Shape>> shapes;
  shapes.push_back(tool::make_plane());
  shapes.push_back(tool::make_box({1, 2, 3}));
  shapes.push_back(tool::make_cylinder(1, 2));
  shapes.push_back(tool::make_prism({{0, 0}, {2, 0}, {0, 2}}, 1));
  shapes.push_back(tool::make_wedge(1, 0.5, 4, 1));
  shapes.push_back(tool::make_mesh(box.vertices, box.triangles()));
  const auto points = test::random_points(500, Vec3::Constant(-5), Vec3::Constant(5), 3);
  double sum = 0;
  const long before = allocation_count();
  for (const auto& s : shapes)
    for (const auto& p : points)
      sum += s->closest(p).distance;
  const long after = allocation_count();
  CHECK(after == before);
  // The counter does count: one allocation that the optimiser cannot drop.
  static void* volatile sink = nullptr;
  const long before_probe = allocation_count();
  sink = ::operator new(64);
  const long after_probe = allocation_count();
  ::operator delete(sink);
  CHECK(after_probe == before_probe + 1);
  CHECK(std::isfinite(sum));
}
