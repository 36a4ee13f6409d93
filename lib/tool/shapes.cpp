// Analytic tool shapes: plane, box, cylinder, convex prism and wedge (equations and the
// triangulations for drawing in shape.h).
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

#include "tool/shape.h"

namespace stalk::tool {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

bool is_positive(double x) {
  return std::isfinite(x) && x > 0;
}

double sign_of(double x) {
  return x < 0 ? -1.0 : 1.0;
}

/// Signed distance of a solid that is a 2D region R extruded over |z| ≤ h, from the region's
/// own signed distance d2 (with unit outward normal n2) and dz = |z| − h. Outside both, the
/// closest point is on the rim: distance √(d2² + dz²).
SurfacePoint extrude(double d2, const Vec2& n2, double z, double h) {
  const double dz = std::abs(z) - h;
  const Vec3 side(n2.x(), n2.y(), 0.0);
  const Vec3 cap(0.0, 0.0, sign_of(z));
  if (d2 > 0 && dz > 0) {
    const double d = std::sqrt(d2 * d2 + dz * dz);
    return {d, (d2 * side + dz * cap) / d};
  }
  if (d2 > 0) return {d2, side};
  if (dz > 0 || dz >= d2) return {dz, cap};
  return {d2, side};
}

/// A convex, counter-clockwise profile extruded over |z| ≤ h: a quad of two triangles per edge
/// (bottom edge, then up: its normal is the edge's outward normal), the caps as fans from the
/// first vertex, turned so that the bottom one faces −z.
Triangulation extrude_surface(const std::vector<Vec2>& profile, double h) {
  const std::size_t n = profile.size();
  Triangulation t;
  t.vertices.reserve(2 * n);
  for (const double z : {-h, h})
    for (const auto& v : profile)
      t.vertices.emplace_back(v.x(), v.y(), z);
  t.triangles.reserve(4 * n - 4);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t next = (k + 1) % n;
    t.triangles.push_back({k, next, n + next});
    t.triangles.push_back({k, n + next, n + k});
  }
  for (std::size_t k = 1; k + 1 < n; ++k) {
    t.triangles.push_back({0, k + 1, k});
    t.triangles.push_back({n, n + k, n + k + 1});
  }
  return t;
}

class Plane final : public Shape {
 public:
  SurfacePoint closest(const Vec3& p) const override { return {p.z(), Vec3::UnitZ()}; }
  Bounds bounds() const override { return {Vec3::Constant(-kInf), Vec3(kInf, kInf, 0.0)}; }
  std::string_view kind() const override { return "plane"; }
  Triangulation surface(const DrawWindow& window) const override {
    const double x = window.centre.x(), y = window.centre.y(), a = window.half_size;
    return {{{x - a, y - a, 0.0}, {x + a, y - a, 0.0}, {x + a, y + a, 0.0}, {x - a, y + a, 0.0}},
            {{{0, 1, 2}}, {{0, 2, 3}}}};
  }
};

class Box final : public Shape {
 public:
  explicit Box(const Vec3& half) : half_(half) {}

  SurfacePoint closest(const Vec3& p) const override {
    const Vec3 q = p.cwiseAbs() - half_;
    if ((q.array() > 0).any()) {
      const Vec3 on = p.cwiseMax(-half_).cwiseMin(half_);
      const Vec3 away = p - on;
      const double d = away.norm();
      return {d, away / d};
    }
    int face = 0;  // the nearest face; ties go to the lower axis
    for (int k = 1; k < 3; ++k)
      if (q[k] > q[face]) face = k;
    Vec3 n = Vec3::Zero();
    n[face] = sign_of(p[face]);
    return {q[face], n};
  }
  Bounds bounds() const override { return {-half_, half_}; }
  std::string_view kind() const override { return "box"; }
  Triangulation surface(const DrawWindow& /*window*/) const override {
    const double x = half_.x(), y = half_.y();
    return extrude_surface({{-x, -y}, {x, -y}, {x, y}, {-x, y}}, half_.z());
  }

