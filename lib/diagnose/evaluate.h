// Reading a diagnosis' model runs (internal to lib/diagnose): the model of each load case, the
// base parameters' values, the overrides of a point (parameters on a log scale and an effect at
// a strength), and the gap rows of a point's runs.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "diagnose/diagnosis.h"
#include "diagnose/runner.h"
#include "loadcase/load_case.h"

namespace stalk::diagnose {

/// Per load case, per quantity: the values of a point's replicates.
using PointValues = std::vector<std::vector<std::vector<double>>>;

class Evaluator {
 public:
  Evaluator(const Diagnosis& d, const material::Library& library);

  const Diagnosis& diagnosis() const { return d_; }
  int n_cases() const { return static_cast<int>(d_.cases.size()); }
  std::size_t n_replicates() const { return n_rep_; }

  /// The absorbed parameters at p_j e^{x_j} (x empty: the base values) in load case c.
  std::vector<std::string> parameters(int c, const Eigen::VectorXd& x) const;
  /// Effect e (index in Diagnosis::effects) at strength s on top of `with` in load case c;
  /// nullopt where it does not apply or the model cannot be built with it (the reason in
  /// `why`). A curve transform adds nothing.
  std::optional<std::vector<std::string>> effect(int c, int e, double s,
                                                 const std::vector<std::string>& with,
                                                 std::string& why) const;

  /// Runs a point study into `folder` (check first); throws when interrupted.
  std::vector<study::RunRecord> run(const study::Study& s, const std::filesystem::path& folder,
                                    const DiagnosisControl& control,
                                    const std::string& stage) const;

  /// The values of every quantity in the runs of `point`, through a fixture compliance of
  /// strength `compliance` (0: none).
  /// `rederive`: the test's results derived again from curve.csv (as a transform does) rather
  /// than read from the summary.
  PointValues values(const study::Study& s, const std::vector<study::RunRecord>& records,
                     const std::filesystem::path& folder, int point, double compliance,
                     bool rederive = false) const;

  /// The gap rows (scored, not controlled) of a point's values.
  std::vector<GapRow> rows(const PointValues& v) const;

  /// Each row's resolution shift d (s_d = |d|), per load case and quantity (empty: none), from
  /// then on.
  void set_resolution(std::vector<std::vector<double>> shift) {
    resolution_shift_ = std::move(shift);
  }

  /// The index of the first replicate of `point` in load case c of a point study.
  std::size_t first_run(int point, int c) const {
    return (static_cast<std::size_t>(point) * d_.cases.size() + static_cast<std::size_t>(c)) *
           n_rep_;
  }
  /// The folder of the first replicate of `point` in load case c of a point study.
  std::filesystem::path run_folder(const std::filesystem::path& folder, int point, int c) const;

 private:
  std::vector<double> run_values(int c, const std::filesystem::path& dir,
                                 const nlohmann::json& summary, double compliance,
                                 bool rederive) const;

  const Diagnosis& d_;
  const material::Library& library_;
  std::vector<loadcase::LoadCase> cases_;
  std::size_t n_rep_ = 1;
  std::vector<std::vector<double>> base_values_;       ///< per case, per absorbed parameter
  std::vector<std::vector<std::string>> base_units_;   ///< their SI unit symbols
  std::vector<std::vector<double>> resolution_shift_;  ///< per case, per quantity
};

/// χ², AICc, BIC and the closures against `base` (nullptr: none) of a model's rows.
void finish_gap(ModelGap& g, const ModelGap* base);

/// (mean of a row's quantity in v) − the row's simulated value, per row of `rows` listed in
/// `which`, divided by scale · SE; NaN where v has no value.
Eigen::VectorXd standardised_change(const std::vector<GapRow>& rows, const std::vector<int>& which,
                                    const std::vector<std::size_t>& quantity, const PointValues& v,
                                    double scale);

/// The same between two points' values: (mean in v − mean in v0)/(scale · SE).
Eigen::VectorXd standardised_difference(const std::vector<GapRow>& rows,
                                        const std::vector<int>& which,
                                        const std::vector<std::size_t>& quantity,
                                        const PointValues& v, const PointValues& v0, double scale);

/// A run whose curve can be read: finished, or diverged after its bonds broke (the fragments
/// thrown apart by the energy the bonds release: its curve up to then stands).
bool is_usable(const study::RunRecord& rec);

/// The rows a linear model is formed over: the calibration rows (not held out) with a finite z.
std::vector<int> fitted_rows(const std::vector<GapRow>& rows);

/// r_i = (measured − simulated)/SE of the rows listed in `which`.
Eigen::VectorXd standardised_residual(const std::vector<GapRow>& rows,
                                      const std::vector<int>& which);

/// The index of each row's quantity within its load case.
std::vector<std::size_t> quantity_indices(const std::vector<GapRow>& rows, int n_cases);

/// The resolution shift d of every row (theory §23.2; its SD s_d = |d|), per load case and
/// quantity: of the change from `base` to `scaled` (the model with its particles × k) over the
/// fitted rows `which`, standardised by their SEs without it, what the columns of `jac` (the
/// absorbed parameters' sensitivities over `which`, same units) cannot take up within the rank
/// rule of the attribution (σ ≥ 1/ln 3), back in the row's units and with its sign. A row of
/// `held` (the held-out rows with an SD; `jac_held` their sensitivities) keeps its change less
/// what the parameter change δ = J⁺ (the fitted rows' change) that takes it up moves the row
/// by: the change left once the calibration rows are recalibrated. Any other row (without an
/// SD) keeps the whole change y(k r) − y(r). A row without a value in either point takes no
/// part in the projection and gets 0 (with a note when it has an SD).
std::vector<std::vector<double>> resolution_shift(
    const Diagnosis& d, const std::vector<GapRow>& rows, const std::vector<int>& which,
    const Eigen::MatrixXd& jac, const std::vector<int>& held, const Eigen::MatrixXd& jac_held,
    const PointValues& base, const PointValues& scaled, std::vector<std::string>& notes);

}  // namespace stalk::diagnose
