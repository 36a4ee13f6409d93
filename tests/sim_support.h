// Small systems for the engine tests: particles and bonds placed by hand, one grain material
// and one wall material, and the record of measured errors that docs/verification.md is built
// from.
#pragma once

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "sim/material_table.h"
#include "sim/simulation.h"
#include "support.h"

namespace stalk::test {

using base::Vec3;

struct SystemBuilder {
  store::ParticleStore particles;
  store::BondStore bonds;

  /// A sphere of material 0 (grain); contact radius = radius unless given.
  std::uint32_t add(const base::Vec3& x, double radius, double density = 1000.0,
                    double contact_radius = 0.0) {
    particles.position.push_back(x);
    particles.radius.push_back(radius);
    particles.contact_radius.push_back(contact_radius > 0 ? contact_radius : radius);
    particles.mass.push_back(density * 4.0 / 3.0 * std::numbers::pi * radius * radius * radius);
    particles.material.push_back(0), particles.layer.push_back(0);
    particles.section.push_back(store::SectionKind::internode);
    particles.ring.push_back(0), particles.station.push_back(0);
    return static_cast<std::uint32_t>(particles.size() - 1);
  }

  /// A bond i < j (call in (i, j) order).
  void bond(std::uint32_t i, std::uint32_t j, double radius, double sn, double st,
            double sigma_c = 1e30, double tau_c = 1e30) {
    bonds.i.push_back(i), bonds.j.push_back(j), bonds.family.push_back(0);
    bonds.radius.push_back(radius), bonds.normal_stiffness.push_back(sn);
    bonds.shear_stiffness.push_back(st), bonds.critical_normal_stress.push_back(sigma_c);
    bonds.critical_shear_stress.push_back(tau_c), bonds.status.push_back(store::BondStatus::intact);
  }
};

/// Materials 0 grain and 1 wall with one set of pair parameters for every pair.
inline sim::MaterialTable two_materials(double shear_modulus = 1e8, double poisson = 0.3,
                                        double restitution = 1.0, double friction = 0.0,
                                        double rolling = 0.0, double density = 1000.0,
                                        contact::DampingForm damping = contact::DampingForm::edem) {
  material::Material grain{"grain", "", density, shear_modulus, poisson, ""};
  material::Material wall{"wall", "", 7800.0, 7.9e10, 0.3, ""};
  std::vector<material::InteractionPair> pairs;
  for (const auto& [a, b] : {std::pair{"grain", "grain"}, {"grain", "wall"}, {"wall", "wall"}})
    pairs.push_back({{a, b}, restitution, friction, rolling});
  return sim::make_material_table({grain, wall}, pairs, damping);
}

inline sim::Simulation make_simulation(SystemBuilder b, sim::MaterialTable m,
                                       sim::Settings s = {}) {
  return sim::Simulation(std::move(b.particles), std::move(b.bonds), std::move(m), s);
}

/// Records one measured error of a verification case for docs/verification.md (one file per
/// quantity under <build>/verification; tests/assemble_verification.cmake writes the table).
inline void record_verification(const std::string& id, const std::string& quantity,
                                const std::string& reference, double tolerance, double error) {
  const std::filesystem::path dir = STALK_VERIFICATION_DIR;
  std::filesystem::create_directories(dir);
  std::string file = id + "-" + quantity;
  for (char& c : file)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-') c = '_';
  std::ofstream out(dir / (file + ".tsv"));
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.3g", std::abs(error));
  char tol[64];
  std::snprintf(tol, sizeof tol, "%.3g", tolerance);
  out << id << '\t' << quantity << '\t' << reference << '\t' << tol << '\t' << buffer << '\t'
      << (std::abs(error) <= tolerance ? "pass" : "FAIL") << '\n';
  INFO(id << " " << quantity << ": error " << error << " (tolerance " << tolerance << ")");
  CHECK(std::abs(error) <= tolerance);
  std::printf("verification %s | %s | error %s (tolerance %s)\n", id.c_str(), quantity.c_str(),
              buffer, tol);
}

}  // namespace stalk::test
