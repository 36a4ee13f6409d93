// Where the model disagrees with the measurements (docs/theory.md §23.2): one row per load case
// and measured quantity, with the gap in units of its uncertainty and multiple-comparison
// control over the table.
//
//   e   = (y − ȳ)/ȳ                          relative error of the simulated y
//   SE  = √(s²/n + s_y²/n_y + s_d²)          s, n of the replicates; s_y, n_y of the model's
//                                            replicates (0 for a deterministic model); s_d
//                                            the model's resolution SD (known; 0: none)
//   z   = (y − ȳ)/SE,   p = 2 P(t_ν > |z|)   (Student's t: s is estimated from n replicates)
//   ν   = (a + b + s_d²)²/(a²/(n − 1) + b²/(n_y − 1)), a = s²/n, b = s_y²/n_y (Welch–Satterthwaite;
//         Welch 1947, Biometrika 34: 28–35); a term whose SD is known (assumed, one
//         replicate, or s_d) adds no uncertainty of its own, and ν = ∞ when neither has one: p
//         normal
//   q   = Φ⁻¹(1 − p/2), the normal score of z: the |z| a normal row of the same p would have
//         (= |z| for ν = ∞); χ²_t = Σ q² is the χ² the tests of §23.5 take, since with n = 4,
//         E z² = ν/(ν − 2) = 3 and Σ z² against χ²_N would call a right model wrong
//   Benjamini–Hochberg q over the m rows with a p: q_(i) = min_{j ≥ i} m p_(j)/j (FDR);
//   Holm: p_(i) → max_{j ≤ i} min(1, (m − j + 1) p_(j)) (family-wise).
// The resolution shifts d_i (s_d = |d_i|) are one direction across the rows when `joint`
// (theory §23.2): the rows' covariance is C = diag(SE⁰²) + d dᵀ, SE⁰ the SE without s_d, of
// which the table's SE is the diagonal. Every χ² over several rows is then taken in the
// whitened frame w = (I − c ĥ ĥᵀ) z⁰, z⁰_i = (y_i − ȳ_i)/SE⁰_i, h_i = d_i/SE⁰_i,
// c = 1 − 1/√(1 + |h|²), for which wᵀw = Δᵀ C⁻¹ Δ, Δ = y − ȳ (Sherman–Morrison): only the
// part of the gap along the particle size's direction is discounted. χ²_t = Σ q(w_i, ν⁰_i)²,
// each whitened component's normal score for its row's Welch ν without s_d. A row with a shift
// but no SE⁰ left (an SD of 0) stays out of h: an independent row of SE |d|.
// A row is flagged when its controlled value is below α. A quantity the source gives without
// an SD has no z unless the diagnosis assumes a coefficient of variation (`assumed_cv`); the
// table says which.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace stalk::diagnose {

struct GapRow {
  int load_case = 0;      ///< index in the diagnosis' load cases
  std::string case_name;  ///< the dataset's load case
  std::string name;       ///< quantity
  std::string phase;      ///< elastic, pre-peak, post-peak, result
  std::string unit;       ///< SI symbol
  bool held_out = false;
  double measured = 0.0, measured_sd = 0.0;  ///< SD NaN when not given
  int n = 0;
  bool sd_assumed = false;  ///< the SD is assumed_cv · |mean|
  double simulated = 0.0, simulated_sd = 0.0;
  int n_simulated = 1;
  double resolution_shift = 0.0;  ///< d: the particle size's unabsorbed change, s_d = |d| (§23.2)
  bool resolution_joint = false;  ///< the rows' shifts are one direction (rank-one covariance)
  double se = 0.0;                ///< the SE above (NaN without an SD)
  double dof = std::numeric_limits<double>::infinity();  ///< ν above (∞: the SE is known)
  double relative_error = 0.0, z = 0.0, p = 0.0, controlled = 0.0;
  bool flagged = false;
};

enum class Control { benjamini_hochberg, holm };

/// How the rows' resolution shifts enter a χ² over several rows: as one direction (C above)
/// or as independent known SDs.
enum class ResolutionCovariance { rank_one, diagonal };

/// Fills se, dof, relative_error, z, p of each row.
void score_rows(std::vector<GapRow>& rows);

/// Fills `controlled` (q or Holm's adjusted p) and `flagged` over the rows with a finite p.
void control_rows(std::vector<GapRow>& rows, Control control, double alpha);

/// The matrix W that whitens the rows listed in `which`: for v_i = (y_i − ȳ_i)/SE_i (any
/// change standardised by the table's SE), W v = (I − c ĥ ĥᵀ) z⁰ has unit covariance under
/// C above. The identity when no row listed has a joint shift.
Eigen::MatrixXd whitening(const std::vector<GapRow>& rows, const std::vector<int>& which);

/// The rows with held_out == `held_out` and a finite z.
std::vector<int> scored_rows(const std::vector<GapRow>& rows, bool held_out);

/// |W z|² over the rows (finite z; Σ z² without joint shifts), and their count.
double chi_square(const std::vector<GapRow>& rows, bool held_out, int& n);

/// The same of the rows' normal scores: Σ q² of their z for their ν, or with joint shifts of
/// the whitened components w_i for each row's ν without s_d.
double chi_square_t(const std::vector<GapRow>& rows, bool held_out);

/// q = Φ⁻¹(1 − p/2) with p = 2 P(t_ν > |z|); |z| itself for ν = ∞ (or ν ≤ 0); where the tail
/// underflows, the score of the least positive double (38.6).
double normal_score(double z, double dof);

/// P(χ²_ν > x).
double chi_square_tail(double x, double dof);

/// AICc = χ² + 2k + 2k(k + 1)/(n − k − 1) (NaN when n ≤ k + 1) and BIC = χ² + k ln n of a
/// Gaussian likelihood with known SEs (the constant dropped).
double aicc(double chi2, int k, int n);
double bic(double chi2, int k, int n);

/// The share of the gap above the replicate-scatter floor that a change closed:
/// (χ²_before − χ²_after)/(χ²_before − n), n the expected χ² of scatter alone; NaN when the
/// gap before is within the floor.
double closure(double chi2_before, double chi2_after, int n);

}  // namespace stalk::diagnose
