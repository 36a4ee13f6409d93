// The lanes of parallel_bond_lanes.h. update_lanes is one loop body over the lanes in plain
// arithmetic (no branches, no calls but sqrt), compiled twice by target_clones on x86-64 with
// GCC: for x86-64-v3 (AVX2: four lanes per register) and for the baseline (SSE2: two), the one
// the processor supports chosen when the program loads; elsewhere once, for the target. The
// file is built with -fno-math-errno, so that sqrt vectorizes, and -ffp-contract=off, so that
// no clone fuses a multiply–add the other does not (sqrt and division are correctly rounded in
// both): every clone gives the same bits.
#include "bond/parallel_bond_lanes.h"

#include <numbers>

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define STALK_LANE_CLONES __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define STALK_LANE_CLONES
#endif

namespace stalk::bond {

BondConstants::BondConstants(const store::BondStore& bonds) {
  const std::size_t n = bonds.size();
  for (auto* c : {&normal, &shear, &twisting, &bending, &inv_area, &inv_radius,
                  &critical_normal_stress, &critical_shear_stress})
    c->resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const BondParameters p = parameters_of(bonds, k);
    const double area = p.area(), radius = p.radius;
    normal[k] = p.normal_stiffness * area;
    shear[k] = p.shear_stiffness * area;
    twisting[k] = p.shear_stiffness * p.polar_moment();
    bending[k] = p.normal_stiffness * p.bending_moment_of_area();
    inv_area[k] = 1.0 / area, inv_radius[k] = 1.0 / radius;
    critical_normal_stress[k] = p.critical_normal_stress;
    critical_shear_stress[k] = p.critical_shear_stress;
  }
}

namespace {

// Field-by-field copies between the columns and the lanes, with the row of lane l given by
// at(l): a run of consecutive bonds (the usual chunk: no bond broken) makes each copy a
// strided loop the compiler vectorizes.
template <class At>
void load_with(BondLanes& b, int n, At at, const BondColumns& c) {
  const BondConstants& k = *c.constants;
  for (int l = 0; l < n; ++l) {
    const std::size_t r = at(l);
    b.fn[l] = c.normal_force[r], b.mt[l] = c.twisting_moment[r];
    b.kn[l] = k.normal[r], b.ks[l] = k.shear[r], b.kt[l] = k.twisting[r], b.kb[l] = k.bending[r];
    b.inv_area[l] = k.inv_area[r], b.inv_radius[l] = k.inv_radius[r];
    b.critical_normal_stress[l] = k.critical_normal_stress[r];
    b.critical_shear_stress[l] = k.critical_shear_stress[r];
  }
  for (int d = 0; d < 3; ++d)
    for (int l = 0; l < n; ++l) {
      const std::size_t r = at(l);
      b.fs[d][l] = c.shear_force[r][d], b.mb[d][l] = c.bending_moment[r][d];
      b.previous_normal[d][l] = c.previous_normal[r][d];
    }
  for (int l = 0; l < n; ++l) {
    const std::size_t r = at(l), i = c.i[r], j = c.j[r];
    b.ri[l] = c.radius[i], b.rj[l] = c.radius[j];
    for (int d = 0; d < 3; ++d) {
      b.xi[d][l] = c.position[i][d], b.xj[d][l] = c.position[j][d];
      b.vi[d][l] = c.velocity[i][d], b.vj[d][l] = c.velocity[j][d];
      b.wi[d][l] = c.angular_velocity[i][d], b.wj[d][l] = c.angular_velocity[j][d];
    }
  }
}

template <class At>
void store_with(const BondLanes& b, int n, At at, const BondColumns& c) {
  for (int l = 0; l < n; ++l) {
    const std::size_t r = at(l);
    c.normal_force[r] = b.new_fn[l], c.twisting_moment[r] = b.new_mt[l];
    c.tensile_index[r] = b.tensile[l], c.shear_index[r] = b.shearing[l];
  }
  for (int d = 0; d < 3; ++d)
    for (int l = 0; l < n; ++l) {
      const std::size_t r = at(l);
      c.shear_force[r][d] = b.new_fs[d][l], c.bending_moment[r][d] = b.new_mb[d][l];
      c.previous_normal[r][d] = b.normal[d][l], c.force_i[r][d] = b.force_i[d][l];
      c.torque_i[r][d] = b.torque_i[d][l], c.torque_j[r][d] = b.torque_j[d][l];
    }
}

/// f(at) with at(l) the row of lane l: first + l for a run of consecutive rows (rows ascend).
template <class F>
void with_rows(int n, const std::uint32_t* row, F f) {
  if (n == 0) return;
  if (row[n - 1] - row[0] == static_cast<std::uint32_t>(n - 1))
    f([first = std::size_t{row[0]}](int l) { return first + l; });
  else
    f([row](int l) { return std::size_t{row[l]}; });
}

}  // namespace

