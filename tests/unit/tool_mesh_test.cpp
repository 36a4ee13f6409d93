// Triangle-mesh tool shape against the analytic shapes it can represent exactly (box, plane,
// wedge, a union of boxes), the sign near edges and corners, and reading STL, OFF and OBJ.
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <numbers>
#include <stdexcept>

#include <Eigen/Geometry>

#include "shape_checks.h"

using namespace stalk;
using tool::Vec3;

namespace {

using Triangles = std::vector<std::array<std::size_t, 3>>;

/// Whether the exact distance is smooth at p with gradient n (central differences, step 1e-6):
/// false within about 1e-6 of a point with two nearest faces, where either normal is right.
bool is_smooth_at(const tool::Shape& exact, const Vec3& p, const Vec3& n) {
  constexpr double h = 1e-6;
  Vec3 gradient;
  for (int k = 0; k < 3; ++k) {
    const Vec3 step = h * Vec3::Unit(k);
    gradient[k] = (exact.closest(p + step).distance - exact.closest(p - step).distance) / (2 * h);
  }
  return (gradient - n).norm() < 1e-6;
}

/// The two shapes agree in distance within tol and, away from ties, in normal.
void check_same(const tool::Shape& mesh, const tool::Shape& exact, const std::vector<Vec3>& ps,
                double tol, double normal_tol = 1e-10) {
  for (const auto& p : ps) {
    const auto m = mesh.closest(p), e = exact.closest(p);
    INFO("p = " << p.transpose() << ": mesh " << m.distance << ", exact " << e.distance);
    CHECK(std::abs(m.distance - e.distance) <= tol);
    if (is_smooth_at(exact, p, e.normal)) test::check_vec(m.normal, e.normal, normal_tol);
  }
}

/// Every triangle of a box centred at the origin faces away from it.
bool faces_outward(const std::vector<Vec3>& v, const Triangles& t) {
  return std::all_of(t.begin(), t.end(), [&](const auto& f) {
    return (v[f[1]] - v[f[0]]).cross(v[f[2]] - v[f[0]]).dot(v[f[0]] + v[f[1]] + v[f[2]]) > 0;
  });
}

/// The 2 × 2 × 1 block with a 1 × 1 × 1 notch cut from one corner (an L-shaped prism): the
/// union of two boxes. Built by hand, triangulated as fans of its faces.
std::unique_ptr<tool::Shape> l_block() {
  // Profile in xy (counter-clockwise): (0,0) (2,0) (2,1) (1,1) (1,2) (0,2), z in [0, 1].
  const std::vector<std::array<double, 2>> ring{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  std::vector<Vec3> v;
  for (const double z : {0.0, 1.0})
    for (const auto& [x, y] : ring)
      v.emplace_back(x, y, z);
  Triangles t;
  for (std::size_t k = 0; k < 6; ++k) {  // walls: quad (k, k+1) bottom to top
    const std::size_t a = k, b = (k + 1) % 6;
    t.push_back({a, b, b + 6});
    t.push_back({a, b + 6, a + 6});
  }
  // Bottom (clockwise in xy: seen from below) and top, each split along (0,0)-(1,1) into two
  // convex quads.
  for (const std::array<std::size_t, 4>& q :
       {std::array<std::size_t, 4>{0, 1, 2, 3}, std::array<std::size_t, 4>{0, 3, 4, 5}}) {
    t.push_back({q[0], q[2], q[1]});
    t.push_back({q[0], q[3], q[2]});
    t.push_back({q[0] + 6, q[1] + 6, q[2] + 6});
    t.push_back({q[0] + 6, q[2] + 6, q[3] + 6});
  }
  return tool::make_mesh(std::move(v), std::move(t));
}

/// A shape's own triangulation (tool::Shape::surface) as a mesh.
std::unique_ptr<tool::Shape> mesh_of(const tool::Shape& shape) {
  auto t = shape.surface({});
  return tool::make_mesh(std::move(t.vertices), std::move(t.triangles));
}

void write_text(const std::filesystem::path& file, const std::string& text) {
  std::ofstream(file) << text;
}

std::string ascii_stl(const test::QuadBox& box) {
  std::string s = "solid box\n";
  for (const auto& f : box.triangles()) {
    s += "facet normal 0 0 0\nouter loop\n";
    for (const auto i : f) {
      const Vec3& p = box.vertices[i];
      s += "vertex " + std::to_string(p.x()) + " " + std::to_string(p.y()) + " " +
           std::to_string(p.z()) + "\n";
    }
    s += "endloop\nendfacet\n";
  }
  return s + "endsolid box\n";
}

void write_binary_stl(const std::filesystem::path& file, const test::QuadBox& box) {
  std::ofstream out(file, std::ios::binary);
  const char header[80] = "binary box";
  out.write(header, 80);
  const auto triangles = box.triangles();
  const auto n = static_cast<std::uint32_t>(triangles.size());
  out.write(reinterpret_cast<const char*>(&n), 4);
  for (const auto& f : triangles) {
    float xyz[12] = {};
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c)
        xyz[3 + 3 * k + c] = static_cast<float>(box.vertices[f[k]][c]);
    out.write(reinterpret_cast<const char*>(xyz), sizeof xyz);
    const std::uint16_t attributes = 0;
    out.write(reinterpret_cast<const char*>(&attributes), 2);
  }
}

std::string quads_as(const test::QuadBox& box, const char* vertex, const char* face, int base) {
  std::string s;
  for (const auto& p : box.vertices)
    s += std::string(vertex) + std::to_string(p.x()) + " " + std::to_string(p.y()) + " " +
         std::to_string(p.z()) + "\n";
  for (const auto& q : box.quads)
    s += std::string(face) + std::to_string(q[0] + base) + " " + std::to_string(q[1] + base) + " " +
         std::to_string(q[2] + base) + " " + std::to_string(q[3] + base) + "\n";
  return s;
}

}  // namespace

