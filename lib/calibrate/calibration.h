// A calibration (`stalk calibrate CAL.yaml`): targets measured in one or more load cases, the
// factors that may move to meet them, and the stages of the pipeline of Gao et al. 2024 —
// Plackett–Burman screening, steepest ascent, a central composite design around the best
// step, optimisation on its response surfaces, a confirmation run (docs/theory.md §22).
//
//   name: gao2024_shear
//   load_cases:
//     - case: shear                       # built-in name or a file relative to this one
//       set: ["speed=100 mm/s"]           # overrides of this load case only
//       targets:
//         - {result: peak_force, value: 220.57 N}
//         - {curve: [rep1.csv, rep2.csv], displacement_unit: mm, force_unit: N, stations: 5}
//   factors:
//     - {name: G, key: specimen.bonds.normal_stiffness, low: 5e9 N/m^3, high: 1.5e10 N/m^3}
//   screening: {significance: 0.05}
//   ascent: {step: 0.5, steps: 6}
//   ccd: {centre_points: 3}
//
// Every key, with its default, is in docs/specimen-format.md ("Calibration files").
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "base/units.h"
#include "config/document.h"
#include "doe/designs.h"
#include "doe/screening.h"
#include "loadcase/load_case.h"
#include "material/material.h"
#include "study/study.h"

namespace stalk::calibrate {

/// Measured force–displacement curves of one load case: several replicates, resampled at
/// stations (targets.h).
struct CurveTarget {
  std::vector<std::filesystem::path> files;
  std::vector<double> stations;                          ///< displacements (m)
  std::vector<double> mean, sd;                          ///< force at each station (N), replicates
  std::vector<std::vector<double>> displacement, force;  ///< each replicate, SI
};

/// One quantity the model should meet: a derived result, or the force of a curve at a station.
struct Response {
  int load_case = 0;   ///< index in Calibration::load_cases
  std::string result;  ///< a flat derived result ("peak_force"); "" for a curve station
  int curve = -1;      ///< index in LoadCaseTargets::curves
  int station = -1;
  double target = 0.0;  ///< SI
  double sd = 0.0;      ///< replicate SD (curves; 0 when unknown)
  double weight = 1.0;
  std::string unit;   ///< SI symbol of the target ("N")
  std::string label;  ///< "shear: peak_force", "bend: force at 2 mm"
};

struct LoadCaseTargets {
  std::string name;  ///< as the calibration names it
  std::vector<std::string> set;
  std::vector<CurveTarget> curves;
  double stop_displacement = 0.0;  ///< of the load case with its overrides (m)
};

struct CalFactor {
  study::StudyFactor factor;  ///< key, low, high (the screening range), unit
  std::string label;          ///< "G" or the given name
  double fixed = 0.0;         ///< value when not carried on (default: the centre)
};

struct Stages {
  bool screen = true, climb = true;
  int screening_runs = 0, screening_centre = 0;
  double alpha = 0.05;
  doe::ScreenMethod method = doe::ScreenMethod::automatic;
  int keep_min = 1, keep_max = 4;
  double ascent_step = 0.5;
  int ascent_steps = 6;
  doe::CcdOptions ccd;
  double min_half_range = 0.1;  ///< of the screening half-range, coded
  int ccd_rounds = 1;           ///< central composite designs in sequence
  double ccd_shrink = 0.5;      ///< a later round's half-ranges, of the round before
  bool axial_region = false;    ///< optimise within ±α (else the ±1 cube)
};

struct Calibration {
  std::string name, description;
  std::filesystem::path folder;
  std::vector<LoadCaseTargets> load_cases;
  std::vector<Response> responses;
  std::vector<CalFactor> factors;
  Stages stages;
  std::string replicate_key;
  std::vector<std::string> replicate_values;  ///< of the confirmation
  int workers = 0;
};

/// The SI dimension of a flat derived result, by its name (strains, ratios, counts: none).
base::Dimension result_dimension(const std::string& name);
/// The unit a report writes a result in: N, m, N/m, J, Pa, else the SI symbol.
std::string unit_symbol(const base::Dimension& d);

/// The flat results a load case's test derives, as the study table names them (from a
/// three-row rising curve).
std::vector<std::string> result_names(const loadcase::LoadCase& lc);

/// Reads a calibration and its target curves, and checks every load case with its overrides
/// and every factor at both levels (nothing runs); InputError on bad input.
Calibration read_calibration(const config::Document& doc, const material::Library& library);

}  // namespace stalk::calibrate
