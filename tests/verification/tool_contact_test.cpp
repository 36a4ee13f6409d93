// Verification through the whole engine, with rigid tools:
//   1. elastic normal impact, sphere–wall and sphere–sphere, against Hertz theory;
//   3. oblique impact on a wall in the sliding regime against the impulse solution (Chung &
//      Ooi 2011 style): tangential rebound velocity and spin;
//   4. rolling friction: a sphere rolling on a plane decelerates at 5/7 μr g (type A torque);
//   8. a sphere on a triangle-mesh plane behaves as on the analytic plane.
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "sim_support.h"
#include "tool/shape.h"

namespace stalk::test {
namespace {

constexpr double kR = 1e-3, kG = 1e8, kNu = 0.3, kRho = 1000.0;

double effective_modulus(double g1, double nu1, double g2, double nu2) {
  const double e1 = 2 * g1 * (1 + nu1), e2 = 2 * g2 * (1 + nu2);
  return 1.0 / ((1 - nu1 * nu1) / e1 + (1 - nu2 * nu2) / e2);
}

/// One sphere above a floor plane (material 1, steel-like), falling at speed v with tangential
/// speed vt; time step a thousandth of the Hertz contact time.
sim::Simulation sphere_on_floor(double v, double vt, double friction, double restitution,
                                double rolling, double dt, std::unique_ptr<tool::Shape> floor,
                                const Vec3& floor_at = Vec3::Zero(),
                                const Vec3& gravity = Vec3::Zero(), double height = 1.0000001 * kR,
                                contact::DampingForm form = contact::DampingForm::edem) {
  SystemBuilder b;
  b.add({floor_at.x(), floor_at.y(), height}, kR, kRho);
  sim::Settings s;
  s.time_step = dt;
  s.gravity = gravity;
  auto sim =
      make_simulation(b, two_materials(kG, kNu, restitution, friction, rolling, kRho, form), s);
  sim.add_tool(tool::Tool("floor", std::move(floor), 1, Vec3::Zero()));
  sim.motion().velocity[0] = {vt, 0, -v};
  sim.refresh();
  return sim;
}

/// The Hertz overlap of a sphere of the test material pressed on the steel floor by `load`:
/// (3 F / (4 E* √R))^(2/3), where it rests.
double seated_overlap(double load) {
  const double e_star = effective_modulus(kG, kNu, 7.9e10, 0.3);
  return std::pow(3 * load / (4 * e_star * std::sqrt(kR)), 2.0 / 3.0);
}

struct Hertz {
  double duration, peak;
};

Hertz hertz(double m_star, double r_star, double e_star, double v) {
  return {2.868265 * std::pow(m_star * m_star / (r_star * e_star * e_star * v), 0.2),
          std::pow(15 * m_star * v * v / (16 * e_star * std::sqrt(r_star)), 0.4)};
}

/// Runs until the overlap read by `overlap()` has come and gone; contact time interpolated at
/// both ends, peak overlap the largest sample.
template <class Overlap>
Hertz measure_impact(sim::Simulation& sim, Overlap overlap) {
  double start = -1, end = -1, peak = 0, last = overlap();
  for (int k = 0; k < 10000000 && end < 0; ++k) {
    sim.step();
    const double now = overlap();
    if (last <= 0 && now > 0) start = sim.time() - sim.time_step() * now / (now - last);
    if (last > 0 && now <= 0) end = sim.time() - sim.time_step() * now / (now - last);
    peak = std::max(peak, now);
    last = now;
  }
  return {end - start, peak};
}

TEST_CASE("A sphere hitting a wall follows Hertz theory", "[verification][impact]") {
  const double v = 0.1, m = kRho * 4.0 / 3.0 * std::numbers::pi * kR * kR * kR;
  const double e_star = effective_modulus(kG, kNu, 7.9e10, 0.3);
  const Hertz theory = hertz(m, kR, e_star, v);
  auto sim = sphere_on_floor(v, 0, 0, 1.0, 0, theory.duration / 2000, tool::make_plane());
  const Hertz got = measure_impact(
      sim, [&] { return sim.tool_contacts().size() ? kR - sim.particles().position[0].z() : 0.0; });
  record_verification("1 impact", "sphere–wall contact time", "2.868 (m*²/(R* E*² v))^(1/5)", 0.01,
                      (got.duration - theory.duration) / theory.duration);
  record_verification("1 impact", "sphere–wall peak overlap", "(15 m* v²/(16 E* √R*))^(2/5)", 0.01,
                      (got.peak - theory.peak) / theory.peak);
  STALK_CHECK_REL(-sim.motion().velocity[0].z(), -v, 1e-3);  // elastic: it leaves at v
}

TEST_CASE("Two spheres colliding follow Hertz theory", "[verification][impact]") {
  const double v = 0.2, m = kRho * 4.0 / 3.0 * std::numbers::pi * kR * kR * kR;
  const double e_star = effective_modulus(kG, kNu, kG, kNu);
  const Hertz theory = hertz(m / 2, kR / 2, e_star, v);
  SystemBuilder b;
  b.add({0, 0, 0}, kR, kRho);
  b.add({2.0000001 * kR, 0, 0}, kR, kRho);
  sim::Settings s;
  s.time_step = theory.duration / 2000;
  auto sim = make_simulation(b, two_materials(kG, kNu, 1.0, 0.0, 0.0, kRho), s);
  sim.motion().velocity[0] = {v / 2, 0, 0}, sim.motion().velocity[1] = {-v / 2, 0, 0};
  sim.refresh();
  const Hertz got = measure_impact(sim, [&] {
    return 2 * kR - (sim.particles().position[1] - sim.particles().position[0]).norm();
  });
  record_verification("1 impact", "sphere–sphere contact time", "Hertz, m* = m/2, R* = R/2", 0.01,
                      (got.duration - theory.duration) / theory.duration);
  record_verification("1 impact", "sphere–sphere peak overlap", "Hertz, m* = m/2, R* = R/2", 0.01,
                      (got.peak - theory.peak) / theory.peak);
}

TEST_CASE("Oblique impacts in the sliding regime follow the impulse solution",
          "[verification][oblique]") {
  const double v = 0.1, mu = 0.1, m = kRho * 4.0 / 3.0 * std::numbers::pi * kR * kR * kR;
  const double e_star = effective_modulus(kG, kNu, 7.9e10, 0.3);
  const double dt = hertz(m, kR, e_star, v).duration / 2000;
  for (const double ratio : {1.0, 2.0, 4.0}) {  // tan of the incidence angle, all > 7μ
    // e = 0.5 leaves the impulse solution by 10–16 % in spin: the dashpot makes fn large at
    // first touch (∝ δ^(1/4)) while the tangential spring starts from zero, so the contact
    // sticks before it slides and the friction impulse falls short of μ·Pn. That is the law,
    // not an error; the sliding-regime reference holds for the lightly damped impacts of
    // Chung & Ooi's test (e ≈ 0.9–1).
    for (const double e : {1.0, 0.9}) {
      auto sim =
          sphere_on_floor(v, ratio * v, mu, e, 0, dt, tool::make_plane(), Vec3::Zero(),
                          Vec3::Zero(), 1.0000001 * kR, contact::DampingForm::exact_restitution);
      while (sim.tool_contacts().size() == 0 || sim.tool_contacts().overlap[0] <= 0)
        sim.step();
      while (sim.tool_contacts().overlap[0] > 0)
        sim.step();
      const Vec3 out = sim.motion().velocity[0];
      const double normal_impulse = m * (v + out.z());  // the measured rebound
      const double vt_expected = ratio * v - mu * normal_impulse / m;
      const double spin_expected = 2.5 * mu * normal_impulse / (m * kR);
      const std::string at = fmt::format("vt/vn = {:g}, e = {:g}", ratio, e);
      record_verification("3 oblique", "rebound tangential velocity, " + at,
                          "vt − μ(1+e)vn (impulse, sliding)", 0.02,
                          (out.x() - vt_expected) / vt_expected);
      record_verification("3 oblique", "rebound spin, " + at, "5/2 μ(1+e) vn / R", 0.02,
                          (sim.motion().angular_velocity[0].y() - spin_expected) / spin_expected);
      if (e < 1)
        record_verification("2 restitution", "exact option in an oblique impact, " + at, "e", 0.01,
                            (out.z() / v - e) / e);
    }
  }
}

TEST_CASE("A rolling sphere decelerates as the type-A rolling torque predicts",
          "[verification][rolling]") {
  const double mu_r = 0.05, g = 9.81, v0 = 0.05;
  const double m = kRho * 4.0 / 3.0 * std::numbers::pi * kR * kR * kR;
  auto sim = sphere_on_floor(0, v0, 0.5, 0.3, mu_r, 2e-7, tool::make_plane(), Vec3::Zero(),
                             {0, 0, -g}, kR - seated_overlap(m * g));
  sim.motion().angular_velocity[0] = {0, v0 / kR, 0};
  sim.refresh();
  sim.run(20000);  // let the seating settle
  const double t0 = sim.time(), v_start = sim.motion().velocity[0].x();
  sim.run(100000);
  const double decel = (v_start - sim.motion().velocity[0].x()) / (sim.time() - t0);
  const double expected = 5.0 / 7.0 * mu_r * g;
  record_verification("4 rolling", "deceleration of a rolling sphere", "5/7 μr g", 0.01,
                      (decel - expected) / expected);
  // Still rolling without slip.
  CHECK(std::abs(sim.motion().velocity[0].x() - sim.motion().angular_velocity[0].y() * kR) <
        1e-3 * v0);
}

/// A sphere seated at rest on a floor under gravity tilted by θ (an incline of angle θ), with
/// rolling friction μr and enough sliding friction to roll without slip.
sim::Simulation sphere_on_incline(double theta, double mu_r, double g) {
  const double m = kRho * 4.0 / 3.0 * std::numbers::pi * kR * kR * kR;
  return sphere_on_floor(0, 0, 0.5, 0.3, mu_r, 2e-7, tool::make_plane(), Vec3::Zero(),
                         {g * std::sin(theta), 0, -g * std::cos(theta)},
                         kR - seated_overlap(m * g * std::cos(theta)));
}

TEST_CASE("Rolling friction holds a sphere on an incline below its angle and not above",
          "[verification][rolling]") {
  // Type A on an incline: the sphere stays where tan θ ≤ μr; above, it rolls down at
  // a = 5/7 g (sin θ − μr cos θ) (m a = m g sin θ − F, I a/R = F R − μr m g cos θ R).
  const double mu_r = 0.05, g = 9.81;
  const double free_rolling = 5.0 / 7.0 * g;  // per unit sin θ, with no rolling friction
  {
    const double theta = std::atan(0.5 * mu_r);
    auto sim = sphere_on_incline(theta, mu_r, g);
    sim.run(20000);  // the seating settles
    const double t0 = sim.time(), x0 = sim.particles().position[0].x();
    double spin = 0;
    for (int k = 0; k < 100000; ++k) {
      sim.step();
      spin = std::max(spin, sim.motion().angular_velocity[0].norm());
    }
    const double t = sim.time() - t0;
    const double moved = std::abs(sim.particles().position[0].x() - x0);
    const double would_roll = 0.5 * free_rolling * std::sin(theta) * t * t;
    record_verification("4 rolling", "held on an incline, tan θ = μr/2: travel", "0 (of ½ a₀ t²)",
                        1e-3, moved / would_roll);
    // Held, the spin stays zero; a torque taken explicitly would flip it by μr m g cos θ R Δt/I
    // = 2.4e-4 rad/s every step.
    CHECK(spin < 1e-9);
  }
  {
    const double theta = std::atan(2 * mu_r);
    auto sim = sphere_on_incline(theta, mu_r, g);
    sim.run(20000);
    const double t0 = sim.time(), v0 = sim.motion().velocity[0].x();
    sim.run(100000);
    const double a = (sim.motion().velocity[0].x() - v0) / (sim.time() - t0);
    const double expected = free_rolling * (std::sin(theta) - mu_r * std::cos(theta));
    record_verification("4 rolling", "rolling down an incline, tan θ = 2μr",
                        "5/7 g (sin θ − μr cos θ)", 0.01, (a - expected) / expected);
  }
}

TEST_CASE("A sphere on a triangle-mesh plane behaves as on the analytic plane",
          "[verification][mesh]") {
  const double v = 0.1, m = kRho * 4.0 / 3.0 * std::numbers::pi * kR * kR * kR;
  const double dt = hertz(m, kR, effective_modulus(kG, kNu, 7.9e10, 0.3), v).duration / 2000;
  const double big = 1.0;  // two triangles, their shared diagonal under the impact point
  std::vector<Vec3> vertices = {{-big, -big, 0}, {big, -big, 0}, {big, big, 0}, {-big, big, 0}};
  std::vector<std::array<std::size_t, 3>> triangles = {{0, 1, 2}, {0, 2, 3}};
  auto on_plane = sphere_on_floor(v, 0.3 * v, 0.3, 0.5, 0.02, dt, tool::make_plane());
  auto on_mesh =
      sphere_on_floor(v, 0.3 * v, 0.3, 0.5, 0.02, dt, tool::make_mesh(vertices, triangles));
  double peak_plane = 0, peak_mesh = 0;
  for (int k = 0; k < 6000; ++k) {
    on_plane.step(), on_mesh.step();
    peak_plane = std::max(peak_plane, -on_plane.tools()[0].sensor().force.z());
    peak_mesh = std::max(peak_mesh, -on_mesh.tools()[0].sensor().force.z());
  }
  REQUIRE(peak_plane > 0);
  const auto rel = [](double a, double b) { return (a - b) / b; };
  record_verification("8 mesh", "peak normal force", "analytic plane", 1e-3,
                      rel(peak_mesh, peak_plane));
  record_verification("8 mesh", "rebound velocity", "analytic plane", 1e-3,
                      (on_mesh.motion().velocity[0] - on_plane.motion().velocity[0]).norm() /
                          on_plane.motion().velocity[0].norm());
  record_verification(
      "8 mesh", "rebound spin", "analytic plane", 1e-3,
      rel(on_mesh.motion().angular_velocity[0].y(), on_plane.motion().angular_velocity[0].y()));
}

TEST_CASE("A tool's sensor reads the force and torque of a resting sphere",
          "[verification][mesh]") {
  // A sphere resting under gravity on a plane, 3 mm off the plane's origin along x: the plane
  // carries its weight, and the torque about the origin is the weight times the offset.
  const double g = 9.81, offset = 3e-3, m = kRho * 4.0 / 3.0 * std::numbers::pi * kR * kR * kR;
  auto sim = sphere_on_floor(0, 0, 0.5, 0.3, 0.0, 2e-7, tool::make_plane(), {offset, 0, 0},
                             {0, 0, -g}, kR - seated_overlap(m * g));
  sim.run(50000);
  const tool::ToolSensor& s = sim.tools()[0].sensor();
  STALK_CHECK_REL(s.force.z(), -m * g, 1e-6);
  STALK_CHECK_REL(s.torque.y(), m * g * offset, 1e-6);
  CHECK(std::abs(s.torque.x()) < 1e-12 * m * g * offset);
  CHECK(s.n_contacts == 1);
}

TEST_CASE("A turning paddle sweeps a sphere and its work balances the energy",
          "[verification][tools]") {
  // A box paddle turning about z through a resting sphere: the tool's pose follows ω t, the
  // contact sees the paddle's surface velocity ω × r, and the work ω·T of the torque the
  // sphere exerts is what the sphere gains and the contact dissipates.
  SystemBuilder b;
  b.add({10e-3, 1.501e-3, 0}, kR, kRho);  // 1 µm above the paddle's face
  sim::Settings s;
  s.time_step = 2e-7;
  auto sim = make_simulation(b, two_materials(kG, kNu, 0.5, 0.3, 0.0, kRho), s);
  tool::Tool paddle("paddle", tool::make_box({15e-3, 0.5e-3, 2e-3}), 1, Vec3::Zero());
  paddle.motion().angular_velocity = {0, 0, 2.0};
  sim.add_tool(std::move(paddle));
  const double e0 = sim.energy().balance();
  sim.run(20000);  // 4 ms: 0.008 rad, the paddle's face moves 80 µm at the sphere
  const auto& t = sim.tools()[0];
  const Eigen::AngleAxisd turned(t.rotation());
  CHECK(std::abs(turned.angle() - 2.0 * sim.time()) < 1e-12);
  CHECK(sim.motion().velocity[0].y() > 0.01);  // pushed along the paddle's motion
  const sim::Energy e = sim.energy();
  CHECK(e.tool_work > 0);
  record_verification("7 conservation", "energy balance with a turning tool", "tool work ω·T", 1e-3,
                      (e.balance() - e0) / e.tool_work);
}

/// The energy balance after damped, sliding impacts at a coarse step (about ten steps in
/// contact), over the kinetic energy they began with.
double coarse_impact_balance(bool on_wall) {
  const double v = 0.5, m = kRho * 4.0 / 3.0 * std::numbers::pi * kR * kR * kR;
  const double g_other = on_wall ? 7.9e10 : kG, nu_other = on_wall ? 0.3 : kNu;
  const double e_star = effective_modulus(kG, kNu, g_other, nu_other);
  const double m_star = on_wall ? m : m / 2, r_star = on_wall ? kR : kR / 2;
  const double dt = hertz(m_star, r_star, e_star, v).duration / 10;
  SystemBuilder b;
  b.add({0, 0, 1.0001 * kR}, kR, kRho);
  if (!on_wall) b.add({0, 0, -1.0001 * kR}, kR, kRho);
  sim::Settings s;
  s.time_step = dt;
  s.gravity = Vec3::Zero();
  auto sim = make_simulation(b, two_materials(kG, kNu, 0.5, 0.3, 0.0, kRho), s);
  if (on_wall) sim.add_tool(tool::Tool("floor", tool::make_plane(), 1, Vec3::Zero()));
  sim.motion().velocity[0] = {0.3, 0, -v};
  if (!on_wall) sim.motion().velocity[1] = {-0.3, 0, v};
  sim.refresh();
  const double e0 = sim.energy().balance(), k0 = sim.energy().kinetic;
  sim.run(200);  // in contact for about 10 steps, then apart
  const sim::Energy e = sim.energy();
  INFO("kinetic left " << e.kinetic / k0 << ", dissipated in the contact "
                       << e.dissipated_contact / k0);
  CHECK(e.dissipated_contact > 0.3 * k0);  // e = 0.5 and sliding: most of it is lost
  CHECK(e.contact_strain == 0.0);          // apart again
  return (e.balance() - e0) / k0;
}

TEST_CASE("Damped sliding impacts at a coarse step balance their energy once apart",
          "[verification][conservation]") {
  // One contact at a time, resolved by ten steps only, with EDEM damping and Coulomb slip:
  // what it stores, does and dissipates adds up to the impact's energy, on a tool and between
  // spheres alike.
  record_verification("7 conservation", "energy balance of a coarse damped impact on a wall",
                      "E(0), all dissipation counted", 2e-3, coarse_impact_balance(true));
  record_verification("7 conservation", "energy balance of a coarse damped sphere impact",
                      "E(0), all dissipation counted", 2e-3, coarse_impact_balance(false));
}

}  // namespace
}  // namespace stalk::test