TEST_CASE("mesh of a cube equals the analytic box at random points", "[tool][mesh]") {
  for (const Vec3& half : {Vec3(0.5, 0.5, 0.5), Vec3(1, 2, 3)}) {
    const auto box = test::quad_box(half);
    REQUIRE(faces_outward(box.vertices, box.triangles()));
    const auto mesh = tool::make_mesh(box.vertices, box.triangles());
    CHECK(mesh->kind() == "mesh");
    test::check_vec(mesh->bounds().lower, -half, 0);
    test::check_vec(mesh->bounds().upper, half, 0);
    const auto points = test::random_points(4000, -2 * half, 2 * half, 42);
    check_same(*mesh, *tool::make_box(half), points, 1e-12);
  }
}

TEST_CASE("mesh: the sign is right next to the cube's edges and corners", "[tool][mesh]") {
  const auto box = test::quad_box({0.5, 0.5, 0.5});
  const auto mesh = tool::make_mesh(box.vertices, box.triangles());
  const auto exact = tool::make_box({0.5, 0.5, 0.5});
  std::vector<Vec3> points;
  for (const double s : {1e-12, 1e-9, 1e-6, 1e-3, 0.1, 0.4})
    for (const double sign : {1.0, -1.0}) {
      const double d = sign * s;
      for (const double t : {-0.3, 0.0, 0.17, 0.4999}) {  // along the edge, up to its end
        points.emplace_back(0.5 + d, 0.5 + d, t);         // on the bisector of an edge
        points.emplace_back(0.5 + d, t, -0.5 - d);        // another edge
        points.emplace_back(0.5 + d, 0.5 - d, t);         // across the edge's faces
      }
      points.emplace_back(-0.5 - d, -0.5 - d, -0.5 - d);       // on a corner's diagonal
      points.emplace_back(0.5 + d, 0.5 + 2 * d, 0.5 + 3 * d);  // skew off a corner
    }
  for (const auto& p : points) {
    const auto m = mesh->closest(p), e = exact->closest(p);
    INFO("p = " << p.transpose() << ": mesh " << m.distance << ", exact " << e.distance);
    CHECK((m.distance > 0) == (e.distance > 0));
    CHECK(std::abs(m.distance - e.distance) <= 1e-12);
  }
}

