// The truth model of a blind test and its specimens (docs/theory.md §24.1), shared by the
// truth datasets (truth.cpp) and the truths' strength scales (truth_scales.cpp); not a public
// interface.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "base/splitmix.h"
#include "diagnose/blind.h"
#include "diagnose/effects.h"
#include "diagnose/features.h"

namespace stalk::diagnose::truth_detail {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
/// The null calibration set has this many times a dataset's specimens: the base model's
/// calibration and the replicate SDs of the levels both come from it.
inline constexpr int kCalibrationFactor = 2;

/// splitmix64 of a golden-ratio combination of a and b: independent seeds for every dataset,
/// load case and specimen.
inline std::uint64_t mix(std::uint64_t a, std::uint64_t b) {
  return base::splitmix64(a * 0x9e3779b97f4a7c15ULL + b +
                          (0x632be59bd9b4e019ULL - 0x9e3779b97f4a7c15ULL));
}

/// The truth model: the diagnosis' base model with the truth's overrides, one run per point.
struct TruthModel {
  Diagnosis d;
  std::vector<double> diameter;  ///< per load case, D₀ (m)
  std::vector<double> stop;      ///< per load case, the machine's stop displacement (m, 0: none)
  std::vector<double> bow;       ///< per load case, e₀ (m; read only with truth.bow_sd > 0)
  /// Per load case, the value and SI unit of each of kStiffnessKeys then kStrengthKeys.
  std::vector<std::vector<std::pair<double, std::string>>> bonds;
  /// The mean moisture content over the calibration load cases' specimens (NaN: none given).
  double reference_moisture = kNaN;
};

/// One tested specimen of a dataset: its own diameter, bond stiffness and strength (a factor
/// on the model's), bond-stiffness scatter seed and seating toe, the seed of its noise, and
/// its own moisture and bow where the truth scatters them.
struct Specimen {
  int c = 0;
  double diameter = 0.0, toe = 0.0, stiffness = 1.0, strength = 1.0;
  double moisture = kNaN;  ///< wet basis (NaN: the truth gives none)
  double bow = kNaN;       ///< m (NaN: the model's)
  std::uint64_t scatter_seed = 0, noise_seed = 0;
};

TruthModel truth_model(const BlindTest& b, const material::Library& library);

Specimen specimen_of(const BlindTest& b, const TruthModel& t, std::uint64_t seed, int c, int i);

std::vector<std::string> specimen_overrides(const BlindTest& b, const TruthModel& t,
                                            const Specimen& s);

/// The overrides of effect `e` at strength s on the truth model of load case c with `with`
/// (empty for a curve transform, or where it does not apply). The bonds follow `moisture`, the
/// specimen's own content, or else the load case's mean (the moisture effect).
std::vector<std::string> truth_effect(const BlindTest& b, const TruthModel& t,
                                      const material::Library& library, const EffectInfo* e,
                                      double s, int c, const std::vector<std::string>& with,
                                      double moisture = kNaN);

/// s, or the nearest strength the truth model builds with: up by × 1.5 (a Weibull scatter below
/// a CV of 1.3 % has a modulus above the schema's 100), then down by ÷ 1.5 (a taper that leaves
/// no room for the wall's rings), within 0.9 of the range.
double buildable(const BlindTest& b, const TruthModel& t, const material::Library& library,
                 const EffectInfo* e, double s);

/// The features the diagnosis compares: its `features`, else every one.
std::vector<int> compared_features(const BlindTest& b);

/// Features of a run's recorded curve (NaN where the run left none).
FeatureValues run_features(const std::filesystem::path& dir, const BlindTest& b,
                           const TruthModel& t, int c, double compliance, const Specimen* s);

/// Writes a dataset of the truth's runs: per load case, metadata.yaml and one recorded curve
/// per specimen (`run_dir(i, c)` the folder of specimen i's run in load case c).
void write_dataset(const BlindTest& b, const TruthModel& t, const std::filesystem::path& folder,
                   const std::string& name, int n_spec, std::uint64_t seed, double compliance,
                   const std::function<std::filesystem::path(int, int)>& run_dir);

/// Each truth effect's strength at each level (theory §24.2; truth_scales.cpp).
std::vector<EffectScale> effect_scales(const BlindTest& b, const TruthModel& t,
                                       const material::Library& library,
                                       const std::filesystem::path& folder,
                                       const DiagnosisControl& control);

}  // namespace stalk::diagnose::truth_detail
