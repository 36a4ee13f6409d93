// Derived results of a load test: what the force–displacement curve (curve.h) says about the
// specimen. docs/theory.md, "Derived results of a load test", states the same rules with sources.
//
// Rows k = 0 … n−1 of a Curve, δ_k its displacement, F_k its force.
//
// Common to every load case (derive):
//   peak           p = the first row with F_p = max_k F_k; F_peak = F_p, δ_peak = δ_p.
//   initial stiffness k: least-squares line F = a + k δ through the rows of the rising part whose
//                  force lies in the window [lo·F_peak, hi·F_peak] (lo = 0.1, hi = 0.5 by default).
//                  The rising part is rows 0 … min(p, q − 1), q the first row with F_q > hi·F_peak,
//                  so a load drop before the peak does not bring its softened branch into the
//                  fit. With fewer than 3 rows in the window (or all at one displacement) the
//                  line is fitted through all rows 0 … p instead (source from_start); with fewer
//                  than 2 rows there, all at one displacement, or F_peak ≤ 0, there is no line
//                  (source none, k = a = R² = 0).
//                  With x̄, ȳ the means over the m fitted rows,
//                      Sxx = Σ (δ − x̄)²,  Sxy = Σ (δ − x̄)(F − ȳ),  Syy = Σ (F − ȳ)²,
//                      k = Sxy / Sxx,  a = ȳ − k x̄,
//                      R² = 1 − Σ (F − a − k δ)² / Syy  (1 if Syy = 0).
//   work           W(j) = Σ_{k=1…j} ½ (F_k + F_{k−1}) (δ_k − δ_{k−1})  (trapezoidal ∫F dδ);
//                  work to peak W(p), total work W(n − 1).
//   final force    F_{n−1}, at δ_{n−1}.
//   quasi-static ratio  r_k = kinetic_k / |external_work_k| (0 where external_work_k = 0), at the
//                  peak row and at the last row.
//   load drops     P_k = max_{j≤k} F_j, the running peak, f the drop fraction (0.1 by default).
//                  A detector starts armed with M = F_0. Armed: M = max(M, F_k), and when
//                  M − F_k > f·P_k a drop is counted at row k and the detector disarms with
//                  V = F_k. Disarmed: V = min(V, F_k), and when F_k − V > f·P_k it re-arms with
//                  M = F_k. A drop is a fall by more than f·P from a local maximum; re-arming takes
//                  a rise by as much above the valley, so noise on a falling branch counts once.
//                  Near the preload P is small, so chatter there can count as drops.
//   broken bonds   broken_p and broken_{n−1}.
//
// Three-point bending (bend_results; Gao et al. 2024 Eq. (1)–(3); Gere & Timoshenko, Mechanics
// of Materials, simply supported beam with a central load), k the initial stiffness F/S against
// the midspan deflection S:
//   I  = π (d1⁴ − (d1 − 2ω)⁴) / 64             (ω = d1/2: the solid section π d1⁴/64)
//   EI = k L1³ / 48                             (flexural rigidity, whatever the section)
//   E  = k L1³ / (48 I),   G = E / (2 (1 + μ))
//   σ  = F_peak L1 (d1/2) / (4 I)               (bending strength: M_max = F L1/4 at c = d1/2)
// Tension and axial compression (axial_results), A the cross-section area, L0 the gauge length:
//   strength = F_peak / A,   modulus = k L0 / A,   strain at peak = δ_peak / L0.
// Shear (shear_results; the paper's test), b the stem diameter, A the sheared section, n_planes
// the number of sheared planes (1 or 2):
//   radial strain ε = δ / b (Δb/b),   strength = F_peak / (n_planes A),   ε_peak = δ_peak / b.
//
// Units are SI throughout: m, N, N/m, J, Pa, m⁴, N m²; strains and ratios are plain numbers.
// to_json takes the field names below as keys, in the same SI units and without unit suffixes
// (as the schema keys are); a FitSource is its name ("window", …), results nest their inputs
// under "setup", and Derived adds "n_load_drops".
// Invalid input (an empty curve, columns of unequal length, a displacement or force that is not
// finite, a window outside [0, 1], a non-positive length, area or diameter, a wall outside
// (0, d1/2], μ outside (−1, 0.5], n_planes other than 1 or 2) throws std::invalid_argument
// naming it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>

#include "loadcase/curve.h"

