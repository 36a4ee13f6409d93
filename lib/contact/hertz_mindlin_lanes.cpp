// The lanes of hertz_mindlin_lanes.h: one loop body in plain arithmetic (selects, no branches,
// no calls but sqrt), compiled three times by target_clones on x86-64 with GCC (x86-64-v4,
// x86-64-v3 and the baseline, as parallel_bond_lanes.cpp: base/lanes.h), with -fno-math-errno and
// -fno-trapping-math, in a library built with -ffp-contract=off (lib/CMakeLists.txt).
#include "contact/hertz_mindlin_lanes.h"

#include <cmath>

#include "base/lanes.h"

namespace stalk::contact {

STALK_LANE_CLONES void update_contact_lanes(ContactLanes& c, int n, double dt, double step) {
  // Each operation in the order and grouping of the scalar code (Eigen evaluates a 3-vector
  // expression component by component, a dot product as (x x' + y y') + z z', a cross product
  // as (a_y b_z − a_z b_y, a_z b_x − a_x b_z, a_x b_y − a_y b_x)).
#pragma omp simd
  for (int l = 0; l < n; ++l) {
    // Kinematics (the step loop's contact row).
    const double dx = c.d[0][l], dy = c.d[1][l], dz = c.d[2][l];
    const double distance = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double overlap = c.ri[l] + c.rj[l] - distance;
    const double nx = dx / distance, ny = dy / distance, nz = dz / distance;
    const double si = -(c.ri[l] - 0.5 * overlap), sj = c.rj[l] - 0.5 * overlap;
    const double aix = si * nx, aiy = si * ny, aiz = si * nz;
    const double ajx = sj * nx, ajy = sj * ny, ajz = sj * nz;
    double cix, ciy, ciz, cjx, cjy, cjz;
    base::lane_cross(c.wi[0][l], c.wi[1][l], c.wi[2][l], aix, aiy, aiz, cix, ciy, ciz);
    base::lane_cross(c.wj[0][l], c.wj[1][l], c.wj[2][l], ajx, ajy, ajz, cjx, cjy, cjz);
    const double vx = c.vi[0][l] + cix - c.vj[0][l] - cjx;
    const double vy = c.vi[1][l] + ciy - c.vj[1][l] - cjy;
    const double vz = c.vi[2][l] + ciz - c.vj[2][l] - cjz;

    // hertz_mindlin(): stiffnesses, normal force.
    const bool touching = overlap > 0;
    const double m = c.m_star[l];
    const double sn = 2 * c.youngs[l] * std::sqrt(c.r_star[l] * overlap);
    const double st_raw = 8 * c.shear[l] * std::sqrt(c.r_star[l] * overlap);
    const double vn = vx * nx + vy * ny + vz * nz;
    const double vtx = vx - vn * nx, vty = vy - vn * ny, vtz = vz - vn * nz;
    const double elastic_raw = sn * overlap * (2.0 / 3.0);
    const double damper_n = c.normal_damping[l] * std::sqrt(sn * m);
    const double fn_raw = elastic_raw - damper_n * vn;
    const double fn = touching & (0.0 < fn_raw) ? fn_raw : 0.0;

    // The spring, rotated into the plane with its length kept, then incremented.
    double sx = c.spring[0][l], sy = c.spring[1][l], sz = c.spring[2][l];
    const double length = std::sqrt(sx * sx + sy * sy + sz * sz);
    const double along = sx * nx + sy * ny + sz * nz;
    sx = sx - along * nx, sy = sy - along * ny, sz = sz - along * nz;
    const double projected = std::sqrt(sx * sx + sy * sy + sz * sz);
    const double ratio = length / projected;          // every quotient is formed before its select
    const double keep = projected > 0 ? ratio : 1.0;  // ×1 is exact
    sx = sx * keep, sy = sy * keep, sz = sz * keep;
    sx = sx + vtx * dt, sy = sy + vty * dt, sz = sz + vtz * dt;

    // Tangential force and the Coulomb cap (sliding: the spring matches the capped force).
    const double damper_t = c.tangential_damping[l] * std::sqrt(st_raw * m);
    double ftx = -st_raw * sx - damper_t * vtx, fty = -st_raw * sy - damper_t * vty,
           ftz = -st_raw * sz - damper_t * vtz;
    const double cap = c.static_friction[l] * fn;
    const double magnitude = std::sqrt(ftx * ftx + fty * fty + ftz * ftz);
    // cap ≥ 0 (μs ≥ 0 by the material schema, fn ≥ 0), so sliding implies magnitude > 0 and
    // the quotient below is the scalar kernel's; its other lanes' values are not selected.
    const bool sliding = magnitude > cap;
    const double scale = cap / magnitude;
    const double gx = ftx * scale, gy = fty * scale, gz = ftz * scale;
    const double hx = -(gx + damper_t * vtx) / st_raw, hy = -(gy + damper_t * vty) / st_raw,
                 hz = -(gz + damper_t * vtz) / st_raw;
    ftx = sliding ? gx : ftx, fty = sliding ? gy : fty, ftz = sliding ? gz : ftz;
    sx = sliding ? hx : sx, sy = sliding ? hy : sy, sz = sliding ? hz : sz;

    // No overlap: no force, the spring reset (the scalar kernel's early return).
    const double st = touching ? st_raw : 0.0, elastic = touching ? elastic_raw : 0.0;
    sx = touching ? sx : 0.0, sy = touching ? sy : 0.0, sz = touching ? sz : 0.0;
    const double fx = touching ? fn * nx + ftx : 0.0, fy = touching ? fn * ny + fty : 0.0,
                 fz = touching ? fn * nz + ftz : 0.0;

    // The row: loads, energy, dissipation.
    double tix, tiy, tiz, tjx, tjy, tjz;
    base::lane_cross(aix, aiy, aiz, fx, fy, fz, tix, tiy, tiz);
    base::lane_cross(ajx, ajy, ajz, -fx, -fy, -fz, tjx, tjy, tjz);
    const double energy = 0.4 * elastic * overlap + 0.5 * st * (sx * sx + sy * sy + sz * sz);
    const double power = (c.old_force[0][l] + fx) * vx + (c.old_force[1][l] + fy) * vy +
                         (c.old_force[2][l] + fz) * vz;
    c.dissipated[l] = -0.5 * power * step - (energy - c.old_energy[l]);
    c.spring[0][l] = sx, c.spring[1][l] = sy, c.spring[2][l] = sz;
    c.overlap[l] = overlap, c.normal_force[l] = fn;
    c.force[0][l] = fx, c.force[1][l] = fy, c.force[2][l] = fz;
    c.torque_i[0][l] = tix, c.torque_i[1][l] = tiy, c.torque_i[2][l] = tiz;
    c.torque_j[0][l] = tjx, c.torque_j[1][l] = tjy, c.torque_j[2][l] = tjz;
    c.rolling[l] = c.rolling_friction[l] * fn, c.energy[l] = energy;
  }
}

}  // namespace stalk::contact
