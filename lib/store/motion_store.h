// Dynamic particle columns of a simulation, beside the static ParticleStore of the specimen.
//
// Layout (index = particle id):
//   velocity          Vec3    m/s      translational velocity (full step between steps)
//   angular_velocity  Vec3    rad/s
//   force             Vec3    N        total force of the last evaluation (gravity included)
//   torque            Vec3    N·m      about the centre
//   inverse_mass      double  1/kg     1/(s·m), s the density scaling factor
//   inverse_inertia   double  1/(kg·m²) of a solid sphere, I = 2/5 m r² (scaled as the mass)
//   driver            int16   -1 free; g ≥ 0: moved by grip g (velocity prescribed, no spin)
//   position_at_build Vec3    m        centre at the last neighbour rebuild (skin check)
//   external_force    Vec3    N        constant applied load (zero unless set)
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "base/vec3.h"

namespace stalk::store {

struct MotionStore {
  std::vector<base::Vec3> velocity;
  std::vector<base::Vec3> angular_velocity;
  std::vector<base::Vec3> force;
  std::vector<base::Vec3> torque;
  std::vector<double> inverse_mass;
  std::vector<double> inverse_inertia;
  std::vector<std::int16_t> driver;
  std::vector<base::Vec3> position_at_build;
  std::vector<base::Vec3> external_force;

  std::size_t size() const { return velocity.size(); }

  void resize(std::size_t n) {
    velocity.assign(n, base::Vec3::Zero()), angular_velocity.assign(n, base::Vec3::Zero());
    force.assign(n, base::Vec3::Zero()), torque.assign(n, base::Vec3::Zero());
    inverse_mass.assign(n, 0.0), inverse_inertia.assign(n, 0.0), driver.assign(n, -1);
    position_at_build.assign(n, base::Vec3::Zero()), external_force.assign(n, base::Vec3::Zero());
  }
};

}  // namespace stalk::store
