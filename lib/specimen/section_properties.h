// Cross-section area and second moment of area: of the particle model at one station, and of
// the nominal section it stands for.
//
// Model (the plane through the station's centres):  A = Σ π r²,
//     I_x = Σ (π r⁴ / 4 + π r² (y − ȳ)²)   (bending about x, load along y).
// Nominal hollow circle of outer diameter d1 and wall ω (DESIGN §8, Gao et al. 2024 Eq. 1):
//     I = π (d1⁴ − (d1 − 2ω)⁴) / 64,   A = π (d1² − (d1 − 2ω)²) / 4.
// Nominal hollow ellipse with semi-axes a (x), b (y):
//     I_x = π (a b³ − (a − ω)(b − ω)³) / 4,   A = π (a b − (a − ω)(b − ω)).
// The wall ω is the ring count times the particle diameter; a filled diaphragm is solid.
#pragma once

#include "specimen/specimen.h"

namespace stalk::specimen {

struct SectionProperties {
  int station = 0;
  double z = 0.0;
  store::SectionKind kind = store::SectionKind::internode;
  int n_particles = 0;
  double outer_diameter_x = 0.0;
  double outer_diameter_y = 0.0;
  double wall = 0.0;  ///< ω (m)
  bool is_filled = false;
  double area_model = 0.0;
  double area_nominal = 0.0;
  double second_moment_model = 0.0;
  double second_moment_nominal = 0.0;
};

double hollow_circle_second_moment(double outer_diameter, double wall);
double hollow_circle_area(double outer_diameter, double wall);
double hollow_ellipse_second_moment(double a, double b, double wall);

SectionProperties section_properties(const Specimen& s, int station);

}  // namespace stalk::specimen
