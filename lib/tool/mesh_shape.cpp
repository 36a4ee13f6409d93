// Triangle-mesh tool shape: CGAL AABB tree for the nearest triangle, angle-weighted
// pseudo-normals for the sign (equations and limits in shape.h).
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>

#include <Eigen/Geometry>

#include "tool/shape.h"

namespace stalk::tool {

namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Point = Kernel::Point_3;
using Triangle = Kernel::Triangle_3;
using TriangleIterator = std::vector<Triangle>::const_iterator;
using Tree = CGAL::AABB_tree<
    CGAL::AABB_traits<Kernel, CGAL::AABB_triangle_primitive<Kernel, TriangleIterator>>>;
using Hint = Tree::Point_and_primitive_id;
using Indices = std::array<std::size_t, 3>;

// Cells per axis of the grid of starting guesses (a flat axis gets one).
constexpr int kHintCells = 8;
// A triangle whose |e1 × e2| is below this fraction of its longest edge squared is dropped:
// its normal would be rounding noise.
constexpr double kDegenerate = 1e-12;
// Below this fraction of the mesh's size a distance is taken as zero for the normal, which
// then comes from the feature's pseudo-normal instead of p − q.
constexpr double kOnSurface = 1e-12;

Point point_of(const Vec3& v) {
  return {v.x(), v.y(), v.z()};
}
Vec3 vec_of(const Point& p) {
  return {p.x(), p.y(), p.z()};
}

/// Where on a triangle the closest point lies: its interior, edge k (vertex k → k+1) or vertex k.
enum class Feature { face, edge, vertex };
struct TrianglePoint {
  Vec3 point;
  Feature feature;
  int index;
};

/// Closest point of triangle abc to p by Voronoi regions (Ericson, Real-Time Collision
/// Detection, 2005, §5.1.5); the region names the feature for the pseudo-normal.
TrianglePoint closest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return {a, Feature::vertex, 0};
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return {b, Feature::vertex, 1};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return {a + d1 / (d1 - d3) * ab, Feature::edge, 0};
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return {c, Feature::vertex, 2};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return {a + d2 / (d2 - d6) * ac, Feature::edge, 2};
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0)
    return {b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b), Feature::edge, 1};
  const double inv = 1 / (va + vb + vc);
  return {a + ab * (vb * inv) + ac * (vc * inv), Feature::face, 0};
}

double angle_between(const Vec3& u, const Vec3& v) {
  return std::atan2(u.cross(v).norm(), u.dot(v));
}

class Mesh final : public Shape {
 public:
  Mesh(std::vector<Vec3> vertices, std::vector<Indices> triangles)
      : vertices_(std::move(vertices)), triangles_(std::move(triangles)) {
    const std::size_t n_triangles = triangles_.size();
    faces_.reserve(n_triangles);
    face_normals_.reserve(n_triangles);
    edges_of_.resize(n_triangles);
    vertex_normals_.assign(vertices_.size(), Vec3::Zero());
    std::map<std::pair<std::size_t, std::size_t>, std::size_t> edge_ids;
    for (std::size_t t = 0; t < n_triangles; ++t) {
      const Indices& v = triangles_[t];
      const Vec3 &a = vertices_[v[0]], &b = vertices_[v[1]], &c = vertices_[v[2]];
      faces_.emplace_back(point_of(a), point_of(b), point_of(c));
      const Vec3 n = (b - a).cross(c - a).normalized();
      face_normals_.push_back(n);
      for (int k = 0; k < 3; ++k) {
        const std::size_t i = v[k], j = v[(k + 1) % 3], l = v[(k + 2) % 3];
        const auto key = std::minmax(i, j);
        const auto [it, is_new] = edge_ids.try_emplace(key, edge_normals_.size());
        if (is_new) edge_normals_.push_back(Vec3::Zero());
        edge_normals_[it->second] += n;
        edges_of_[t][k] = it->second;
        vertex_normals_[i] +=
            angle_between(vertices_[j] - vertices_[i], vertices_[l] - vertices_[i]) * n;
      }
    }
    lower_ = upper_ = vertices_[triangles_[0][0]];
    for (const auto& v : triangles_)
      for (const std::size_t i : v) {
        lower_ = lower_.cwiseMin(vertices_[i]);
        upper_ = upper_.cwiseMax(vertices_[i]);
      }
    tiny_ = kOnSurface * (upper_ - lower_).norm();

    tree_.insert(faces_.cbegin(), faces_.cend());
    tree_.build();
    // CGAL's default starting guess comes from a k-d tree whose search allocates; a fixed grid
    // of guesses (the closest point of each cell's centre) keeps closest() allocation-free.
    tree_.do_not_accelerate_distance_queries();
    const Hint first(faces_[0].vertex(0), faces_.cbegin());
    for (int k = 0; k < 3; ++k) {
      const double extent = upper_[k] - lower_[k];
      cells_[k] = extent > tiny_ ? kHintCells : 1;
      cell_size_[k] = extent > tiny_ ? extent / kHintCells : 0.0;
    }
    hints_.reserve(static_cast<std::size_t>(cells_[0] * cells_[1] * cells_[2]));
    const auto centre = [&](int k, int i) { return lower_[k] + (i + 0.5) * cell_size_[k]; };
    for (int i = 0; i < cells_[0]; ++i)
      for (int j = 0; j < cells_[1]; ++j)
        for (int k = 0; k < cells_[2]; ++k) {
          const Point c(centre(0, i), centre(1, j), centre(2, k));
          hints_.push_back(tree_.closest_point_and_primitive(c, first));
        }
  }
  Mesh(const Mesh&) = delete;  // the tree points into faces_
  Mesh& operator=(const Mesh&) = delete;

