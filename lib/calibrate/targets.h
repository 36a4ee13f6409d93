// Measured curves as targets, and the value of every response in a finished run.
//
// A curve file is CSV with a header row naming its columns; `displacement` and `force` are read
// (others ignored), in the units the calibration gives, into SI. The displacement must increase
// from row to row (a replicate whose machine zero was not reset is an error, not resampled).
// Stations: n displacements x_s = (s/n) · min_r max_k δ_rk, s = 1 … n (up to the end of the
// shortest replicate). A replicate's force at x_s is linear interpolation between the rows
// around it; the target is the replicates' mean, with their sample SD (n − 1).
// In a simulated run the same interpolation reads runs/NNNN/curve.csv.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "base/error.h"
#include "calibrate/calibration.h"

namespace stalk::calibrate {

/// Reads one replicate (SI) into `curve`; InputError at `where` on a missing column, a value
/// that is not a number, an unsorted displacement or fewer than 2 rows.
void read_replicate(const std::filesystem::path& file, double displacement_scale,
                    double force_scale, const base::SourceLocation& where, CurveTarget& curve);

/// Stations and their mean and SD over the replicates read so far.
void resample(CurveTarget& curve, int n_stations);

/// Linear interpolation of f at x over increasing xs (x beyond the ends: NaN).
double interpolate(const std::vector<double>& xs, const std::vector<double>& fs, double x);

/// The value of response r in a run's summary and folder (NaN when the run has none).
double response_value(const Calibration& cal, const Response& r, const nlohmann::json& summary,
                      const std::filesystem::path& run_folder);

/// J = Σ w_r ((y_r − t_r)/t_r)² over the responses (y per response, NaN: J is NaN).
double objective(const Calibration& cal, const std::vector<double>& y);

/// (y − t)/t.
inline double relative_error(const Response& r, double y) {
  return (y - r.target) / r.target;
}

}  // namespace stalk::calibrate
