// Geometry of built specimens against the construction rules of DESIGN §4.
#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include "specimen/cross_section.h"
#include "support.h"

using namespace stalk;

namespace {

double ellipse_level(const base::Vec3& p, double a, double b) {
  return std::hypot(p.x() / a, p.y() / b);
}

void check_no_overlap(const specimen::Specimen& s) {
  const auto& P = s.particles;
  double worst = 1e300;
  for (std::size_t i = 0; i < P.size(); ++i)
    for (std::size_t j = i + 1; j < P.size(); ++j)
      worst = std::min(worst, (P.position[i] - P.position[j]).norm() - P.radius[i] - P.radius[j]);
  INFO("smallest gap between particles " << worst);
  CHECK(worst >= -1e-15);
}

}  // namespace

TEST_CASE("default specimen: stations, rings and outline follow the construction", "[geometry]") {
  const auto s = test::build_document(test::specimen_document("tomato_shear_80mm.yaml"));
  const auto& P = s.particles;
  const double r = 0.75e-3, D = 10e-3;
  REQUIRE(s.n_stations == static_cast<int>(std::floor(80e-3 / (2 * r) + 1e-9)) + 1);

  std::map<std::pair<int, int>, int> per_ring;  // (station, ring) -> count
  for (std::size_t k = 0; k < P.size(); ++k) {
    const double radial = P.position[k].head<2>().norm();
    CHECK(radial + P.radius[k] <= D / 2 * (1 + 1e-12));  // inside the outline
    CHECK(P.position[k].z() == Approx(2 * r * P.station[k]).margin(1e-15));
    STALK_CHECK_REL(radial, D / 2 - specimen::ring_depth(r, P.ring[k]), 1e-12);
    ++per_ring[{P.station[k], P.ring[k]}];
  }
  for (const auto& [key, count] : per_ring) {
    const double rho = D / 2 - specimen::ring_depth(r, key.second);
    CHECK(count == static_cast<int>(std::floor(std::numbers::pi / std::asin(r / rho))));
  }
  // Internode: rings at 4.25 and 2.75 mm hold 17 and 11; the node adds one at 1.25 mm with 4.
  std::map<int, int> per_station;
  for (std::size_t k = 0; k < P.size(); ++k)
    ++per_station[P.station[k]];
  for (const auto& [st, count] : per_station)
    CHECK(count == (s.station_node[st] >= 0 ? 17 + 11 + 4 : 17 + 11));
  int node_stations = 0;
  for (int st = 0; st < s.n_stations; ++st)
    node_stations += s.station_node[st] >= 0;
  CHECK(node_stations == 4);  // z = 18, 19.5, 21, 22.5 mm lie within 20 ± 3 mm

  // The hollow centre is empty: nothing inside the innermost ring's inner edge.
  for (std::size_t k = 0; k < P.size(); ++k) {
    const int rings = s.station_node[P.station[k]] >= 0 ? 3 : 2;
    CHECK(P.position[k].head<2>().norm() - r >= D / 2 - 2 * r * rings - 1e-12);
  }
  check_no_overlap(s);
}

TEST_CASE("elliptic tapered specimen with a diaphragm stays inside its outline", "[geometry]") {
  const auto s = test::build_document(test::test_document("elliptic_tapered.yaml"));
  const auto& P = s.particles;
  const double r = 0.5e-3;
  std::map<int, int> per_station;
  std::map<int, double> hole;  // station -> radius of the empty disk at the centre
  std::map<int, int> diaphragm;
  const auto diaphragm_layer =
      std::find(s.layer_names.begin(), s.layer_names.end(), "diaphragm") - s.layer_names.begin();
  for (std::size_t k = 0; k < P.size(); ++k) {
    const double scale = s.spec.outline.scale_at(P.position[k].z(), s.spec.length);
    const double a = 4.5e-3 * scale, b = 3.5e-3 * scale;
    // Inside: the centre lies inside the outline, at least r from it.
    CHECK(ellipse_level(P.position[k], a, b) < 1);
    CHECK(test::distance_to_ellipse(P.position[k].head<2>(), a, b) >= r * (1 - 1e-9));
    ++per_station[P.station[k]];
    diaphragm[P.station[k]] += P.layer[k] == diaphragm_layer;
    const double gap = P.position[k].head<2>().norm() - r;
    hole[P.station[k]] = hole.count(P.station[k]) ? std::min(hole[P.station[k]], gap) : gap;
  }
  int node_stations = 0;
  for (int st = 0; st < s.n_stations; ++st) {
    if (s.station_node[st] < 0) {
      // Hollow: the cavity reaches the innermost ring's inner edge (minor semi-axis − wall).
      const double b = 3.5e-3 * s.spec.outline.scale_at(s.station_z(st), s.spec.length);
      CHECK(hole[st] >= b - 2 * r * 2 - 1e-12);
      continue;
    }
    ++node_stations;
    CHECK(hole[st] < r);        // the diaphragm leaves no room for another particle at the centre
    CHECK(diaphragm[st] >= 1);  // the diaphragm added particles to the wall rings
  }
  CHECK(node_stations == 3);
  // Taper: the far end holds fewer particles than the near end.
  CHECK(per_station[s.n_stations - 1] < per_station[0]);
  check_no_overlap(s);
}