STALK_LANE_CLONES void load_rows(BondLanes& b, int n, const std::uint32_t* row,
                                 const BondColumns& c) {
  with_rows(n, row, [&](auto at) { load_with(b, n, at, c); });
}

STALK_LANE_CLONES void store_rows(const BondLanes& b, int n, const std::uint32_t* row,
                                  const BondColumns& c) {
  with_rows(n, row, [&](auto at) { store_with(b, n, at, c); });
}

STALK_LANE_CLONES void update_lanes(BondLanes& b, int n, double dt) {
  // Every operation in the order and grouping of parallel_bond.h (Eigen evaluates a 3-vector
  // expression component by component, and a dot product as (x x' + y y') + z z').
  const auto cross = [](double ax, double ay, double az, double bx, double by, double bz,
                        double& cx, double& cy, double& cz) {
    cx = ay * bz - az * by, cy = az * bx - ax * bz, cz = ax * by - ay * bx;
  };
#pragma omp simd
  for (int l = 0; l < n; ++l) {
    // Kinematics (bond_kinematics).
    const double dx = b.xj[0][l] - b.xi[0][l], dy = b.xj[1][l] - b.xi[1][l],
                 dz = b.xj[2][l] - b.xi[2][l];
    const double distance = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double nx = dx / distance, ny = dy / distance, nz = dz / distance;
    const double gap = distance - b.ri[l] - b.rj[l];
    const double si = b.ri[l] + 0.5 * gap, sj = -(b.rj[l] + 0.5 * gap);
    const double aix = si * nx, aiy = si * ny, aiz = si * nz;  // x_c − x_i
    const double ajx = sj * nx, ajy = sj * ny, ajz = sj * nz;  // x_c − x_j
    const double wix = b.wi[0][l], wiy = b.wi[1][l], wiz = b.wi[2][l];
    const double wjx = b.wj[0][l], wjy = b.wj[1][l], wjz = b.wj[2][l];
    double cix, ciy, ciz, cjx, cjy, cjz;
    cross(wix, wiy, wiz, aix, aiy, aiz, cix, ciy, ciz);
    cross(wjx, wjy, wjz, ajx, ajy, ajz, cjx, cjy, cjz);
    // v = (v_j + ω_j × (x_c − x_j)) − (v_i + ω_i × (x_c − x_i))
    const double vx = (b.vj[0][l] + cjx) - (b.vi[0][l] + cix);
    const double vy = (b.vj[1][l] + cjy) - (b.vi[1][l] + ciy);
    const double vz = (b.vj[2][l] + cjz) - (b.vi[2][l] + ciz);
    const double ox = wix - wjx, oy = wiy - wjy, oz = wiz - wjz;  // ω = ω_i − ω_j
    const double tx = 0.5 * (wix + wjx) * dt, ty = 0.5 * (wiy + wjy) * dt,
                 tz = 0.5 * (wiz + wjz) * dt;  // θ = ω̄ Δt

    // 1. The spin (Rodrigues by its series), then the tilt from the spun n_prev onto n, then
    // the projection onto the plane (round-off only), each in place.
    const double t2 = tx * tx + ty * ty + tz * tz;
    const double sa = 1.0 - t2 / 6.0 * (1.0 - t2 / 20.0);
    const double sb = 0.5 - t2 / 24.0 * (1.0 - t2 / 30.0);
    b.spin2[l] = t2;
    const auto spin = [&](double& x, double& y, double& z) {
      double cx, cy, cz, ex, ey, ez;
      cross(tx, ty, tz, x, y, z, cx, cy, cz);
      cross(tx, ty, tz, cx, cy, cz, ex, ey, ez);
      x = x + sa * cx + sb * ex, y = y + sa * cy + sb * ey, z = z + sa * cz + sb * ez;
    };
    double px = b.previous_normal[0][l], py = b.previous_normal[1][l], pz = b.previous_normal[2][l];
    spin(px, py, pz);
    double cx, cy, cz;
    cross(px, py, pz, nx, ny, nz, cx, cy, cz);
    const double d = px * nx + py * ny + pz * nz, e = 1.0 / (1.0 + d);
    const auto tilt = [&](double& x, double& y, double& z) {
      double kx, ky, kz;
      cross(cx, cy, cz, x, y, z, kx, ky, kz);
      const double ce = (cx * x + cy * y + cz * z) * e;
      const double rx = d * x + kx + ce * cx, ry = d * y + ky + ce * cy, rz = d * z + kz + ce * cz;
      const double rn = rx * nx + ry * ny + rz * nz;
      x = rx - rn * nx, y = ry - rn * ny, z = rz - rn * nz;
    };
    double fsx = b.fs[0][l], fsy = b.fs[1][l], fsz = b.fs[2][l];
    double mbx = b.mb[0][l], mby = b.mb[1][l], mbz = b.mb[2][l];
    spin(fsx, fsy, fsz), tilt(fsx, fsy, fsz);
    spin(mbx, mby, mbz), tilt(mbx, mby, mbz);

    // 2. The increments.
    const double vn = vx * nx + vy * ny + vz * nz;
    const double wn = ox * nx + oy * ny + oz * nz;
    const double ks = b.ks[l] * dt, kb = b.kb[l] * dt;
    const double fn = b.fn[l] + b.kn[l] * vn * dt;
    const double mt = b.mt[l] - b.kt[l] * wn * dt;
    fsx = fsx - ks * (vx - vn * nx), fsy = fsy - ks * (vy - vn * ny);
    fsz = fsz - ks * (vz - vn * nz);
    mbx = mbx - kb * (ox - wn * nx), mby = mby - kb * (oy - wn * ny);
    mbz = mbz - kb * (oz - wn * nz);
    b.new_fn[l] = fn, b.new_mt[l] = mt;
    b.new_fs[0][l] = fsx, b.new_fs[1][l] = fsy, b.new_fs[2][l] = fsz;
    b.new_mb[0][l] = mbx, b.new_mb[1][l] = mby, b.new_mb[2][l] = mbz;
    b.normal[0][l] = nx, b.normal[1][l] = ny, b.normal[2][l] = nz;

    // 3. Loads: F_j = −fn n + Fs, F_i = −F_j, M = Mt n + Mb,
    // T_i = (x_c − x_i) × F_i + M, T_j = (x_c − x_j) × F_j − M.
    const double fjx = -fn * nx + fsx, fjy = -fn * ny + fsy, fjz = -fn * nz + fsz;
    const double fix = -fjx, fiy = -fjy, fiz = -fjz;
    const double mx = mt * nx + mbx, my = mt * ny + mby, mz = mt * nz + mbz;
    double tix, tiy, tiz, tjx, tjy, tjz;
    cross(aix, aiy, aiz, fix, fiy, fiz, tix, tiy, tiz);
    cross(ajx, ajy, ajz, fjx, fjy, fjz, tjx, tjy, tjz);
    b.force_i[0][l] = fix, b.force_i[1][l] = fiy, b.force_i[2][l] = fiz;
    b.torque_i[0][l] = tix + mx, b.torque_i[1][l] = tiy + my, b.torque_i[2][l] = tiz + mz;
    b.torque_j[0][l] = tjx - mx, b.torque_j[1][l] = tjy - my, b.torque_j[2][l] = tjz - mz;

    // 4. Failure indices: σ = (fn + 4|Mb|/R)/A, τ = (|Fs| + 2|Mt|/R)/A, over σc and τc.
    const double mb_norm = std::sqrt(mbx * mbx + mby * mby + mbz * mbz);
    const double fs_norm = std::sqrt(fsx * fsx + fsy * fsy + fsz * fsz);
    const double tensile_stress = (fn + 4.0 * mb_norm * b.inv_radius[l]) * b.inv_area[l];
    const double shear_stress = (fs_norm + 2.0 * std::abs(mt) * b.inv_radius[l]) * b.inv_area[l];
    b.tensile[l] = tensile_stress / b.critical_normal_stress[l];
    b.shearing[l] = shear_stress / b.critical_shear_stress[l];
  }
}

