// A gap diagnosis (`stalk diagnose DIAG.yaml`, docs/theory.md §23): a measured dataset, the
// base model that should meet it (load cases with their overrides), the base parameters a
// recalibration may move and the candidate effects.
//
//   name: tomato_gap
//   dataset: ../datasets/tomato_example      # relative to this file
//   set: ["specimen.bonds.radius=1.0611 mm"] # the base model, every load case
//   load_cases:
//     - {data: shear, case: shear}
//     - {data: bend, case: bend, held_out: true}
//   absorb:                                  # default: Sn, St, R_B, σc, τc
//     - {key: specimen.bonds.normal_stiffness, step: 0.1}
//   effects: [weak_interface, fixture_compliance]   # default: the whole library
//
// Every key is in docs/specimen-format.md ("Diagnosis files").
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "config/document.h"
#include "config/reader.h"
#include "diagnose/dataset.h"
#include "diagnose/effects.h"
#include "diagnose/gap.h"
#include "material/material.h"
#include "study/study.h"

namespace stalk::diagnose {

struct DiagnosisCase {
  std::string data;       ///< the dataset's load-case folder
  std::string load_case;  ///< the model's, as the study names it
  std::vector<std::string> set;
  bool held_out = false;
  std::vector<std::string> quantities;  ///< measured names compared in it
  std::string test;                     ///< the model's test kind (shear, tension, ...)
  std::vector<std::string> results;     ///< the results its test derives
};

struct AbsorbParameter {
  std::string key, label;
  double step = 0.1;
};

struct Diagnosis {
  std::string name, description;
  std::filesystem::path folder;  ///< of the diagnosis file
  Dataset dataset;
  std::vector<std::string> common;  ///< `set`
  std::vector<DiagnosisCase> cases;
  std::vector<AbsorbParameter> absorb;
  std::vector<const EffectInfo*> effects;
  std::vector<std::string> features;  ///< `features`: the quantities compared (empty: all)
  std::string replicate_key;
  std::vector<std::string> replicate_values;
  double alpha = 0.05;
  Control control = Control::benjamini_hochberg;
  double assumed_cv = 0.0;
  /// `resolution`: the particle-size factor k of the resolution run (0: none); each row's
  /// resolution SD is the part of the base model's change with every particle's radius and
  /// contact radius × k that the base parameters cannot take up (theory §23.2).
  double resolution = 0.0;
  /// `resolution_covariance`: the rows' resolution shifts as one direction (a rank-one
  /// covariance, whitened in every χ²) or as independent SDs (theory §23.2).
  ResolutionCovariance resolution_covariance = ResolutionCovariance::rank_one;
  /// `signature_strengths`: the multiples of each effect's reference strength its signature is
  /// run at, 1 first and rising (theory §23.3); one gives the linear signature, more a
  /// quadratic through them.
  std::vector<double> signature_strengths{1.0};
  int confirm_effects = 1;
  int iterations = 2;                ///< Gauss–Newton steps after the linear one
  std::filesystem::path signatures;  ///< "" for <out>/signatures
  int workers = 0;
  FeatureOptions feature_options;
};

/// Reads a diagnosis' model alone: its load cases (each read and checked with its overrides),
/// base parameters and effects; no dataset is read and no case has quantities yet.
Diagnosis read_diagnosis_model(const config::Document& doc, const material::Library& library);

/// The effects listed under `key` (none when it is absent), each one of the library and none
/// named twice; otherwise the key's error.
std::vector<const EffectInfo*> read_effect_list(const config::Reader& r, const std::string& key);

/// Reads a diagnosis and its dataset and checks every load case with its overrides (nothing
/// runs): a dataset load case the diagnosis pairs with a model of another test, a quantity
/// the test cannot give, or an unknown effect is an InputError.
Diagnosis read_diagnosis(const config::Document& doc, const material::Library& library);

/// A study of the diagnosis' load cases over hand-made points: runs (point × case × replicate)
/// with overrides = common, the case's set, then points[p][c] (empty: the base model).
study::Study point_study(const Diagnosis& d,
                         const std::vector<std::vector<std::vector<std::string>>>& points);

/// What an effect sees of the base model of load case c with extra overrides (base.spec is
/// left null: point it at spec where the copy lives).
struct ResolvedBase {
  specimen::SpecimenSpec spec;
  BaseModel base;
};
ResolvedBase resolve_base(const Diagnosis& d, int c, const std::vector<std::string>& extra,
                          const material::Library& library);

/// The overrides of load case c's resolution run: the resolved particle radius and contact
/// radius × d.resolution (nothing else: the bonds keep their radius).
std::vector<std::string> resolution_overrides(const Diagnosis& d, int c,
                                              const material::Library& library);

/// The value of key `key` in load case c's files with the base overrides (and extra), in SI,
/// with the unit text it was given in turned into an SI symbol; InputError when the files do
/// not give the key a value.
double base_value(const Diagnosis& d, int c, const std::string& key,
                  const std::vector<std::string>& extra, std::string& si_unit);

}  // namespace stalk::diagnose
