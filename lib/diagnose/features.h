// Features of one force–displacement curve, measured or simulated, as the gap diagnosis
// compares them (docs/theory.md §23). Rows k = 0 … n−1, δ_k increasing, F_k the force.
//
//   peak              p = loadcase::derive's peak row: F_peak = F_p, δ_peak = δ_p − δ₀.
//   initial stiffness k and intercept a: loadcase::derive's window fit (lo = 0.1, hi = 0.5 of
//                     F_peak by default).
//   toe               with toe compensation (ASTM D638 appendix X1, D695), the displacement
//                     origin is δ₀ = −a/k where the initial line meets zero force, when that
//                     lies after the first row and before the row m where F first reaches
//                     lo·F_peak; the curve before m is replaced by the line's triangle
//                     ½ F_m (δ_m − δ₀). Otherwise δ₀ = 0.
//   onset             the first row j ≤ p with F_j ≥ hi·F_peak at which the curve leaves the
//                     initial line by more than a tolerance: |F_j − (a + k δ_j)| > τ F_peak
//                     (τ = 0.05); onset_force = F_j (F_peak when no row leaves it).
//   failure row       q = the first row after p with F_q ≤ φ F_peak (φ = 0.3, the load cases'
//                     drop_to), else the last row.
//   work to peak      W(p);  work to failure W(q)   (trapezoidal ∫F dδ from the first row,
//                     or from δ₀ with the toe's triangle).
//   post-peak slope   least-squares slope of F on δ over rows p … q; absent (NaN) with fewer
//                     than 3 rows there.
//   residual force    F_{n−1}, absent when the peak is the last row (no post-peak part).
//   load drops        loadcase::derive's count (drop fraction f = 0.1 of the running peak).
// Every feature is SI (N, m, N/m, J). An absent feature is NaN and is counted as absent, never
// dropped silently.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace stalk::diagnose {

/// The curve features, in the order of kFeatureNames.
enum Feature {
  initial_stiffness,
  onset_force,
  peak_force,
  peak_displacement,
  work_to_peak,
  work_to_failure,
  post_peak_slope,
  residual_force,
  load_drops,
  n_features
};

struct FeatureInfo {
  const char* name;   ///< as datasets and reports name it
  const char* unit;   ///< SI symbol
  const char* phase;  ///< elastic, pre-peak, post-peak
};

inline constexpr std::array<FeatureInfo, n_features> kFeatures{{
    {"initial_stiffness", "N/m", "elastic"},
    {"onset_force", "N", "elastic"},
    {"peak_force", "N", "pre-peak"},
    {"peak_displacement", "m", "pre-peak"},
    {"work_to_peak", "J", "pre-peak"},
    {"work_to_failure", "J", "post-peak"},
    {"post_peak_slope", "N/m", "post-peak"},
    {"residual_force", "N", "post-peak"},
    {"load_drops", "", "post-peak"},
}};

/// The index of a feature by name, or -1.
int feature_index(const std::string& name);

struct FeatureOptions {
  double window_low = 0.1, window_high = 0.5;  ///< stiffness window, fractions of F_peak
  double onset_tolerance = 0.05;               ///< τ, fraction of F_peak
  double failure_fraction = 0.3;               ///< φ, fraction of F_peak
  double drop_fraction = 0.1;                  ///< f, fraction of the running peak
  bool toe_compensation = true;                ///< the origin at the initial line's zero force
};

using FeatureValues = std::array<double, n_features>;

/// The features of a curve (δ increasing, at least 2 rows); std::invalid_argument otherwise.
FeatureValues curve_features(const std::vector<double>& displacement,
                             const std::vector<double>& force, const FeatureOptions& options = {});

/// Mean, sample SD (n − 1) and count of the finite values.
struct Stats {
  double mean = 0.0, sd = 0.0;
  int n = 0;
};
Stats stats(const std::vector<double>& values);

}  // namespace stalk::diagnose
