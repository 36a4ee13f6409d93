// The blind test of the gap diagnosis (`stalk blind-test BLIND.yaml`, docs/theory.md §24):
// datasets made from truth models with one effect switched on at a known strength (or none, or
// one the diagnosis' library lacks), diagnosed without their labels, then scored.
//
//   name: tomato_blind
//   diagnosis: ../diagnoses/tomato_blind.yaml   # run on every dataset (its dataset replaced)
//   truth:                                      # how the truth differs from the diagnosis model
//     set: ["specimen.particle.radius=1.1 mm"]  # another particle size
//     specimens: 4                              # replicates per load case
//     diameter_cv: 0.03                         # specimen-to-specimen scatter
//     stiffness_scatter: 0.1                    # its bonds' stiffnesses ± 10 % about ...
//     stiffness_cv: 0.08                        # ... its own Sn, St (CV between specimens)
//     strength_cv: 0.08                         # its own σc, τc
//     noise: 0.003                              # force noise SD, a fraction of the peak
//     toe: 0.1 mm                               # mean seating toe
//     bow_sd: 0.1 mm                            # each specimen's own crookedness
//   effects: [fixture_compliance, weak_interface]   # truths in the diagnosis' library
//   outside: [taper]                                # truths the diagnosis' effects lack
//   levels: [1, 2, 4]                               # strengths, in replicate SDs of the
//                                                   # change recalibration cannot absorb
//   nulls: 4
//   seed: 1
//
// out/labels.json holds the truth of every dataset and out/labels.sha256 its hash, both written
// before the first diagnosis runs; the diagnoses read only out/datasets/Dnn. The scoring opens
// the labels after every diagnosis has finished, and refuses them if their hash has changed.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "config/document.h"
#include "diagnose/diagnosis.h"
#include "diagnose/runner.h"