TEST_CASE("mesh: two large triangles are the plane z = 0", "[tool][mesh]") {
  const auto mesh = tool::make_mesh(
      {{-100, -100, 0}, {100, -100, 0}, {100, 100, 0}, {-100, 100, 0}}, {{0, 1, 2}, {0, 2, 3}});
  const auto points = test::random_points(4000, Vec3::Constant(-1), Vec3::Constant(1), 5);
  check_same(*mesh, *tool::make_plane(), points, 1e-12);
  // Exactly on the diagonal both triangles are nearest.
  test::check_closest(*mesh, {0.25, 0.25, -0.5}, -0.5, Vec3::UnitZ(), 1e-12);
}

TEST_CASE("mesh: the wedge read from tests/data equals the analytic wedge", "[tool][mesh]") {
  const auto mesh = tool::read_mesh(test::kSourceDir / "tests/data/meshes/wedge_90deg.stl");
  const auto wedge = tool::make_wedge(2, std::numbers::pi / 2, 5, 1);
  test::check_vec(mesh->bounds().lower, wedge->bounds().lower, 0);
  test::check_vec(mesh->bounds().upper, wedge->bounds().upper, 0);
  const auto points = test::random_points(4000, {-3, -2, -3}, {3, 7, 3}, 9);
  check_same(*mesh, *wedge, points, 1e-12);
}

TEST_CASE("mesh: a sharp wedge built in code equals the analytic wedge", "[tool][mesh]") {
  // θ = 30°: the faces at the tip meet at 150° between normals, where the nearer triangle's own
  // normal would give the wrong sign just outside the other face.
  // The mesh is the wedge's own triangulation: its walls as quads, its caps as fans.
  const double theta = std::numbers::pi / 6;
  const auto wedge = tool::make_wedge(1, theta, 4, 1);
  const auto mesh = mesh_of(*wedge);
  REQUIRE(mesh->surface({}).triangles.size() == 16);
  check_same(*mesh, *wedge, test::random_points(4000, {-1, -1, -1.5}, {1, 5, 1.5}, 19), 1e-12);
  // All around the tip's edge and its end corner, close in.
  std::vector<Vec3> points;
  for (const double r : {1e-9, 1e-6, 1e-3, 0.1})
    for (int k = 0; k < 72; ++k) {
      const double phi = 2 * std::numbers::pi * (k + 0.5) / 72;
      points.emplace_back(r * std::cos(phi), r * std::sin(phi), 0.3);
      points.emplace_back(r * std::cos(phi), r * std::sin(phi), 1 + 0.5 * r * std::cos(phi));
    }
  for (const auto& p : points) {
    const auto m = mesh->closest(p), e = wedge->closest(p);
    INFO("p = " << p.transpose() << ": mesh " << m.distance << ", exact " << e.distance);
    CHECK((m.distance > 0) == (e.distance > 0));
    CHECK(std::abs(m.distance - e.distance) <= 1e-12);
  }
}

TEST_CASE("mesh: a concave block has the right sign at its inner edge", "[tool][mesh]") {
  const auto mesh = l_block();
  const auto a = tool::make_box({1, 0.5, 0.5}), b = tool::make_box({0.5, 1, 0.5});
  const Vec3 ca(1, 0.5, 0.5), cb(0.5, 1, 0.5);  // centres of the union's two boxes
  for (const auto& p : test::random_points(4000, {-1, -1, -1}, {3, 3, 2}, 13)) {
    const double da = a->closest(p - ca).distance, db = b->closest(p - cb).distance;
    const auto m = mesh->closest(p);
    INFO("p = " << p.transpose() << ": mesh " << m.distance << ", boxes " << da << ", " << db);
    CHECK((m.distance < 0) == (da < 0 || db < 0));
    if (da > 0 && db > 0) CHECK(std::abs(m.distance - std::min(da, db)) <= 1e-12);
  }
  // Next to the reflex edge x = y = 1: outside a wall is nearest, inside the edge itself.
  CHECK(mesh->closest({1.001, 1.001, 0.5}).distance == Approx(0.001));
  CHECK(mesh->closest({0.999, 0.999, 0.5}).distance == Approx(-0.001 * std::sqrt(2.0)));
}

