// The contact lanes (lib/contact/hertz_mindlin_lanes.h) against the scalar Hertz–Mindlin kernel
// and the contact row of the step loop, which they must reproduce bit for bit: sticking and
// sliding contacts, both damping forms, springs out of the plane, pairs of driven bodies, pairs
// whose normal force clamps at zero, and pairs whose spheres only just touch or do not.
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "contact/hertz_mindlin.h"
#include "contact/hertz_mindlin_lanes.h"
#include "support.h"

using namespace stalk;
using base::Vec3;
using contact::ContactLanes;
using test::same_bits;

namespace {

constexpr double kR = 0.75e-3;  // particle radius, m

struct Body {
  Vec3 x, v, w;
  double r;
};

struct Case {
  Body i, j;
  double m_star;  // finite; 0 for two driven bodies
  contact::HertzMindlinPair pair;
  Vec3 spring, old_force;
  double old_energy;
};

// What the contact row gives for a case: the scalar kernel, with the row's kinematics, energy
// and dissipation written out as the step loop writes them (Eigen expressions).
struct Row {
  double overlap, normal_force, rolling, energy, dissipated;
  Vec3 spring, force, torque_i, torque_j;
  bool is_sliding;
};

Row reference_row(const Case& c, double dt, double step) {
  const Vec3 d = c.i.x - c.j.x;
  const double distance = std::sqrt(d.squaredNorm());
  const double overlap = c.i.r + c.j.r - distance;
  const Vec3 n = d / distance;
  const Vec3 arm_i = -(c.i.r - 0.5 * overlap) * n, arm_j = (c.j.r - 0.5 * overlap) * n;
  const Vec3 v = c.i.v + c.i.w.cross(arm_i) - c.j.v - c.j.w.cross(arm_j);
  const contact::ContactKinematics kin{contact::effective(c.i.r, c.j.r), c.m_star, overlap, n, v};
  contact::ContactState state{c.spring};
  const contact::ContactForces f = contact::hertz_mindlin(c.pair, kin, dt, state);
  const double energy = 0.4 * f.elastic_normal_force * overlap +
                        0.5 * f.tangential_stiffness * state.tangential_spring.squaredNorm();
  Row r;
  r.overlap = overlap, r.normal_force = f.normal_force;
  r.rolling = c.pair.rolling_friction * f.normal_force, r.energy = energy;
  r.dissipated = -0.5 * (c.old_force + f.force).dot(v) * step - (energy - c.old_energy);
  r.spring = state.tangential_spring, r.force = f.force;
  r.torque_i = arm_i.cross(f.force), r.torque_j = arm_j.cross(-f.force);
  r.is_sliding = f.is_sliding;
  return r;
}

// Contacts as a loaded tube holds them: centres up to 1 % of a radius inside touching (a few
// exactly at it, and apart by one rounding; every seventh barely touching and parting), velocities
// of cm/s, spins of tens of rad/s, springs of microns partly out of the present plane, friction low
// enough in every third pair for it to slide; pairs of bast on bast, bast on core, with either
// damping form.
std::vector<Case> random_cases(std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const auto vec = [&](double s) { return Vec3(s * u(rng), s * u(rng), s * u(rng)); };
  const contact::HertzMindlinPair pairs[] = {
      contact::make_pair(1.1e8, 0.2, 1.1e8, 0.2, 0.3, 0.5, 0.1),
      contact::make_pair(1.1e8, 0.2, 4e7, 0.3, 0.5, 0.4, 0.05),
      contact::make_pair(1.1e8, 0.2, 4e7, 0.3, 0.3, 0.02, 0.1,
                         contact::DampingForm::exact_restitution)};
  std::vector<Case> out(n);
  for (std::size_t k = 0; k < n; ++k) {
    Case& c = out[k];
    const Vec3 axis = vec(1.0).normalized();
    c.i = {vec(1e-2), vec(1e-2), vec(50.0), kR * (1.0 + 0.1 * u(rng))};
    c.j = {Vec3::Zero(), vec(1e-2), vec(50.0), kR * (1.0 + 0.1 * u(rng))};
    const double gap = k % 50 == 0  ? 0.0
                       : k % 7 == 3 ? -1e-6 * kR  // barely touching and parting fast:
                                    : -0.01 * kR * (0.5 + 0.5 * u(rng));
    c.j.x = c.i.x - (c.i.r + c.j.r + gap) * axis;
    if (k % 7 == 3) c.i.v += 0.05 * axis;  // the dashpot outweighs the spring, fn clamps at 0
    c.m_star = k % 40 == 1 ? 0.0 : 1.7e-6 * (1.0 + 0.5 * u(rng));
    c.pair = pairs[k % 3];
    c.spring = k % 10 == 0 ? Vec3(Vec3::Zero()) : Vec3(vec(2e-6));
    c.old_force = vec(0.5), c.old_energy = 1e-7 * (1.0 + u(rng));
  }
  return out;
}

void load(ContactLanes& lanes, int l, const Case& c) {
  ContactLanes::set_row(lanes.d, l, c.i.x - c.j.x);
  lanes.ri[l] = c.i.r, lanes.rj[l] = c.j.r;
  ContactLanes::set_row(lanes.vi, l, c.i.v), ContactLanes::set_row(lanes.vj, l, c.j.v);
  ContactLanes::set_row(lanes.wi, l, c.i.w), ContactLanes::set_row(lanes.wj, l, c.j.w);
  lanes.r_star[l] = contact::effective(c.i.r, c.j.r), lanes.m_star[l] = c.m_star;
  lanes.load_pair(l, c.pair);
  ContactLanes::set_row(lanes.spring, l, c.spring);
  ContactLanes::set_row(lanes.old_force, l, c.old_force);
  lanes.old_energy[l] = c.old_energy;
}

}  // namespace