namespace stalk::diagnose {

struct TruthSettings {
  std::vector<std::string> set;    ///< on top of the diagnosis' base model, every load case
  int specimens = 4;               ///< per load case
  double diameter_cv = 0.03;       ///< the specimens' diameters: D₀ (1 + cv ξ), ξ ~ N(0, 1)
  double stiffness_scatter = 0.1;  ///< specimen.bonds.scatter.stiffness_range of each specimen
  double stiffness_cv = 0.0;       ///< each specimen's Sn, St: the model's × (1 + cv ξ)
  double strength_cv = 0.0;        ///< each specimen's σc, τc: the model's × (1 + cv ξ)
  double noise = 0.003;            ///< SD of the force noise on every row, fraction of F_peak
  double toe = 0.0;         ///< mean seating toe t̄ (m); each specimen's t ~ U(t̄/2, 3t̄/2)
  double toe_force = 0.05;  ///< F_t of the toe, fraction of F_peak
  /// SD of the specimens' bow (m): each e = |e₀ + sd ξ|, at most e₀ + 3 sd, e₀ the model's.
  double bow_sd = 0.0;
  /// Per diagnosis load case, the mean and SD of the specimens' moisture content (empty: none).
  std::vector<double> moisture, moisture_sd;
  /// Steps of the absorbed parameters' refit that measures a level (theory §24.2; 0: the
  /// linear level alone).
  int refit = 0;
};

struct Targets {
  double min_level = 2.0;  ///< the targets count the effects at this level (SDs) or more
  double top1 = 0.8, top3 = 0.95, null_false_positive = 0.1, closure_ratio = 0.7;
  bool operator==(const Targets&) const = default;
};

struct BlindTest {
  std::string name, description;
  std::filesystem::path folder, diagnosis_file;
  /// The diagnosis file's bytes, read once: the model, the calibration and every dataset's
  /// diagnosis parse these (diagnosis_document), so an edit of the file during a run changes
  /// none of them, and diagnosis_sha256 is the hash of what ran.
  std::string diagnosis_text, diagnosis_sha256;
  Diagnosis model;  ///< the diagnosis file's model (read_diagnosis_model)
  TruthSettings truth;
  std::vector<const EffectInfo*> effects;  ///< truths in the diagnosis' effects
  std::vector<const EffectInfo*> outside;  ///< truths not in them
  std::vector<double> levels;
  int nulls = 0;
  std::uint64_t seed = 1;
  int workers = 0;
  Targets targets;
};

/// Reads a blind-test file and the diagnosis it names (nothing runs); InputError on bad input,
/// an `outside` effect the diagnosis has, or an `effects` one it lacks.
BlindTest read_blind_test(const config::Document& doc, const material::Library& library);

/// One dataset's truth, as labels.json keeps it.
struct TruthLabel {
  std::string id;      ///< D01, D02, ...: the order is shuffled by the seed
  std::string kind;    ///< effect, null or outside
  std::string effect;  ///< its name ("" for null)
  double level = 0.0;  ///< in replicate SDs, of what recalibration cannot absorb (theory §24.2)
  double strength = 0.0;
  bool clamped = false;  ///< the level asked for lay beyond the effect's range
  std::uint64_t seed = 0;
};

/// How a truth effect's strength is set (theory §24.2): the strength per replicate SD, linear,
/// from the linear level at the effect's reference strength (`row` the row with the largest
/// share of it); per level k, the linear level L reached by one run at s_lin = k · per_sd, and
/// the strength s = s_lin k / L (at most 0.9 of its range). With truth.refit, the levels after
/// the refit at the strengths tried from there (`tried`, `refitted`: per level, in order) set
/// the strength and the level instead.
struct EffectScale {
  std::string effect;
  double per_sd = 0.0;
  std::string row;                                ///< "tension peak_force"
  std::vector<double> linear, reached, strength;  ///< per level
  std::vector<bool> clamped;
  std::vector<double> level;  ///< per level: the labels' level
  std::vector<std::vector<double>> tried, refitted;
};

/// The datasets, sealed: their ids and the hash of labels.json.
struct SealedSet {
  std::vector<std::string> ids;
  std::string hash;
  std::vector<EffectScale> scales;
  std::filesystem::path calibration;  ///< the null specimens of the scales, a dataset
};

/// Makes every dataset of the blind test into out/datasets/ (truth runs in out/truth/, resumed
/// when run again) and writes labels.json and labels.sha256 before them.
SealedSet make_truth_datasets(const BlindTest& b, const material::Library& library,
                              const std::filesystem::path& out, const DiagnosisControl& control);

/// The diagnosis file as the blind test read it (BlindTest::diagnosis_text), parsed afresh.
config::Document diagnosis_document(const BlindTest& b);

/// The truth model's diagnosis: the diagnosis' base model with truth.set on every load case, no
/// replicate parameter (the truth's specimens scatter instead) and no resolution runs.
Diagnosis truth_diagnosis(const BlindTest& b);

/// The key of the specimen's bow, and its override for a bow e (m).
inline constexpr const char* kBowKey = "specimen.outline.bow";
std::string bow_override(double e);

/// A truth specimen's bow about the model's e₀ (m) with scatter sd at the normal deviate ξ:
/// |e₀ + sd ξ| (a bow toward −x is the same specimen mirrored), at most e₀ + 3 sd.
double specimen_bow(double e0, double sd, double xi);

/// What the lab records of a simulated curve: δ' = δ + c F + t (1 − e^{−F⁺/F_t}) (a fixture
/// compliance c, a seating toe t with F_t = toe_force · F_peak), rows that spring back
/// dropped, the curve cut at the machine's stop (0: none), then Gaussian noise of SD
/// noise · F_peak on every force row, drawn from `noise_seed`.
void recorded_curve(const std::vector<double>& displacement, const std::vector<double>& force,
                    double compliance, double toe, double toe_force, double stop, double noise,
                    std::uint64_t noise_seed, std::vector<double>& out_displacement,
                    std::vector<double>& out_force);

/// A recorded curve as the lab's CSV: displacement (mm) and force (N) to 10⁻⁶, a row that does
/// not advance past the last one written at that resolution left out (the recorder's).
std::string curve_csv(const std::vector<double>& displacement, const std::vector<double>& force);

/// labels.json of `out`, checked against `hash`: std::runtime_error when it has changed.
std::vector<TruthLabel> open_labels(const std::filesystem::path& out, const std::string& hash);

/// One dataset's diagnosis as the score needs it, and the oracle's recalibration told its
/// effect.
struct BlindOutcome {
  std::string id;
  std::vector<std::string> ranking;  ///< effect names, the attribution's order
  std::string verdict, named;        ///< named: the effect of the verdict, or ""
  double strength = 0.0;             ///< the named effect's strength
  double linear_strength = 0.0;      ///< ŝ of the true effect in the attribution (effects only)
  double chi2_base = 0.0, chi2_final = 0.0, closure = 0.0;  ///< the reported model's
  int n = 0;
  bool oracle = false;  ///< an oracle model was run (the true effect is in the library)
  double oracle_chi2 = 0.0, oracle_closure = 0.0, oracle_strength = 0.0;
};

struct BlindResult {
  SealedSet sealed;
  /// The diagnosis' base model calibrated to the null calibration dataset (the overrides it
  /// adds to each load case), and its χ² before and after.
  std::vector<std::vector<std::string>> calibrated;  ///< per load case
  double calibration_chi2_base = 0.0, calibration_chi2 = 0.0;
  int calibration_n = 0;
  std::vector<TruthLabel> labels;
  std::vector<BlindOutcome> outcomes;  ///< in the labels' order
};

/// The blind test into `out`: datasets, their diagnoses (out/diagnoses/Dnn, each with its
/// report), the labels opened, the oracles (out/oracle/Dnn).
BlindResult run_blind_test(const BlindTest& b, const material::Library& library,
                           const std::filesystem::path& out, const DiagnosisControl& control);

}  // namespace stalk::diagnose