TEST_CASE("mesh: shared and duplicated vertices, degenerate triangles", "[tool][mesh]") {
  const auto box = test::quad_box({1, 2, 3});
  std::vector<Vec3> soup;  // every triangle with its own three vertices, as STL stores them
  Triangles separate;
  for (const auto& f : box.triangles()) {
    separate.push_back({soup.size(), soup.size() + 1, soup.size() + 2});
    for (const auto i : f)
      soup.push_back(box.vertices[i]);
  }
  auto with_degenerate = box.triangles();
  with_degenerate.push_back({0, 0, 1});
  with_degenerate.push_back({0, 1, 1});
  const auto shared = tool::make_mesh(box.vertices, box.triangles());
  const auto points = test::random_points(1000, Vec3::Constant(-3), Vec3::Constant(3), 17);
  check_same(*tool::make_mesh(soup, separate), *shared, points, 0, 0);
  check_same(*tool::make_mesh(box.vertices, with_degenerate), *shared, points, 0, 0);
  // A sliver: three points on a line.
  std::vector<Vec3> line{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  CHECK_THROWS_WITH(tool::make_mesh(line, {{0, 1, 2}}), Catch::Contains("mesh: no triangles"));
  CHECK_THROWS_WITH(tool::make_mesh(box.vertices, {{0, 1, 8}}),
                    "mesh: triangle 0 names vertex 8 of 8");
  CHECK_THROWS_AS(tool::make_mesh(box.vertices, {}), std::invalid_argument);
  auto flipped = box.triangles();
  std::swap(flipped[3][1], flipped[3][2]);
  CHECK_THROWS_WITH(tool::make_mesh(box.vertices, flipped),
                    Catch::StartsWith("mesh: triangles 2 and 3 run the same way along one edge"));
}

TEST_CASE("read_mesh: ascii and binary STL, OFF and OBJ give the same box", "[tool][mesh]") {
  const auto dir = test::fresh_folder("read-mesh");
  const auto box = test::quad_box({0.5, 0.5, 0.5});
  write_text(dir / "box.stl", ascii_stl(box));
  write_binary_stl(dir / "binary.STL", box);
  write_text(dir / "box.off", "OFF\n8 6 0\n" + quads_as(box, "", "4 ", 0));
  write_text(dir / "box.obj", "# a cube of quads\n" + quads_as(box, "v ", "f ", 1));
  const auto exact = tool::make_box({1, 1, 1});  // read at scale 2
  const auto points = test::random_points(1000, Vec3::Constant(-2), Vec3::Constant(2), 23);
  for (const char* name : {"box.stl", "binary.STL", "box.off", "box.obj"}) {
    INFO(name);
    const auto mesh = tool::read_mesh((dir / name).string(), 2.0);
    check_same(*mesh, *exact, points, 1e-12);
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("read_mesh: errors name the file and say what is wrong", "[tool][mesh]") {
  const auto dir = test::fresh_folder("read-mesh-bad");
  const std::string garbage = (dir / "garbage.off").string();
  write_text(garbage, "this is not an OFF file\n");
  CHECK_THROWS_WITH(tool::read_mesh(garbage),
                    "mesh file '" + garbage + "': cannot be parsed as off (CGAL reader failed)");
  const std::string missing = (dir / "missing.stl").string();
  CHECK_THROWS_WITH(tool::read_mesh(missing), "mesh file '" + missing + "': no such file");
  CHECK_THROWS_WITH(tool::read_mesh("blade.step"),
                    "mesh file 'blade.step': unknown format '.step' (expected .stl, .off or .obj)");
  const std::string flat = (dir / "flat.off").string();  // one triangle with no area
  write_text(flat, "OFF\n3 1 0\n0 0 0\n1 0 0\n2 0 0\n3 0 1 2\n");
  CHECK_THROWS_WITH(tool::read_mesh(flat),
                    Catch::StartsWith("mesh file '" + flat + "': no triangles"));
  CHECK_THROWS_WITH(tool::read_mesh(garbage, 0.0), Catch::Contains("scale must be positive"));
  std::filesystem::remove_all(dir);
}
