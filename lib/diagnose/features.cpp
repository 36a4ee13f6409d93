#include "diagnose/features.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "loadcase/curve_file.h"
#include "loadcase/derived.h"

namespace stalk::diagnose {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

int feature_index(const std::string& name) {
  for (int k = 0; k < n_features; ++k)
    if (name == kFeatures[static_cast<std::size_t>(k)].name) return k;
  return -1;
}

FeatureValues curve_features(const std::vector<double>& d, const std::vector<double>& f,
                             const FeatureOptions& o) {
  if (d.size() != f.size() || d.size() < 2)
    throw std::invalid_argument("a curve needs at least 2 rows of displacement and force");
  for (std::size_t k = 1; k < d.size(); ++k)
    if (!(d[k] > d[k - 1])) throw std::invalid_argument("the displacement must increase");
  loadcase::DeriveOptions dopt;
  dopt.window_low = o.window_low, dopt.window_high = o.window_high;
  dopt.drop_fraction = o.drop_fraction;
  const loadcase::Derived dv = loadcase::derive(loadcase::curve_of(d, f), dopt);
  FeatureValues v;
  v.fill(kNaN);
  const std::size_t n = d.size(), p = dv.peak_row;
  const double fp = dv.peak_force;
  v[load_drops] = dv.n_load_drops();
  const auto& line = dv.initial_stiffness;
  if (line.source != loadcase::FitSource::none) v[initial_stiffness] = line.slope;

  // Toe compensation: the origin where the initial line meets zero force, the curve before
  // the window's first row m replaced by the line's triangle.
  double origin = 0.0, toe_work = 0.0;
  std::size_t first = 0;
  if (o.toe_compensation && line.source != loadcase::FitSource::none && line.slope > 0) {
    std::size_t m = 0;
    while (m < p && f[m] < o.window_low * fp)
      ++m;
    const double zero = -line.intercept / line.slope;
    if (zero > d[0] && zero < d[m]) origin = zero, first = m, toe_work = 0.5 * f[m] * (d[m] - zero);
  }
  v[peak_force] = fp, v[peak_displacement] = d[p] - origin;

  v[onset_force] = fp;
  if (line.source != loadcase::FitSource::none)
    for (std::size_t j = 0; j <= p; ++j)
      if (f[j] >= o.window_high * fp &&
          std::abs(f[j] - (line.intercept + line.slope * d[j])) > o.onset_tolerance * fp) {
        v[onset_force] = f[j];
        break;
      }

  std::size_t q = n - 1;
  for (std::size_t j = p + 1; j < n; ++j)
    if (f[j] <= o.failure_fraction * fp) {
      q = j;
      break;
    }
  double w = toe_work;
  for (std::size_t j = first + 1; j <= q; ++j) {
    w += 0.5 * (f[j] + f[j - 1]) * (d[j] - d[j - 1]);
    if (j == p) v[work_to_peak] = w;
  }
  if (p == first) v[work_to_peak] = toe_work;
  v[work_to_failure] = w;

  if (q >= p + 2) {
    double sx = 0, sy = 0;
    const double m = static_cast<double>(q - p + 1);
    for (std::size_t j = p; j <= q; ++j)
      sx += d[j], sy += f[j];
    double sxx = 0, sxy = 0;
    for (std::size_t j = p; j <= q; ++j)
      sxx += (d[j] - sx / m) * (d[j] - sx / m), sxy += (d[j] - sx / m) * (f[j] - sy / m);
    if (sxx > 0) v[post_peak_slope] = sxy / sxx;
  }
  if (p + 1 < n) v[residual_force] = f[n - 1];
  return v;
}

Stats stats(const std::vector<double>& values) {
  Stats s;
  double sum = 0;
  for (const double x : values)
    if (std::isfinite(x)) sum += x, ++s.n;
  if (s.n == 0) return {kNaN, kNaN, 0};
  s.mean = sum / s.n;
  double ss = 0;
  for (const double x : values)
    if (std::isfinite(x)) ss += (x - s.mean) * (x - s.mean);
  s.sd = s.n > 1 ? std::sqrt(ss / (s.n - 1)) : kNaN;
  return s;
}

}  // namespace stalk::diagnose
