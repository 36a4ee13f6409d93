// What a calibration writes beside its stages' folders (docs/output-format.md, "Calibration"):
//   report.md          the pipeline stage by stage: tables, ANOVA, equations, figures
//   calibration.json   the same for scripts
//   figures/           pareto_*, surface_*, parity_*, curves_* (.gp, .csv, .png, .svg)
//   calibrated/        parameters.yaml (the calibrated values as --set assignments), and per
//                      load case NAME.yaml with its specimen NAME_specimen.yaml (and
//                      interactions.yaml when a factor reaches the interaction pairs), ready for
//                      `stalk shear calibrated/NAME.yaml` and the other commands
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "calibrate/calibration.h"
#include "calibrate/pipeline.h"

namespace stalk::calibrate {

/// The calibration as JSON (every stage's table, the fits, the optimum, the confirmation).
nlohmann::json calibration_json(const Calibration& cal, const CalibrationResult& res);

/// Writes report.md, calibration.json and figures/; returns the figures' warnings (gnuplot
/// missing or failing: the scripts stay).
std::vector<std::string> write_report(const Calibration& cal, const CalibrationResult& res,
                                      const std::filesystem::path& out,
                                      const std::string& gnuplot = "gnuplot");

/// Writes calibrated/: the load cases, their specimens and the interactions with the
/// calibrated values in place, and parameters.yaml.
void write_calibrated_files(const Calibration& cal, const CalibrationResult& res,
                            const material::Library& library, const std::filesystem::path& out);

/// A load case's name as a file stem: its file name without folder and extension, characters
/// other than letters, digits, '-' and '_' as '_' ("shear", "my_bend").
std::string file_stem(const std::string& name);

/// The calibrated values as --set assignments, one per factor.
std::vector<std::string> calibrated_assignments(const Calibration& cal,
                                                const CalibrationResult& res);

}  // namespace stalk::calibrate
