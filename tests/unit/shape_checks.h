// Helpers of the tool-shape tests: reproducible random points, vector checks and a box written
// as a triangle mesh.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

#include "support.h"
#include "tool/shape.h"

namespace stalk::test {

using tool::Vec3;

/// Uniform in [lo, hi) from the 53 high bits of a 64-bit Mersenne twister: the same numbers on
/// every standard library (std::uniform_real_distribution is not specified that tightly).
inline double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

inline std::vector<Vec3> random_points(int n, const Vec3& lo, const Vec3& hi, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<Vec3> points;
  for (int k = 0; k < n; ++k) {
    const double x = uniform(rng, lo.x(), hi.x());
    const double y = uniform(rng, lo.y(), hi.y());
    points.emplace_back(x, y, uniform(rng, lo.z(), hi.z()));
  }
  return points;
}

inline void check_vec(const Vec3& measured, const Vec3& expected, double tol) {
  INFO("measured " << measured.transpose() << ", expected " << expected.transpose());
  CHECK((measured - expected).norm() <= tol);
}

/// The signed distance and normal of p, against hand values.
inline void check_closest(const tool::Shape& s, const Vec3& p, double distance, const Vec3& normal,
                          double tol = 1e-14) {
  const auto c = s.closest(p);
  INFO(s.kind() << " at " << p.transpose() << ": distance " << c.distance << ", expected "
                << distance);
  CHECK(std::abs(c.distance - distance) <= tol);
  check_vec(c.normal, normal.normalized(), tol);
}

/// A box |x| ≤ hx, |y| ≤ hy, |z| ≤ hz as 8 vertices and 6 quads, counter-clockwise seen from
/// outside (vertex i has the sign of +h along axis k where bit k of i is set).
struct QuadBox {
  std::vector<Vec3> vertices;
  std::vector<std::array<std::size_t, 4>> quads;

  std::vector<std::array<std::size_t, 3>> triangles() const {
    std::vector<std::array<std::size_t, 3>> t;
    for (const auto& q : quads) {
      t.push_back({q[0], q[1], q[2]});
      t.push_back({q[0], q[2], q[3]});
    }
    return t;
  }
};

inline QuadBox quad_box(const Vec3& half) {
  QuadBox b;
  for (int i = 0; i < 8; ++i)
    b.vertices.emplace_back(i & 1 ? half.x() : -half.x(), i & 2 ? half.y() : -half.y(),
                            i & 4 ? half.z() : -half.z());
  b.quads = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  return b;
}

}  // namespace stalk::test
