#include "calibrate/targets.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include <fmt/format.h>

#include "base/units.h"
#include "loadcase/curve_file.h"
#include "study/study.h"

namespace stalk::calibrate {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

void read_replicate(const std::filesystem::path& file, double displacement_scale,
                    double force_scale, const base::SourceLocation& where, CurveTarget& curve) {
  std::ifstream in(file);
  if (!in) throw base::InputError(where, "curve", "cannot read the curve file " + file.string());
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = loadcase::csv_cells(line);
  const auto column = [&](const char* name) {
    const auto at = std::find(header.begin(), header.end(), name);
    if (at == header.end())
      throw base::InputError(
          {file.string() + ":1"}, name,
          fmt::format("expected a '{}' column in the header row, found: {}", name, line));
    return static_cast<std::size_t>(at - header.begin());
  };
  const std::size_t cd = column("displacement"), cf = column("force");
  std::vector<double> d, f;
  for (int row = 2; std::getline(in, line); ++row) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::vector<std::string> cells = loadcase::csv_cells(line);
    const base::SourceLocation at{fmt::format("{}:{}", file.string(), row)};
    double v[2] = {0, 0};
    const std::size_t cols[2] = {cd, cf};
    const char* names[2] = {"displacement", "force"};
    for (int k = 0; k < 2; ++k)
      if (cols[k] >= cells.size() || !base::parse_number(cells[cols[k]], v[k]) ||
          !std::isfinite(v[k]))
        throw base::InputError(at, names[k],
                               fmt::format("expected a number, found '{}'",
                                           cols[k] < cells.size() ? cells[cols[k]] : ""));
    if (!d.empty() && !(v[0] * displacement_scale > d.back()))
      throw base::InputError(at, "displacement",
                             fmt::format("expected a displacement above the row before ({}), "
                                         "found {}: the curve must be sorted",
                                         d.back() / displacement_scale, v[0]));
    d.push_back(v[0] * displacement_scale), f.push_back(v[1] * force_scale);
  }
  if (d.size() < 2)
    throw base::InputError({file.string()}, "force", "expected at least 2 rows of data");
  curve.files.push_back(file);
  curve.displacement.push_back(std::move(d)), curve.force.push_back(std::move(f));
}

double interpolate(const std::vector<double>& xs, const std::vector<double>& fs, double x) {
  if (xs.empty() || x < xs.front() || x > xs.back()) return kNaN;
  const auto hi = std::lower_bound(xs.begin(), xs.end(), x);
  const std::size_t k = static_cast<std::size_t>(hi - xs.begin());
  if (k == 0) return fs.front();
  const double t = (x - xs[k - 1]) / (xs[k] - xs[k - 1]);
  return fs[k - 1] + t * (fs[k] - fs[k - 1]);
}

void resample(CurveTarget& curve, int n_stations) {
  double end = std::numeric_limits<double>::infinity();
  for (const auto& d : curve.displacement)
    end = std::min(end, d.back());
  curve.stations.clear(), curve.mean.clear(), curve.sd.clear();
  for (int s = 1; s <= n_stations; ++s) {
    const double x = end * s / n_stations;
    double sum = 0, sum2 = 0;
    const double n = static_cast<double>(curve.force.size());
    for (std::size_t r = 0; r < curve.force.size(); ++r) {
      const double f = interpolate(curve.displacement[r], curve.force[r], x);
      sum += f, sum2 += f * f;
    }
    const double mean = sum / n;
    curve.stations.push_back(x), curve.mean.push_back(mean);
    curve.sd.push_back(n > 1 ? std::sqrt(std::max(0.0, (sum2 - n * mean * mean) / (n - 1))) : 0);
  }
}

double response_value(const Calibration& cal, const Response& r, const nlohmann::json& summary,
                      const std::filesystem::path& run_folder) {
  if (!r.result.empty()) {
    for (const auto& [name, v] : study::flat_results(summary))
      if (name == r.result) return v;
    return kNaN;
  }
  const auto& curve = cal.load_cases[static_cast<std::size_t>(r.load_case)]
                          .curves[static_cast<std::size_t>(r.curve)];
  std::vector<double> d, f;
  if (!loadcase::read_curve_file(run_folder, d, f)) return kNaN;
  return interpolate(d, f, curve.stations[static_cast<std::size_t>(r.station)]);
}

double objective(const Calibration& cal, const std::vector<double>& y) {
  double j = 0;
  for (std::size_t k = 0; k < cal.responses.size(); ++k) {
    const double e = relative_error(cal.responses[k], y[k]);
    j += cal.responses[k].weight * e * e;
  }
  return j;
}

}  // namespace stalk::calibrate
