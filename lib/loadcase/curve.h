// The force–displacement curve of a load test, one row per sample, in columns (curve.csv).
//
// Columns:
//   time           s    simulation time
//   displacement   m    tool travel since the force first reached the preload (the testing
//                       machine's zero); the curve starts at that row
//   force          N    reaction along the loading direction, positive in the loading sense
//                       (compressive for shear, bending and compression, tensile for tension)
//   fx, fy, fz     N    components of the moving tool's (or grip's) reaction, world frame
//   broken         -    bonds broken so far
//   kinetic        J    kinetic energy of the particles
//   bond_strain    J    strain energy stored in intact bonds
//   external_work  J    work of tools and grips on the specimen since the start
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace stalk::loadcase {

struct Curve {
  std::vector<double> time, displacement, force, fx, fy, fz;
  std::vector<std::int64_t> broken;
  std::vector<double> kinetic, bond_strain, external_work;

  std::size_t size() const { return time.size(); }
};

}  // namespace stalk::loadcase
