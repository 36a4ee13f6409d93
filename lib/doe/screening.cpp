#include "doe/screening.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <boost/math/distributions/students_t.hpp>

#include "doe/designs.h"

namespace stalk::doe {
namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

int linear_term(const SurfaceFit& fit, int factor) {
  for (std::size_t k = 0; k < fit.terms.size(); ++k) {
    const auto& power = fit.terms[k].power;
    if (fit.terms[k].degree() == 1 && power[static_cast<std::size_t>(factor)] == 1)
      return static_cast<int>(k);
  }
  throw std::invalid_argument("the fit has no linear term of factor " + factor_letter(factor));
}

}  // namespace

double lenth_pse(const std::vector<double>& effects) {
  std::vector<double> a;
  for (const double c : effects)
    a.push_back(std::abs(c));
  if (a.empty() || *std::max_element(a.begin(), a.end()) == 0.0)
    throw std::invalid_argument("Lenth's PSE needs a non-zero effect");
  const double s0 = 1.5 * median(a);
  std::vector<double> small;
  for (const double v : a)
    if (v < 2.5 * s0) small.push_back(v);
  return 1.5 * median(small.empty() ? a : small);
}

Screening screen(const SurfaceFit& fit, int n_factors, double alpha, ScreenMethod method) {
  Screening s;
  s.alpha = alpha;
  if (method == ScreenMethod::automatic)
    method = fit.df_residual >= 3 ? ScreenMethod::anova : ScreenMethod::lenth;
  s.method = method;
  std::vector<int> term(static_cast<std::size_t>(n_factors));
  std::vector<double> effects;
  for (int j = 0; j < n_factors; ++j) {
    term[static_cast<std::size_t>(j)] = linear_term(fit, j);
    effects.push_back(2.0 * fit.coefficients(term[static_cast<std::size_t>(j)]));
  }
  if (method == ScreenMethod::anova) {
    if (fit.df_residual < 1)
      throw std::invalid_argument("the first-order fit has no residual to test the effects with");
    s.df = fit.df_residual;
  } else {
    s.pse = lenth_pse(effects);
    s.df = n_factors / 3.0;
  }
  const boost::math::students_t dist(s.df);
  s.t_critical = boost::math::quantile(boost::math::complement(dist, alpha / 2.0));
  for (int j = 0; j < n_factors; ++j) {
    Effect e;
    e.factor = j;
    e.coefficient = fit.coefficients(term[static_cast<std::size_t>(j)]);
    e.effect = effects[static_cast<std::size_t>(j)];
    e.t =
        method == ScreenMethod::anova ? fit.t(term[static_cast<std::size_t>(j)]) : e.effect / s.pse;
    e.p = std::isfinite(e.t) ? 2.0 * boost::math::cdf(boost::math::complement(dist, std::abs(e.t)))
                             : 0.0;
    e.is_significant = e.p < alpha;
    s.effects.push_back(e);
  }
  std::stable_sort(s.effects.begin(), s.effects.end(),
                   [](const Effect& a, const Effect& b) { return std::abs(a.t) > std::abs(b.t); });
  return s;
}

}  // namespace stalk::doe
