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
//
// Triangulation for drawing (surface()), counter-clockwise seen from outside, in the shape's
// frame: plane two triangles of a square in z = 0 (its window: see DrawWindow); box 12; prism,
// wedge and cylinder the profile extruded, each side edge a quad of two triangles and each cap a
// fan of n − 2 triangles from the profile's first vertex (4n − 4 triangles; a cylinder's profile
// is a regular polygon of kCircleSegments vertices on the circle, 188 triangles); mesh its own
// triangles (vertices merged, degenerate triangles dropped, as closest() sees them).
//
// Equations (p the query point, q its closest surface point, d the signed distance):
//   outside: d = |p − q| > 0, n = (p − q)/d; at an edge or corner this is the direction from the
//            edge or corner to p, not a face normal.
//   inside:  d = −(distance to the nearest face), n = that face's outward normal (= (q − p)/|d|).
//            Ties go to the first face in a fixed order (x before y before z; the cap before the
//            side; the lower edge index), so results are deterministic.
//   plane:     d = z.
//   box:       u = |p| − h (per axis); outside (any u > 0): q = clamp(p, −h, h); inside:
//              d = max_k u_k, n = sign(p_k) e_k for that k.
//   cylinder and prism: d2 the signed distance of (x, y) to the profile (disc: √(x² + y²) − R;
//              convex polygon: inside max over edges of (p − vᵢ)·nᵢ, the polygon being the
//              intersection of its edges' half-planes; outside the distance to the nearest edge
//              segment), dz = |z| − h; d = √(d2² + dz²) when both are > 0 (the rim), else
//              max(d2, dz). On the cylinder's axis the side normal is +x by convention.
//   wedge:     the prism with profile (0, 0), (t/2, b), (t/2, H), (−t/2, H), (−t/2, b),
//              b = (t/2)/tan(θ/2) the bevel height: bevel normals (±cos(θ/2), −sin(θ/2)).
//   mesh:      q the closest point of the nearest triangle (CGAL AABB tree, then the Voronoi
//              region of that triangle: Ericson, Real-Time Collision Detection, 2005, §5.1.5);
//              in a face's interior d = (p − a)·n_face; on an edge or vertex
//              d = ±|p − q| with the sign of (p − q)·N, N the angle-weighted pseudo-normal
//              (edge: sum of the two faces' normals; vertex: Σ αᵢ nᵢ, αᵢ the face angles there),
//              which gives the right sign for a closed, consistently oriented mesh (Bærentzen &
//              Aanæs, "Signed distance computation using the angle weighted pseudonormal",
//              IEEE TVCG 11 (2005) 243). Closer to an edge or vertex than 1e-12 of the mesh
//              box's diagonal, p − q is rounding noise and n is the normalised pseudo-normal.
// Validity and limits:
//   - prism profiles must be strictly convex and counter-clockwise (every turn left by more than
//     1e-12 of the edges' lengths' product, one full turn in all); wedges need 0 < θ < π and
//     H > b. Factories throw std::invalid_argument with the reason.
//   - closest() gives one nearest point. For the convex shapes that is the whole contact; a
//     sphere in a concave corner of a mesh, touching two walls, sees only the nearer one.
//   - meshes: vertices with equal coordinates are merged (STL repeats them per triangle);
//     triangles with |e1 × e2| ≤ 1e-12 (longest edge)² are dropped; two triangles that run
//     along an edge the same way (a flipped triangle) are refused. The sign is only meaningful
//     for closed, consistently wound meshes; vertices that differ by rounding are not merged,
//     so a soup with cracks gives wrong signs near them. An open mesh (e.g. a plane of two
//     triangles) calls "inside" whatever lies behind its faces, also past its border. Polygons
//     of more than 3 vertices in OFF/OBJ are split as fans from their first vertex (right for
//     convex polygons).
//   - closest() allocates nothing: CGAL's default starting guess for the tree search comes from
//     a k-d tree whose search allocates, so it is switched off and the guess is taken from a
//     fixed 8 × 8 × 8 grid of precomputed closest points over the mesh's box instead.
//   - shapes are immutable after construction; closest() may be called from several threads.
//   - surface() is for drawing (VTK frames), not for contact: the cylinder's side is a polygon of
//     kCircleSegments edges (its vertices on the circle, its faces up to R(1 − cos(π/48)) ≈
//     0.2 % of R inside it) and the plane is cut to a square.
//   - cost of closest() (one core, -O3): plane 3 ns, box and cylinder 15-20 ns, prism and wedge
//     60-65 ns (5 vertices); mesh 0.35 µs for a 12-triangle cube, about 1-2.5 µs for points
//     within 5 % of the radius of a 1k-16k-triangle sphere, 13 µs at 260k: CGAL's traversal
//     (boxes against the query ball) dominates, not the starting guess.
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

/// A triangle surface: vertices and index triples, counter-clockwise seen from outside.
struct Triangulation {
  std::vector<Vec3> vertices;
  std::vector<std::array<std::size_t, 3>> triangles;
};

/// The part of an unbounded surface to draw: for a plane, the square of half-width half_size
/// centred at the projection of centre onto it; both in the shape's frame. Bounded shapes draw
/// all of themselves and ignore it.
struct DrawWindow {
  Vec3 centre = Vec3::Zero();  ///< m
  double half_size = 1.0;      ///< m
};

/// Edges of the polygon that stands for a cylinder's circle in surface().
inline constexpr int kCircleSegments = 48;

class Shape {
 public:
  virtual ~Shape() = default;
  /// Signed distance and outward normal for a point p in the shape's frame. Must not allocate.
  virtual SurfacePoint closest(const Vec3& p) const = 0;
  virtual Bounds bounds() const = 0;
  virtual std::string_view kind() const = 0;
  /// Triangles of the surface for drawing (not for contact; see the header comment).
  virtual Triangulation surface(const DrawWindow& window) const = 0;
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
/// Triangle surface; vertices and index triples (std::invalid_argument for bad indices, no
/// triangles or windings that disagree).
std::unique_ptr<Shape> make_mesh(std::vector<Vec3> vertices,
                                 std::vector<std::array<std::size_t, 3>> triangles);
/// A mesh read from an STL, OFF or OBJ file (std::runtime_error naming the file on failure).
std::unique_ptr<Shape> read_mesh(const std::string& path, double scale = 1.0);

}  // namespace stalk::tool
