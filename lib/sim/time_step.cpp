#include "sim/time_step.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "bond/parallel_bond.h"
#include "contact/hertz_mindlin.h"

namespace stalk::sim {

TimeStepLimits time_step_limits(const store::ParticleStore& particles,
                                const store::BondStore& bonds, const MaterialTable& materials,
                                double density_scaling, double rayleigh_fraction,
                                double bond_fraction, const std::vector<bool>& driven) {
  TimeStepLimits out;
  const std::size_t n = particles.size();
  out.rayleigh = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    const auto& m = materials.materials[particles.material[i]];
    out.rayleigh = std::min(
        out.rayleigh, contact::rayleigh_time_step(particles.radius[i], m.density * density_scaling,
                                                  m.shear_modulus, m.poisson_ratio));
  }
  const auto is_driven = [&](std::size_t i) { return !driven.empty() && driven[i]; };
  std::vector<double> row_t(n, 0.0), row_r(n, 0.0);
  for (std::size_t b = 0; b < bonds.size(); ++b) {
    if (bonds.status[b] != store::BondStatus::intact) continue;
    const auto p = bond::parameters_of(bonds, b);
    const std::size_t i = bonds.i[b], j = bonds.j[b];
    const double distance = (particles.position[j] - particles.position[i]).norm();
    const double gap = distance - particles.radius[i] - particles.radius[j];
    const double arm[2] = {particles.radius[i] + 0.5 * gap, particles.radius[j] + 0.5 * gap};
    const double k = std::max(p.normal_stiffness, p.shear_stiffness) * p.area();
    const double ks = p.shear_stiffness * p.area();
    const double kr = std::max(p.normal_stiffness * p.bending_moment_of_area(),
                               p.shear_stiffness * p.polar_moment());
    const std::size_t ends[2] = {i, j};
    double mass[2], inertia[2];
    for (int e = 0; e < 2; ++e) {
      const std::size_t q = ends[e];
      mass[e] = particles.mass[q] * density_scaling;
      inertia[e] = 0.4 * mass[e] * particles.radius[q] * particles.radius[q];
    }
    for (int e = 0; e < 2; ++e) {
      const std::size_t q = ends[e];
      if (is_driven(q)) continue;
      const int o = 1 - e;
      const bool other_driven = is_driven(ends[o]);
      const double cross_m = other_driven ? 0.0 : 1.0 / std::sqrt(mass[e] * mass[o]);
      const double cross_i = other_driven ? 0.0 : 1.0 / std::sqrt(inertia[e] * inertia[o]);
      const double tr_o = other_driven ? 0.0 : 1.0 / std::sqrt(mass[e] * inertia[o]);
      const double rt_o = other_driven ? 0.0 : 1.0 / std::sqrt(inertia[e] * mass[o]);
      row_t[q] += k / mass[e] + k * cross_m + ks * arm[e] / std::sqrt(mass[e] * inertia[e]) +
                  ks * arm[o] * tr_o;
      row_r[q] += (ks * arm[e] * arm[e] + kr) / inertia[e] + (ks * arm[e] * arm[o] + kr) * cross_i +
                  ks * arm[e] / std::sqrt(inertia[e] * mass[e]) + ks * arm[e] * rt_o;
    }
  }
  double lambda = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double row = std::max(row_t[i], row_r[i]);
    if (row > lambda) lambda = row, out.bond_critical = static_cast<int>(i);
  }
  out.bond_stable = lambda > 0 ? 2.0 / std::sqrt(lambda) : std::numeric_limits<double>::infinity();
  out.automatic = std::min(rayleigh_fraction * out.rayleigh, bond_fraction * out.bond_stable);
  return out;
}

}  // namespace stalk::sim
