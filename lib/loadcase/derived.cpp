#include "loadcase/derived.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "specimen/section_properties.h"

namespace stalk::loadcase {
namespace {

void check_column(std::size_t size, std::size_t n, const char* name) {
  if (size != n)
    throw std::invalid_argument(
        fmt::format("curve column '{}' has {} rows, the curve has {}", name, size, n));
}

void check_positive(double value, const char* name) {
  if (!(value > 0.0) || !std::isfinite(value))
    throw std::invalid_argument(fmt::format("{} must be positive and finite, got {}", name, value));
}

void check_options(const DeriveOptions& o) {
  if (!(o.window_low >= 0.0 && o.window_low < o.window_high && o.window_high <= 1.0))
    throw std::invalid_argument(
        fmt::format("stiffness window [{}, {}] must satisfy 0 <= low < high <= 1", o.window_low,
                    o.window_high));
  if (!(o.drop_fraction > 0.0 && o.drop_fraction < 1.0))
    throw std::invalid_argument(
        fmt::format("drop fraction must lie in (0, 1), got {}", o.drop_fraction));
}

// Least squares through the rows `rows` of (δ, F), on centred sums. False when fewer than
// `min_points` rows or all at one displacement.
bool fit_line(const Curve& c, const std::vector<std::size_t>& rows, std::size_t min_points,
              LineFit& fit) {
  if (rows.size() < min_points) return false;
  const double m = static_cast<double>(rows.size());
  double x_mean = 0.0, y_mean = 0.0;
  for (const std::size_t k : rows) {
    x_mean += c.displacement[k];
    y_mean += c.force[k];
  }
  x_mean /= m;
  y_mean /= m;
  double sxx = 0.0, sxy = 0.0, syy = 0.0;
  for (const std::size_t k : rows) {
    const double dx = c.displacement[k] - x_mean, dy = c.force[k] - y_mean;
    sxx += dx * dx;
    sxy += dx * dy;
    syy += dy * dy;
  }
  if (!(sxx > 0.0)) return false;
  fit.slope = sxy / sxx;
  fit.intercept = y_mean - fit.slope * x_mean;
  double ss_res = 0.0;
  for (const std::size_t k : rows) {
    const double r = c.force[k] - fit.intercept - fit.slope * c.displacement[k];
    ss_res += r * r;
  }
  fit.r_squared = syy > 0.0 ? 1.0 - ss_res / syy : 1.0;
  fit.n_points = static_cast<int>(rows.size());
  return true;
}

LineFit initial_stiffness(const Curve& c, std::size_t peak, const DeriveOptions& o) {
  LineFit fit;
  fit.window_low = o.window_low;
  fit.window_high = o.window_high;
  const double f_peak = c.force[peak];
  if (!(f_peak > 0.0)) return fit;
  const double lo = o.window_low * f_peak, hi = o.window_high * f_peak;
  std::vector<std::size_t> rows;
  for (std::size_t k = 0; k <= peak && c.force[k] <= hi; ++k)
    if (c.force[k] >= lo) rows.push_back(k);
  if (fit_line(c, rows, 3, fit)) {
    fit.source = FitSource::window;
    return fit;
  }
  rows.clear();
  for (std::size_t k = 0; k <= peak; ++k)
    rows.push_back(k);
  if (fit_line(c, rows, 2, fit)) fit.source = FitSource::from_start;
  return fit;
}

double work_to(const Curve& c, std::size_t last) {
  double w = 0.0;
  for (std::size_t k = 1; k <= last; ++k)
    w += 0.5 * (c.force[k] + c.force[k - 1]) * (c.displacement[k] - c.displacement[k - 1]);
  return w;
}

double kinetic_ratio(const Curve& c, std::size_t k) {
  const double w = std::abs(c.external_work[k]);
  return w > 0.0 ? c.kinetic[k] / w : 0.0;
}

std::vector<std::size_t> load_drops(const std::vector<double>& force, double fraction) {
  std::vector<std::size_t> drops;
  double running_peak = force[0], local_max = force[0], valley = 0.0;
  bool is_armed = true;
  for (std::size_t k = 1; k < force.size(); ++k) {
    const double f = force[k];
    running_peak = std::max(running_peak, f);
    const double threshold = fraction * running_peak;
    if (is_armed) {
      local_max = std::max(local_max, f);
      if (local_max - f > threshold) {
        drops.push_back(k);
        is_armed = false;
        valley = f;
      }
    } else {
      valley = std::min(valley, f);
      if (f - valley > threshold) {
        is_armed = true;
        local_max = f;
      }
    }
  }
  return drops;
}

}  // namespace

Derived derive(const Curve& c, const DeriveOptions& options) {
  check_options(options);
  const std::size_t n = c.size();
  if (n == 0) throw std::invalid_argument("the curve has no rows");
  check_column(c.displacement.size(), n, "displacement");
  check_column(c.force.size(), n, "force");
  check_column(c.broken.size(), n, "broken");
  check_column(c.kinetic.size(), n, "kinetic");
  check_column(c.external_work.size(), n, "external_work");
  for (std::size_t k = 0; k < n; ++k)
    if (!std::isfinite(c.displacement[k]) || !std::isfinite(c.force[k]))
      throw std::invalid_argument(
          fmt::format("curve row {} is not finite: displacement {}, force {}", k, c.displacement[k],
                      c.force[k]));

  Derived d;
  d.n_rows = n;
  d.peak_row =
      static_cast<std::size_t>(std::max_element(c.force.begin(), c.force.end()) - c.force.begin());
  d.peak_force = c.force[d.peak_row];
  d.peak_displacement = c.displacement[d.peak_row];
  d.initial_stiffness = initial_stiffness(c, d.peak_row, options);
  d.work_to_peak = work_to(c, d.peak_row);
  d.total_work = work_to(c, n - 1);
  d.final_force = c.force[n - 1];
  d.final_displacement = c.displacement[n - 1];
  d.kinetic_ratio_at_peak = kinetic_ratio(c, d.peak_row);
  d.kinetic_ratio_at_end = kinetic_ratio(c, n - 1);
  d.drop_fraction = options.drop_fraction;
  d.drop_rows = load_drops(c.force, options.drop_fraction);
  d.broken_at_peak = c.broken[d.peak_row];
  d.broken_at_end = c.broken[n - 1];
  return d;
}

BendResults bend_results(const Derived& d, const BendSetup& setup) {
  check_positive(setup.span, "bending span");
  check_positive(setup.outer_diameter, "outer diameter");
  if (!(setup.wall > 0.0 && setup.wall <= setup.outer_diameter / 2))
    throw std::invalid_argument(
        fmt::format("wall thickness must lie in (0, d1/2] = (0, {}], got {}",
                    setup.outer_diameter / 2, setup.wall));
  if (!(setup.poisson_ratio > -1.0 && setup.poisson_ratio <= 0.5))
    throw std::invalid_argument(
        fmt::format("Poisson ratio must lie in (-1, 0.5], got {}", setup.poisson_ratio));
  BendResults r;
  r.setup = setup;
  r.stiffness = d.initial_stiffness.slope;
  const double span3 = setup.span * setup.span * setup.span;
  r.second_moment = specimen::hollow_circle_second_moment(setup.outer_diameter, setup.wall);
  r.flexural_rigidity = r.stiffness * span3 / 48.0;
  r.youngs_modulus = r.stiffness * span3 / (48.0 * r.second_moment);
  r.shear_modulus = r.youngs_modulus / (2.0 * (1.0 + setup.poisson_ratio));
  r.strength = d.peak_force * setup.span * (setup.outer_diameter / 2) / (4.0 * r.second_moment);
  return r;
}

AxialResults axial_results(const Derived& d, const AxialSetup& setup) {
  check_positive(setup.gauge_length, "gauge length");
  check_positive(setup.area, "cross-section area");
  AxialResults r;
  r.setup = setup;
  r.stiffness = d.initial_stiffness.slope;
  r.strength = d.peak_force / setup.area;
  r.modulus = r.stiffness * setup.gauge_length / setup.area;
  r.strain_at_peak = d.peak_displacement / setup.gauge_length;
  return r;
}

ShearResults shear_results(const Derived& d, const ShearSetup& setup) {
  check_positive(setup.stem_diameter, "stem diameter");
  check_positive(setup.area, "sheared area");
  if (setup.n_planes != 1 && setup.n_planes != 2)
    throw std::invalid_argument(
        fmt::format("sheared planes must be 1 or 2, got {}", setup.n_planes));
  ShearResults r;
  r.setup = setup;
  r.strength = d.peak_force / (setup.n_planes * setup.area);
  r.strain_at_peak = d.peak_displacement / setup.stem_diameter;
  return r;
}

std::vector<double> radial_strain(const Curve& c, double stem_diameter) {
  check_positive(stem_diameter, "stem diameter");
  std::vector<double> e(c.displacement.size());
  std::transform(c.displacement.begin(), c.displacement.end(), e.begin(),
                 [&](double x) { return x / stem_diameter; });
  return e;
}

// One declaration of each struct's JSON: the keys are the field names.
NLOHMANN_JSON_SERIALIZE_ENUM(FitSource, {{FitSource::window, "window"},
                                         {FitSource::from_start, "from_start"},
                                         {FitSource::none, "none"}})
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(LineFit, slope, intercept, r_squared, n_points, window_low,
                                   window_high, source)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(Derived, n_rows, peak_row, peak_force, peak_displacement,
                                   initial_stiffness, work_to_peak, total_work, final_force,
                                   final_displacement, kinetic_ratio_at_peak, kinetic_ratio_at_end,
                                   drop_fraction, drop_rows, broken_at_peak, broken_at_end)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(BendSetup, span, outer_diameter, wall, poisson_ratio)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(BendResults, setup, stiffness, second_moment, flexural_rigidity,
                                   youngs_modulus, shear_modulus, strength)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(AxialSetup, gauge_length, area)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(AxialResults, setup, stiffness, strength, modulus,
                                   strain_at_peak)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(ShearSetup, stem_diameter, area, n_planes)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(ShearResults, setup, strength, strain_at_peak)

nlohmann::json to_json(const LineFit& f) {
  return f;
}

nlohmann::json to_json(const Derived& d) {
  nlohmann::json j = d;
  j["n_load_drops"] = d.n_load_drops();
  return j;
}

nlohmann::json to_json(const BendResults& r) {
  return r;
}

nlohmann::json to_json(const AxialResults& r) {
  return r;
}

nlohmann::json to_json(const ShearResults& r) {
  return r;
}

}  // namespace stalk::loadcase