namespace stalk::loadcase {

/// Which rows the initial stiffness was fitted through.
enum class FitSource {
  window,      ///< the rising part within [lo, hi] of the peak force
  from_start,  ///< all rows from the start to the peak (too few rows in the window)
  none,        ///< no line could be fitted
};

struct DeriveOptions {
  double window_low = 0.1;     ///< lo, fraction of the peak force, 0 ≤ lo < hi
  double window_high = 0.5;    ///< hi, fraction of the peak force, hi ≤ 1
  double drop_fraction = 0.1;  ///< f, fraction of the running peak, 0 < f < 1
};

/// The least-squares line F = intercept + slope · δ of the initial stiffness.
struct LineFit {
  double slope = 0.0;      ///< k (N/m)
  double intercept = 0.0;  ///< a (N)
  double r_squared = 0.0;
  int n_points = 0;
  double window_low = 0.1;  ///< the window asked for, fractions of the peak force
  double window_high = 0.5;
  FitSource source = FitSource::none;
};

struct Derived {
  std::size_t n_rows = 0;
  std::size_t peak_row = 0;
  double peak_force = 0.0;         ///< N
  double peak_displacement = 0.0;  ///< m
  LineFit initial_stiffness;
  double work_to_peak = 0.0;        ///< J
  double total_work = 0.0;          ///< J
  double final_force = 0.0;         ///< N
  double final_displacement = 0.0;  ///< m
  double kinetic_ratio_at_peak = 0.0;
  double kinetic_ratio_at_end = 0.0;
  double drop_fraction = 0.1;
  std::vector<std::size_t> drop_rows;  ///< the row at which each load drop was counted
  std::int64_t broken_at_peak = 0;
  std::int64_t broken_at_end = 0;

  int n_load_drops() const { return static_cast<int>(drop_rows.size()); }
};

/// The results common to every load case. Throws std::invalid_argument for an empty curve,
/// columns of unequal length or options out of range.
Derived derive(const Curve& c, const DeriveOptions& options = {});

struct BendSetup {
  double span = 0.0;            ///< L1 (m), between the support axes
  double outer_diameter = 0.0;  ///< d1 (m)
  double wall = 0.0;            ///< ω (m), 0 < ω ≤ d1/2; d1/2 is the solid section
  double poisson_ratio = 0.2;   ///< μ, the paper's value for tomato stalk
};

struct BendResults {
  BendSetup setup;
  double stiffness = 0.0;          ///< k (N/m), the initial stiffness used
  double second_moment = 0.0;      ///< I (m⁴)
  double flexural_rigidity = 0.0;  ///< EI (N m²)
  double youngs_modulus = 0.0;     ///< E (Pa)
  double shear_modulus = 0.0;      ///< G (Pa)
  double strength = 0.0;           ///< σ (Pa)
};

BendResults bend_results(const Derived& d, const BendSetup& setup);

struct AxialSetup {
  double gauge_length = 0.0;  ///< L0 (m)
  double area = 0.0;          ///< A (m²), e.g. specimen::hollow_circle_area(d1, ω)
};

/// Tension or axial compression; F and δ positive in the loading sense.
struct AxialResults {
  AxialSetup setup;
  double stiffness = 0.0;       ///< k (N/m)
  double strength = 0.0;        ///< Pa
  double modulus = 0.0;         ///< Pa
  double strain_at_peak = 0.0;  ///< δ_peak / L0
};

AxialResults axial_results(const Derived& d, const AxialSetup& setup);

struct ShearSetup {
  double stem_diameter = 0.0;  ///< b (m)
  double area = 0.0;           ///< A (m²), one sheared section
  int n_planes = 1;            ///< sheared planes: 1 (blade on an anvil) or 2 (slotted support)
};

struct ShearResults {
  ShearSetup setup;
  double strength = 0.0;        ///< Pa
  double strain_at_peak = 0.0;  ///< ε_peak = δ_peak / b
};

ShearResults shear_results(const Derived& d, const ShearSetup& setup);

/// ε_k = δ_k / b for every row: the paper's abscissa of the shear curve.
std::vector<double> radial_strain(const Curve& c, double stem_diameter);

nlohmann::json to_json(const LineFit& f);
nlohmann::json to_json(const Derived& d);
nlohmann::json to_json(const BendResults& r);
nlohmann::json to_json(const AxialResults& r);
nlohmann::json to_json(const ShearResults& r);

}  // namespace stalk::loadcase