  SurfacePoint closest(const Vec3& p) const override {
    if (!p.allFinite()) return {std::numeric_limits<double>::quiet_NaN(), Vec3::UnitZ()};
    // Only the triangle is kept: its closest point is recomputed with the feature it lies on.
    const auto id = tree_.closest_point_and_primitive(point_of(p), hint(p)).second;
    const auto t = static_cast<std::size_t>(id - faces_.cbegin());
    const Indices& v = triangles_[t];
    const auto q = closest_on_triangle(p, vertices_[v[0]], vertices_[v[1]], vertices_[v[2]]);
    const Vec3& n = face_normals_[t];
    if (q.feature == Feature::face) {
      const double d = n.dot(p - vertices_[v[0]]);  // exact along the normal, no square root
      return {d, n};
    }
    // Bærentzen & Aanæs (2005): the sign of (p − q)·N with N the angle-weighted pseudo-normal
    // of the feature holding q is the inside/outside sign of a closed, oriented mesh.
    const Vec3& pseudo = q.feature == Feature::edge ? edge_normals_[edges_of_[t][q.index]]
                                                    : vertex_normals_[v[q.index]];
    const Vec3 away = p - q.point;
    const double gap = away.norm();
    if (gap <= tiny_) {
      const double d = away.dot(pseudo) < 0 ? -gap : gap;
      return {d, pseudo.normalized()};
    }
    if (away.dot(pseudo) < 0) return {-gap, -away / gap};
    return {gap, away / gap};
  }

  Bounds bounds() const override { return {lower_, upper_}; }
  std::string_view kind() const override { return "mesh"; }
  Triangulation surface(const DrawWindow& /*window*/) const override {
    return {vertices_, triangles_};
  }

 private:
  /// The starting guess of the cell holding p (p clamped into the mesh's box).
  const Hint& hint(const Vec3& p) const {
    std::size_t cell = 0;
    for (int k = 0; k < 3; ++k) {
      if (cells_[k] == 1) continue;
      const double x = std::floor((p[k] - lower_[k]) / cell_size_[k]);
      const int i = static_cast<int>(std::clamp(x, 0.0, static_cast<double>(cells_[k] - 1)));
      cell = cell * static_cast<std::size_t>(cells_[k]) + static_cast<std::size_t>(i);
    }
    return hints_[cell];
  }

  std::vector<Vec3> vertices_;        ///< distinct points
  std::vector<Indices> triangles_;    ///< vertex indices, counter-clockwise from outside
  std::vector<Triangle> faces_;       ///< the same triangles for CGAL (the tree points here)
  std::vector<Vec3> face_normals_;    ///< unit, per triangle
  std::vector<Indices> edges_of_;     ///< per triangle, edge ids of (v0 v1), (v1 v2), (v2 v0)
  std::vector<Vec3> edge_normals_;    ///< sum of the adjacent faces' unit normals
  std::vector<Vec3> vertex_normals_;  ///< Σ (angle at the vertex) · (face normal)
  Tree tree_;
  std::vector<Hint> hints_;
  std::array<int, 3> cells_{1, 1, 1};
  Vec3 cell_size_ = Vec3::Zero();
  Vec3 lower_, upper_;
  double tiny_ = 0.0;
};

