// Studies: many load-test runs (design points × load cases × replicates) with parameters
// addressed by key path into the load-case and specimen YAML, run in parallel on local cores,
// their derived results gathered into one table (DESIGN §11).
//
// YAML (`stalk study STUDY.yaml`; every key in docs/specimen-format.md, "Study files"):
//   name: pb_screening
//   load_cases: [shear]                 # built-in names or files, relative to this file
//   set: ["stop.displacement=3 mm"]      # applied to every run, as --set
//   factors:
//     - {key: specimen.bonds.normal_stiffness, low: 5e9 N/m^3, high: 1.5e10 N/m^3}
//     - {key: specimen.bonds.radius, low: 0.9 mm, high: 1.2 mm}
//   design: {type: plackett_burman}     # list, full_factorial, fractional_factorial,
//                                       # plackett_burman, central_composite, box_behnken
//   replicates: {key: specimen.bonds.scatter.seed, values: [1, 2]}
//   workers: 0                          # 0: every core
// A factor's value at coded level x is low + (x + 1)/2 (high − low), written in the unit the
// YAML gives for low and high (they must share it), so the target key's schema checks its
// dimension and range. Keys that start with "specimen." reach the specimen file the load case
// names; the others the load case.
// Runs are numbered point-major: run = (point × n_load_cases + case) × n_replicates + replicate.
// Each writes runs/NNNN/ (run.json: its overrides; summary.json, curve.csv). A study folder
// that already holds a run with the same overrides and a summary is not run again (resume).
#pragma once

#include <atomic>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "config/document.h"
#include "config/reader.h"
#include "doe/designs.h"
#include "doe/factor.h"
#include "loadcase/load_case.h"
#include "material/material.h"

namespace stalk::study {

struct StudyFactor {
  doe::Factor range;  ///< name = key path; low, high in the YAML's unit
  std::string unit;   ///< the unit text of low and high ("" for plain numbers)
  base::SourceLocation where;
};

struct Run {
  int index = 0;
  int point = 0;
  std::string load_case;               ///< as named in the study
  std::vector<double> coded, actual;   ///< per factor
  std::string replicate;               ///< the replicate's value ("" without replicates)
  std::vector<std::string> overrides;  ///< every --set of the run, in order
  int first_factor = 0;                ///< index in `overrides` of the first factor's
};

struct Study {
  std::string name;
  std::filesystem::path folder;  ///< of the study file (load cases relative to it)
  std::vector<std::string> load_cases;
  std::vector<std::string> common;  ///< `set`
  /// Overrides of one load case only (parallel to load_cases; may be empty): after `common`,
  /// before the factors.
  std::vector<std::vector<std::string>> case_sets;
  std::vector<StudyFactor> factors;
  doe::Design design;
  std::string replicate_key;
  std::vector<std::string> replicate_values;
  int workers = 0;
  std::vector<Run> runs;
};

/// "5e9 N/m^3" → 5e9 and "N/m^3"; a plain number has no unit. False when no number leads.
bool split_quantity(const std::string& text, double& value, std::string& unit);
/// v in the unit, as an override's value: "5e+09 N/m^3", "0.3".
std::string quantity_text(double v, const std::string& unit);

/// A central composite design's `kind`, `alpha` and `centre_points` keys (of a study's
/// design or a calibration's ccd map).
doe::CcdOptions read_ccd_options(const config::Reader& d);

/// One factor map {key, low, high} of a study (or calibration) file; InputError on an empty
/// range, a value that is not a quantity, or units that differ.
StudyFactor read_factor(const config::Reader& f);

/// The workers of `workers: 0`: every core, or one under mpirun (one per rank).
int every_core_workers();

/// Reads a study and expands its runs; InputError on bad input (unknown key, empty range, ...).
Study read_study(const config::Document& doc);

/// Fills `runs` from the design, factors, load cases and replicates (read_study calls it; a
/// study built in code calls it after setting those).
void expand_runs(Study& s);

/// A load case the study names: a file relative to the study's folder, or a built-in one.
config::Document load_case_file(const Study& s, const std::string& name);

/// The load case of one run with its overrides applied, read and placed (nothing runs).
loadcase::LoadCase read_run(const Study& s, const Run& run, const material::Library& library);

/// Reads the load case of one run with its overrides (nothing runs); InputError as check_runs.
void check_run(const Study& s, const Run& run, const material::Library& library);

/// Reads the load case of every run with its overrides (nothing runs): an unknown key path or a
/// value outside a key's range is an InputError naming the run, before any run starts.
void check_runs(const Study& s, const material::Library& library);

struct RunRecord {
  int index = 0;
  std::string status;  ///< finished, interrupted, diverged, failed
  std::string error;
  bool reused = false;  ///< found complete in the folder (resume)
  nlohmann::json summary;
};

struct StudyControl {
  const std::atomic<bool>* interrupt = nullptr;
  std::function<void(const RunRecord&, int done, int total)> on_run;  ///< after each run
};

/// Runs the study into `out` on `workers` threads (each run on one thread); returns a record per
/// run, in run order, and writes results.csv and results.json. Under mpirun (cluster.h) rank r
/// of n runs the runs r, r + n, ... on its own workers, and rank 0 gathers every record and
/// alone writes the table (the other ranks return only their own records).
std::vector<RunRecord> run_study(const Study& s, const material::Library& library,
                                 const std::filesystem::path& out, const StudyControl& control);

/// The scalar derived results of a run's summary as (column, value), flattened one level deep:
/// "peak_force", "initial_stiffness" (its slope), "bend.youngs_modulus", "shear.strength".
std::vector<std::pair<std::string, double>> flat_results(const nlohmann::json& summary);

/// The table of a study's records: one row per run, factors and derived results as columns.
std::string results_csv(const Study& s, const std::vector<RunRecord>& records);
nlohmann::json results_json(const Study& s, const std::vector<RunRecord>& records);

}  // namespace stalk::study