 private:
  Vec3 half_;
};

class Cylinder final : public Shape {
 public:
  Cylinder(double radius, double half_length) : radius_(radius), half_length_(half_length) {}

  SurfacePoint closest(const Vec3& p) const override {
    // Not std::hypot: it guards against overflow that metre-scale input never reaches, at 3x
    // the cost of the whole query.
    const double r = std::sqrt(p.x() * p.x() + p.y() * p.y());
    // On the axis every radial direction is nearest; +x is taken.
    const Vec2 radial = r > 0 ? Vec2(p.x() / r, p.y() / r) : Vec2::UnitX();
    return extrude(r - radius_, radial, p.z(), half_length_);
  }
  Bounds bounds() const override {
    const Vec3 half(radius_, radius_, half_length_);
    return {-half, half};
  }
  std::string_view kind() const override { return "cylinder"; }
  Triangulation surface(const DrawWindow& /*window*/) const override {
    std::vector<Vec2> circle;
    circle.reserve(kCircleSegments);
    for (int k = 0; k < kCircleSegments; ++k) {
      const double angle = 2 * std::numbers::pi * k / kCircleSegments;
      circle.emplace_back(radius_ * std::cos(angle), radius_ * std::sin(angle));
    }
    return extrude_surface(circle, half_length_);
  }

 private:
  double radius_, half_length_;
};

double cross(const Vec2& a, const Vec2& b) {
  return a.x() * b.y() - a.y() * b.x();
}

class Prism final : public Shape {
 public:
  Prism(std::vector<Vec2> profile, double half_length, std::string_view kind)
      : profile_(std::move(profile)), half_length_(half_length), kind_(kind) {
    const std::size_t n = profile_.size();
    normals_.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 e = profile_[(i + 1) % n] - profile_[i];
      normals_.emplace_back(Vec2(e.y(), -e.x()).normalized());  // right of a ccw edge: outside
    }
    lower_ = upper_ = profile_[0];
    for (const auto& v : profile_) {
      lower_ = lower_.cwiseMin(v);
      upper_ = upper_.cwiseMax(v);
    }
  }

  SurfacePoint closest(const Vec3& p) const override {
    const Vec2 p2(p.x(), p.y());
    const std::size_t n = profile_.size();
    // Inside the polygon the nearest edge is the one whose line is nearest (a convex polygon is
    // the intersection of its edges' half-planes); outside, the nearest point of any edge.
    std::size_t face = 0;
    double s_max = -kInf;
    for (std::size_t i = 0; i < n; ++i)
      if (const double s = normals_[i].dot(p2 - profile_[i]); s > s_max) s_max = s, face = i;
    if (s_max <= 0) return extrude(s_max, normals_[face], p.z(), half_length_);

    double best = kInf;
    Vec2 nearest = profile_[0];
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2& a = profile_[i];
      const Vec2 e = profile_[(i + 1) % n] - a;
      const double t = std::clamp(e.dot(p2 - a) / e.squaredNorm(), 0.0, 1.0);
      const Vec2 on = a + t * e;
      if (const double d = (p2 - on).squaredNorm(); d < best) best = d, nearest = on;
    }
    const double d2 = std::sqrt(best);
    // d2 can round to 0 only on the surface; the edge's normal is then the outward one.
    const Vec2 n2 = d2 > 0 ? Vec2((p2 - nearest) / d2) : normals_[face];
    return extrude(d2, n2, p.z(), half_length_);
  }
  Bounds bounds() const override {
    return {Vec3(lower_.x(), lower_.y(), -half_length_),
            Vec3(upper_.x(), upper_.y(), half_length_)};
  }
  std::string_view kind() const override { return kind_; }
  Triangulation surface(const DrawWindow& /*window*/) const override {
    return extrude_surface(profile_, half_length_);
  }

 private:
  std::vector<Vec2> profile_;
  std::vector<Vec2> normals_;  ///< unit outward normal of edge i (profile_[i] → profile_[i+1])
  double half_length_;
  std::string_view kind_;
  Vec2 lower_, upper_;
};