/// Vertices merged where their coordinates are equal (so that triangles of a soup share edges),
/// degenerate triangles dropped.
std::unique_ptr<Shape> build_mesh(const std::vector<Vec3>& points,
                                  const std::vector<Indices>& triangles) {
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!points[i].allFinite())
      throw std::invalid_argument("mesh: vertex " + std::to_string(i) + " is not finite");
  std::vector<Vec3> vertices;
  std::vector<std::size_t> merged(points.size());
  std::map<std::array<double, 3>, std::size_t> seen;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto [it, is_new] =
        seen.try_emplace({points[i].x(), points[i].y(), points[i].z()}, vertices.size());
    if (is_new) vertices.push_back(points[i]);
    merged[i] = it->second;
  }
  std::vector<Indices> kept;
  kept.reserve(triangles.size());
  // Each edge of a consistently wound surface is run once each way; a second run the same way
  // is a flipped triangle (or a non-manifold edge), which would turn the sign near it.
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> runs;
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    Indices v{};
    for (int k = 0; k < 3; ++k) {
      if (triangles[t][k] >= points.size())
        throw std::invalid_argument("mesh: triangle " + std::to_string(t) + " names vertex " +
                                    std::to_string(triangles[t][k]) + " of " +
                                    std::to_string(points.size()));
      v[k] = merged[triangles[t][k]];
    }
    const Vec3 &a = vertices[v[0]], &b = vertices[v[1]], &c = vertices[v[2]];
    const double longest =
        std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
    if (!((b - a).cross(c - a).norm() > kDegenerate * longest)) continue;
    for (int k = 0; k < 3; ++k) {
      const auto [it, is_new] = runs.try_emplace({v[k], v[(k + 1) % 3]}, t);
      if (!is_new)
        throw std::invalid_argument(
            "mesh: triangles " + std::to_string(it->second) + " and " + std::to_string(t) +
            " run the same way along one edge: their windings disagree (or more than two "
            "triangles meet there)");
    }
    kept.push_back(v);
  }
  if (kept.empty())
    throw std::invalid_argument("mesh: no triangles (of " + std::to_string(triangles.size()) +
                                " given, all were degenerate or none were given)");
  return std::make_unique<Mesh>(std::move(vertices), std::move(kept));
}

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

}  // namespace

std::unique_ptr<Shape> make_mesh(std::vector<Vec3> vertices, std::vector<Indices> triangles) {
  return build_mesh(vertices, triangles);
}

std::unique_ptr<Shape> read_mesh(const std::string& path, double scale) {
  const auto fail = [&](const std::string& why) {
    return std::runtime_error("mesh file '" + path + "': " + why);
  };
  if (!(std::isfinite(scale) && scale > 0))
    throw fail("scale must be positive and finite, got " + std::to_string(scale));
  const std::string ext = lower_extension(path);
  if (ext != ".stl" && ext != ".off" && ext != ".obj")
    throw fail("unknown format '" + ext + "' (expected .stl, .off or .obj)");
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw fail("no such file");

  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
  bool is_read = false;
  try {
    is_read = CGAL::IO::read_polygon_soup(path, points, polygons);
  } catch (const std::exception& e) {
    throw fail(std::string("cannot be parsed: ") + e.what());
  }
  if (!is_read) throw fail("cannot be parsed as " + ext.substr(1) + " (CGAL reader failed)");

  std::vector<Vec3> vertices;
  vertices.reserve(points.size());
  for (const auto& p : points)
    vertices.push_back(scale * vec_of(p));
  std::vector<Indices> triangles;
  triangles.reserve(polygons.size());
  for (std::size_t f = 0; f < polygons.size(); ++f) {
    const auto& poly = polygons[f];
    if (poly.size() < 3)
      throw fail("face " + std::to_string(f) + " has " + std::to_string(poly.size()) +
                 " vertices; a face needs at least 3");
    // A fan from the first vertex: right for convex polygons, which is what exporters write.
    for (std::size_t k = 1; k + 1 < poly.size(); ++k)
      triangles.push_back({poly[0], poly[k], poly[k + 1]});
  }
  try {
    return build_mesh(vertices, triangles);
  } catch (const std::invalid_argument& e) {
    std::string why = e.what();
    if (why.starts_with("mesh: ")) why.erase(0, 6);
    throw fail(why);
  }
}

}  // namespace stalk::tool