TEST_CASE("the contact lanes give the scalar Hertz-Mindlin row's bits", "[contact][lanes]") {
  constexpr double dt = 1e-6;
  const std::size_t n_contacts = 2000;
  const auto cases = random_cases(n_contacts, 3);
  std::size_t k = 0, n_sliding = 0, n_no_force = 0, n_undamped = 0, n_clamped = 0;
  std::size_t n_refreshed = 0, n_mismatch = 0;
  // Chunks of several fills, the full one included, so the vector remainder is covered too.
  const int fills[] = {1, 3, contact::kContactLanes, 7, contact::kContactLanes - 1, 16};
  for (int chunk = 0; k < n_contacts; ++chunk) {
    ContactLanes lanes;
    const int n = static_cast<int>(std::min<std::size_t>(fills[chunk % 6], n_contacts - k));
    for (int l = 0; l < n; ++l)
      load(lanes, l, cases[k + l]);
    // The increment step and the dissipation's step differ while the step loop refreshes.
    const double increment = chunk % 9 == 4 ? 0.0 : dt;
    contact::update_contact_lanes(lanes, n, increment, dt);
    for (int l = 0; l < n; ++l, ++k) {
      const Case& c = cases[k];
      const Row ref = reference_row(c, increment, dt);
      const bool same = same_bits(lanes.overlap[l], ref.overlap) &&
                        same_bits(lanes.normal_force[l], ref.normal_force) &&
                        same_bits(lanes.rolling[l], ref.rolling) &&
                        same_bits(lanes.energy[l], ref.energy) &&
                        same_bits(lanes.dissipated[l], ref.dissipated) &&
                        same_bits(ContactLanes::row(lanes.spring, l), ref.spring) &&
                        same_bits(ContactLanes::row(lanes.force, l), ref.force) &&
                        same_bits(ContactLanes::row(lanes.torque_i, l), ref.torque_i) &&
                        same_bits(ContactLanes::row(lanes.torque_j, l), ref.torque_j);
      if (!same) {
        ++n_mismatch;
        UNSCOPED_INFO("contact " << k << ": force " << ContactLanes::row(lanes.force, l).transpose()
                                 << " against " << ref.force.transpose());
      }
      n_sliding += ref.is_sliding;
      n_clamped += ref.overlap > 0 && ref.normal_force == 0.0;
      n_refreshed += increment == 0.0;
      n_no_force += !(ref.overlap > 0);
      n_undamped += c.m_star == 0.0;
    }
  }
  INFO(n_sliding << " sliding, " << n_no_force << " without overlap, " << n_clamped
                 << " clamped at fn = 0, " << n_undamped << " without dashpots, " << n_refreshed
                 << " refreshed (no increment), of " << n_contacts);
  CHECK(n_mismatch == 0);
  CHECK(n_sliding > 100);  // each branch of the kernel is taken many times
  CHECK(n_no_force > 0);
  CHECK(n_clamped > 10);
  CHECK(n_undamped > 10);
  CHECK(n_refreshed > 10);
}