[[noreturn]] void reject(const std::string& what) {
  throw std::invalid_argument(what);
}

/// Convex and counter-clockwise: every turn strictly to the left (the cross product of
/// consecutive edges above 1e-12 of their lengths' product, so collinear or repeated vertices
/// are rejected), and the turns add up to one full turn (a star polygon turns left everywhere
/// but winds twice).
void check_profile(const std::vector<Vec2>& profile) {
  const std::size_t n = profile.size();
  if (n < 3) reject("prism profile: needs at least 3 vertices, got " + std::to_string(n));
  for (std::size_t i = 0; i < n; ++i)
    if (!profile[i].allFinite())
      reject("prism profile: vertex " + std::to_string(i) + " is not finite");
  double turning = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e0 = profile[(i + 1) % n] - profile[i];
    const Vec2 e1 = profile[(i + 2) % n] - profile[(i + 1) % n];
    const double c = cross(e0, e1);
    if (!(c > 1e-12 * e0.norm() * e1.norm()))
      reject("prism profile: must be convex with counter-clockwise vertices; the turn at vertex " +
             std::to_string((i + 1) % n) + (c < 0 ? " is clockwise" : " is straight or repeated"));
    turning += std::atan2(c, e0.dot(e1));
  }
  if (std::abs(turning - 2 * std::numbers::pi) > 1e-6)
    reject("prism profile: the edges cross each other (the outline winds " +
           std::to_string(static_cast<int>(std::lround(turning / (2 * std::numbers::pi)))) +
           " times); a convex profile winds once");
}

}  // namespace

std::unique_ptr<Shape> make_plane() {
  return std::make_unique<Plane>();
}

std::unique_ptr<Shape> make_box(const Vec3& half_extents) {
  if (!is_positive(half_extents.x()) || !is_positive(half_extents.y()) ||
      !is_positive(half_extents.z()))
    reject("box: half extents must be positive and finite");
  return std::make_unique<Box>(half_extents);
}

std::unique_ptr<Shape> make_cylinder(double radius, double half_length) {
  if (!is_positive(radius)) reject("cylinder: radius must be positive and finite");
  if (!is_positive(half_length)) reject("cylinder: half_length must be positive and finite");
  return std::make_unique<Cylinder>(radius, half_length);
}

std::unique_ptr<Shape> make_prism(std::vector<Vec2> profile, double half_length) {
  check_profile(profile);
  if (!is_positive(half_length)) reject("prism: half_length must be positive and finite");
  return std::make_unique<Prism>(std::move(profile), half_length, "prism");
}

std::unique_ptr<Shape> make_wedge(double thickness, double edge_angle, double height,
                                  double half_length) {
  if (!is_positive(thickness)) reject("wedge: thickness must be positive and finite");
  if (!(edge_angle > 0 && edge_angle < std::numbers::pi))
    reject("wedge: edge_angle must lie in (0, π) rad, got " + std::to_string(edge_angle));
  if (!is_positive(half_length)) reject("wedge: half_length must be positive and finite");
  const double half = thickness / 2;
  const double bevel = half / std::tan(edge_angle / 2);
  if (!(std::isfinite(height) && height > bevel))
    reject("wedge: height must exceed the bevel height (t/2)/tan(θ/2) = " + std::to_string(bevel) +
           " m, got " + std::to_string(height));
  std::vector<Vec2> profile{
      {0.0, 0.0}, {half, bevel}, {half, height}, {-half, height}, {-half, bevel}};
  check_profile(profile);
  return std::make_unique<Prism>(std::move(profile), half_length, "wedge");
}

}  // namespace stalk::tool
