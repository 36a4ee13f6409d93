#include "specimen/section_properties.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace stalk::specimen {

using std::numbers::pi;

double hollow_circle_second_moment(double d1, double wall) {
  const double d2 = std::max(0.0, d1 - 2.0 * wall);
  return pi * (std::pow(d1, 4) - std::pow(d2, 4)) / 64.0;
}

double hollow_circle_area(double d1, double wall) {
  const double d2 = std::max(0.0, d1 - 2.0 * wall);
  return pi * (d1 * d1 - d2 * d2) / 4.0;
}

double hollow_ellipse_second_moment(double a, double b, double wall) {
  const double ai = std::max(0.0, a - wall), bi = std::max(0.0, b - wall);
  return pi * (a * b * b * b - ai * bi * bi * bi) / 4.0;
}

SectionProperties section_properties(const Specimen& s, int station) {
  SectionProperties p;
  const auto& ps = s.particles;
  p.station = station;
  p.z = s.station_z(station);
  const int node = s.station_node[station];
  p.kind = node < 0 ? store::SectionKind::internode : store::SectionKind::node;
  const auto& layers = node < 0 ? s.spec.layers : s.spec.nodes[node].layers;
  int rings = 0;
  for (const auto& l : layers)
    rings += l.rings;
  const double scale = s.spec.outline.scale_at(p.z, s.spec.length);
  p.outer_diameter_x = s.spec.outline.diameter_x * scale;
  p.outer_diameter_y = s.spec.outline.diameter_y * scale;
  p.is_filled = node >= 0 && s.spec.nodes[node].diaphragm.has_value();
  const double a = p.outer_diameter_x / 2, b = p.outer_diameter_y / 2;
  p.wall = p.is_filled ? std::min(a, b) : 2.0 * s.spec.particle_radius * rings;
  p.wall = std::min(p.wall, std::min(a, b));
  if (s.spec.outline.shape == Shape::circle) {
    p.area_nominal = hollow_circle_area(p.outer_diameter_x, p.wall);
    p.second_moment_nominal = hollow_circle_second_moment(p.outer_diameter_x, p.wall);
  } else {
    p.area_nominal = pi * (a * b - (a - p.wall) * (b - p.wall));
    p.second_moment_nominal = hollow_ellipse_second_moment(a, b, p.wall);
  }
  double sum_ay = 0.0;
  for (std::size_t k = 0; k < ps.size(); ++k)
    if (ps.station[k] == station) {
      const double area = pi * ps.radius[k] * ps.radius[k];
      ++p.n_particles;
      p.area_model += area;
      sum_ay += area * ps.position[k].y();
    }
  const double y_bar = p.area_model > 0 ? sum_ay / p.area_model : 0.0;
  for (std::size_t k = 0; k < ps.size(); ++k)
    if (ps.station[k] == station) {
      const double r = ps.radius[k], dy = ps.position[k].y() - y_bar;
      p.second_moment_model += pi * std::pow(r, 4) / 4.0 + pi * r * r * dy * dy;
    }
  return p;
}

}  // namespace stalk::specimen