TEST_CASE("a diaphragm closes the cavity of a circular node and bonds to the wall", "[geometry]") {
  // A 20 mm stalk whose node keeps a wide cavity after its two rings.
  const auto s = test::build_document(test::specimen_document(
      "tomato_shear_80mm.yaml", {"outline.diameter=20 mm",
                                 "nodes[0].layers=[{name: bast, material: tomato_bast, rings: 1}, "
                                 "{name: node, material: tomato_node, rings: 1}]",
                                 "nodes[0].diaphragm=tomato_node"}));
  const auto& ps = s.particles;
  const double r = 0.75e-3, inner = 10e-3 - 3 * r;  // centre radius of the innermost ring
  check_no_overlap(s);
  for (int st = 0; st < s.n_stations; ++st) {
    INFO("station " << st);
    CHECK(test::components_in_station(s, st) == 1);  // one bonded piece per cross-section
    if (s.station_node[st] < 0) continue;
    // Filled: no point inside the innermost ring is 2r clear of every centre, so no further
    // particle would fit anywhere in the cavity.
    double widest = 0.0;
    for (double x = -inner; x <= inner; x += 0.1e-3)
      for (double y = -inner; y <= inner; y += 0.1e-3) {
        if (std::hypot(x, y) > inner) continue;
        double nearest = 1e300;
        for (std::size_t k = 0; k < ps.size(); ++k)
          if (ps.station[k] == st)
            nearest = std::min(nearest, std::hypot(ps.position[k].x() - x, ps.position[k].y() - y));
        widest = std::max(widest, nearest);
      }
    CHECK(widest < 2 * r);
  }
}

TEST_CASE("a bowed specimen is the straight one with its sections moved along x", "[geometry]") {
  // bow e: each section is shifted by e sin(π z / L), a half wave, zero at the ends.
  const auto straight = test::build_document(test::specimen_document("tomato_shear_80mm.yaml"));
  const auto bowed =
      test::build_document(test::specimen_document("tomato_shear_80mm.yaml", {"outline.bow=2 mm"}));
  const auto &S = straight.particles, &B = bowed.particles;
  REQUIRE(B.size() == S.size());
  const double e = 2e-3, L = 80e-3;
  double largest = 0.0;
  for (std::size_t k = 0; k < S.size(); ++k) {
    const double z = S.position[k].z();
    CHECK(B.position[k].x() ==
          Approx(S.position[k].x() + e * std::sin(std::numbers::pi * z / L)).margin(1e-15));
    CHECK(B.position[k].y() == S.position[k].y());
    CHECK(B.position[k].z() == z);
    largest = std::max(largest, B.position[k].x() - S.position[k].x());
  }
  CHECK(largest == Approx(e).epsilon(1e-3));  // the middle station, z = 39 or 40.5 mm
  // Neighbours within a section keep their distance and consecutive stations stay 2r apart
  // along z: for this circle (r_c = 1.2 r) the same bonds form, and no two spheres overlap.
  REQUIRE(bowed.bonds.size() == straight.bonds.size());
  for (std::size_t k = 0; k < straight.bonds.size(); ++k) {
    CHECK(bowed.bonds.i[k] == straight.bonds.i[k]);
    CHECK(bowed.bonds.j[k] == straight.bonds.j[k]);
  }
  check_no_overlap(bowed);
}
