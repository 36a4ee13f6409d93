// Reading back the displacement and force columns of a run's curve.csv (curve.h), for the
// studies, calibrations and diagnoses that compare runs with measurements.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "loadcase/curve.h"

namespace stalk::loadcase {

/// The cells of one CSV row, each trimmed of blanks and quotes.
std::vector<std::string> csv_cells(const std::string& line);

/// The `displacement` and `force` columns of folder/curve.csv (SI), skipping any row whose
/// displacement does not pass the row before or whose cells are not numbers; false when the
/// file or a column is missing or fewer than 2 rows remain.
bool read_curve_file(const std::filesystem::path& folder, std::vector<double>& displacement,
                     std::vector<double>& force);

/// A Curve of displacement and force alone (time = displacement, the other columns zero), for
/// derive() on a curve that did not come from a run.
Curve curve_of(const std::vector<double>& displacement, const std::vector<double>& force);

}  // namespace stalk::loadcase