void update_lane_reference(BondLanes& b, int l, const BondParameters& p, double dt) {
  BodyMotion i, j;
  for (int c = 0; c < 3; ++c) {
    i.position[c] = b.xi[c][l], j.position[c] = b.xj[c][l];
    i.velocity[c] = b.vi[c][l], j.velocity[c] = b.vj[c][l];
    i.angular_velocity[c] = b.wi[c][l], j.angular_velocity[c] = b.wj[c][l];
  }
  i.radius = b.ri[l], j.radius = b.rj[l];
  const Vec3 previous(b.previous_normal[0][l], b.previous_normal[1][l], b.previous_normal[2][l]);
  const BondState old{b.fn[l], Vec3(b.fs[0][l], b.fs[1][l], b.fs[2][l]), b.mt[l],
                      Vec3(b.mb[0][l], b.mb[1][l], b.mb[2][l])};
  BondParameters elastic = p;
  elastic.damping_ratio = 0.0;
  const BondKinematics kin = bond_kinematics(i, j, previous, dt, false);
  const BondUpdate u = update_parallel_bond(elastic, old, kin);
  b.new_fn[l] = u.state.normal_force, b.new_mt[l] = u.state.twisting_moment;
  for (int c = 0; c < 3; ++c) {
    b.normal[c][l] = kin.normal[c];
    b.new_fs[c][l] = u.state.shear_force[c], b.new_mb[c][l] = u.state.bending_moment[c];
    b.force_i[c][l] = u.loads.force_i[c];
    b.torque_i[c][l] = u.loads.torque_i[c], b.torque_j[c][l] = u.loads.torque_j[c];
  }
  b.tensile[l] = u.failure.tensile_index, b.shearing[l] = u.failure.shear_index;
}

}  // namespace stalk::bond
