// The calibration pipeline (docs/theory.md §22): each stage is a study (study.h) in its own
// folder under the output, so an interrupted calibration run again resumes where it stopped.
//
//   1 screening  Plackett–Burman over every factor at its two levels (+ centre points); a
//                first-order model per response; doe::screen names the significant factors
//                (p < α for any response). keep_min … keep_max of them go on, by their largest
//                |t| over the responses; the rest stay at their `fixed` values.
//   2 ascent     From the screening's centre along −∇J of the first-order models, J the
//                objective of targets.h: the leading factor moves `step` coded units per step,
//                the others in proportion (doe::steepest_ascent). The path stops before the
//                first point whose inputs are outside their physical limits. The best step is
//                the one of least simulated J.
//   3 ccd        A central composite design on the carried factors, centred on the best step,
//                its ±1 at ± one step of the path (at least min_half_range of the screening's
//                half-range); a quadratic model per response with its ANOVA.
//   4 optimise   doe::optimise_targets on the quadratic models within the cube (or ±α).
//                With ccd.rounds = n > 1, stages 3–4 repeat: round r + 1 is centred on round
//                r's optimum, its half-ranges `shrink` times round r's (3-ccd-round2, ...).
//   5 confirm    The load cases at the optimum (and its replicates): the simulated errors.
// Without a screening every factor goes on and the ascent is skipped (it follows the
// screening's first-order model); without an ascent the design is centred on the screening
// ranges' centres with their half-ranges.
#pragma once

#include <atomic>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "calibrate/calibration.h"
#include "doe/optimise.h"
#include "doe/response_surface.h"
#include "doe/screening.h"
#include "study/study.h"

namespace stalk::calibrate {

struct StageResult {
  std::string name;  ///< screening, ascent, ccd, confirm
  std::filesystem::path folder;
  study::Study study;
  std::vector<study::RunRecord> records;
  std::vector<int> factors;         ///< indices into Calibration::factors, the study's columns
  Eigen::MatrixXd y;                ///< points × responses (replicate means; NaN: no value)
  std::vector<double> objective;    ///< per point
  std::vector<std::string> status;  ///< per point: finished, or why not
  bool is_run = false;

  int n_points() const { return static_cast<int>(y.rows()); }
  /// The folder of the run of a point in a load case (its first replicate).
  std::filesystem::path run_folder(int point, int load_case) const;
};

/// One central composite design of the pipeline with its models and their optimum.
struct CcdRound {
  StageResult stage;
  std::vector<doe::Factor> coding;
  std::vector<doe::SurfaceFit> fits;
  doe::Optimum optimum;
};

struct CalibrationResult {
  StageResult screening, ascent, ccd, confirm;
  std::vector<doe::SurfaceFit> screening_fits;  ///< per response, first order
  std::vector<doe::Screening> screenings;       ///< per response
  std::vector<int> kept;                        ///< carried factors, by rank
  std::vector<std::string> kept_because;        ///< per kept factor
  Eigen::VectorXd direction;                    ///< ascent slope (coded, carried factors)
  int best_step = 0;
  std::vector<doe::Factor> ccd_coding;    ///< per carried factor, actual units
  std::vector<doe::SurfaceFit> ccd_fits;  ///< per response, quadratic
  doe::Optimum optimum;                   ///< coded in ccd_coding
  std::vector<CcdRound> earlier_rounds;   ///< the designs before the last (ccd.rounds > 1)
  std::vector<double> parameters;         ///< every factor's calibrated value
  std::vector<double> confirmed;          ///< per response, simulated at the optimum
  std::vector<std::string> notes;         ///< what the pipeline decided and why
};

struct CalibrationControl {
  const std::atomic<bool>* interrupt = nullptr;
  std::function<void(const std::string& stage, int runs)> on_stage;
  std::function<void(const study::RunRecord&, int done, int total)> on_run;
};

/// Runs every stage into `out` (stages' folders 1-screening … 5-confirm); throws
/// std::runtime_error when interrupted (run it again to resume) or when a stage has too few
/// finished runs to fit its model.
CalibrationResult run_calibration(const Calibration& cal, const material::Library& library,
                                  const std::filesystem::path& out,
                                  const CalibrationControl& control);

}  // namespace stalk::calibrate
