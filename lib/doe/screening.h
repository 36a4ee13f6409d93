// Which factors of a two-level screening design (Plackett–Burman, a fraction) are active.
//
// From the first-order fit (response_surface.h) of the coded runs, with β_j the coefficient of
// factor j: the effect c_j = 2 β_j (the mean response at +1 minus that at −1 of an orthogonal
// ±1 column). Two tests:
//   anova: t_j = β_j / se_j from the fit, Student's t with the residual's n − p degrees of freedom
//          (needs a residual: more runs than terms, as centre points give);
//   lenth: Lenth's pseudo standard error (Lenth 1989, Technometrics 31, 469), for saturated
//          designs: s0 = 1.5 median_j |c_j|, PSE = 1.5 median { |c_j| : |c_j| < 2.5 s0 },
//          t_j = c_j / PSE with d = m/3 degrees of freedom (m effects);
//   auto:  anova when the residual has at least 3 degrees of freedom, else lenth.
// A factor is significant when its two-sided p = 2 P(T_d > |t_j|) < α. Effects are listed by
// |t| descending (the order of a Pareto chart); t_critical is the t_{1−α/2, d} line drawn on it.
#pragma once

#include <string>
#include <vector>

#include "doe/response_surface.h"

namespace stalk::doe {

enum class ScreenMethod { automatic, anova, lenth };

struct Effect {
  int factor = 0;  ///< column of the design
  double coefficient = 0.0, effect = 0.0, t = 0.0, p = 1.0;
  bool is_significant = false;
};

struct Screening {
  ScreenMethod method = ScreenMethod::anova;  ///< the one used (never automatic)
  double alpha = 0.05;
  double df = 0.0;              ///< of the t reference distribution
  double t_critical = 0.0;      ///< t_{1−α/2, df}
  double pse = 0.0;             ///< Lenth's PSE (lenth only)
  std::vector<Effect> effects;  ///< by |t| descending
};

/// Lenth's pseudo standard error of the effects (needs at least one non-zero effect).
double lenth_pse(const std::vector<double>& effects);

/// The test of every linear term of a first-order fit (every factor's power-1 term must be in
/// the fit; std::invalid_argument otherwise, or for anova without a residual).
Screening screen(const SurfaceFit& fit, int n_factors, double alpha, ScreenMethod method);

}  // namespace stalk::doe
