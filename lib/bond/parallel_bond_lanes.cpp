// The lanes of parallel_bond_lanes.h. Their one loop body, update_body, is plain arithmetic (no
// branches, no calls but sqrt); update_lanes runs it on the lanes' own arrays and update_rows on
// the store's columns in place. Both are compiled three times by target_clones on x86-64 with
// GCC (base/lanes.h): for x86-64-v4 (AVX-512: eight lanes per register), x86-64-v3 (AVX2: four)
// and the baseline (SSE2: two), the best one the processor supports chosen when the program
// loads; elsewhere once, for the target. The file is built with -fno-math-errno, so that sqrt
// vectorizes, and the library with -ffp-contract=off, so that no clone fuses a multiply–add
// another does not (sqrt and division are correctly rounded in all): every clone gives the same
// bits.
#include "bond/parallel_bond_lanes.h"

#include <numbers>

#include "base/lanes.h"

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
void load_bodies_with(BondLanes& b, int n, At at, const BondColumns& c) {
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
  load_bodies_with(b, n, at, c);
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

STALK_LANE_CLONES bool load_bodies_rows(BondLanes& b, int n, std::size_t first,
                                        const BondColumns& c, double dt) {
  const auto at = [first](int l) { return first + l; };
  load_bodies_with(b, n, at, c);
  bool any = false;
  for (int l = 0; l < n; ++l) {
    // θ = ω̄ Δt as update_body forms it, so the test is needs_reference's, bit for bit.
    const double tx = 0.5 * (b.wi[0][l] + b.wj[0][l]) * dt,
                 ty = 0.5 * (b.wi[1][l] + b.wj[1][l]) * dt,
                 tz = 0.5 * (b.wi[2][l] + b.wj[2][l]) * dt;
    const Vec3& p = c.previous_normal[first + l];
    any |= !(tx * tx + ty * ty + tz * tz < detail::kSpinSeriesLimit) ||
           (p[0] == 0.0 && p[1] == 0.0 && p[2] == 0.0);
  }
  return any;
}

STALK_LANE_CLONES void store_rows(const BondLanes& b, int n, const std::uint32_t* row,
                                  const BondColumns& c) {
  with_rows(n, row, [&](auto at) { store_with(b, n, at, c); });
}

namespace {

// Where lane l's state, constants and outputs live: component d of a vector field at
// p[d·kD + l·kL] (the lanes' own arrays: kD = kLanes, kL = 1; a store's Vec3 rows from the
// chunk's first bond: kD = 1, kL = 3), a scalar field at p[l].
struct LaneFields {
  const double *fn, *mt, *fs, *mb, *previous;
  const double *kn, *ks, *kt, *kb, *inv_area, *inv_radius, *critical_normal, *critical_shear;
  double *new_fn, *new_mt, *new_fs, *new_mb, *normal, *force_i, *torque_i, *torque_j;
  double *tensile, *shearing;
};

template <std::size_t kD, std::size_t kL>
[[gnu::always_inline]] inline void update_body(BondLanes& b, const LaneFields& f, int n,
                                               double dt) {
  // Every operation in the order and grouping of parallel_bond.h (Eigen evaluates a 3-vector
  // expression component by component, and a dot product as (x x' + y y') + z z').
  const auto get = [](const double* p, int d, int l) { return p[d * kD + l * kL]; };
  const auto put = [](double* p, int l, double x, double y, double z) {
    p[l * kL] = x, p[kD + l * kL] = y, p[2 * kD + l * kL] = z;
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
    base::lane_cross(wix, wiy, wiz, aix, aiy, aiz, cix, ciy, ciz);
    base::lane_cross(wjx, wjy, wjz, ajx, ajy, ajz, cjx, cjy, cjz);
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
      base::lane_cross(tx, ty, tz, x, y, z, cx, cy, cz);
      base::lane_cross(tx, ty, tz, cx, cy, cz, ex, ey, ez);
      x = x + sa * cx + sb * ex, y = y + sa * cy + sb * ey, z = z + sa * cz + sb * ez;
    };
    double px = get(f.previous, 0, l), py = get(f.previous, 1, l), pz = get(f.previous, 2, l);
    spin(px, py, pz);
    double cx, cy, cz;
    base::lane_cross(px, py, pz, nx, ny, nz, cx, cy, cz);
    const double d = px * nx + py * ny + pz * nz, e = 1.0 / (1.0 + d);
    const auto tilt = [&](double& x, double& y, double& z) {
      double kx, ky, kz;
      base::lane_cross(cx, cy, cz, x, y, z, kx, ky, kz);
      const double ce = (cx * x + cy * y + cz * z) * e;
      const double rx = d * x + kx + ce * cx, ry = d * y + ky + ce * cy, rz = d * z + kz + ce * cz;
      const double rn = rx * nx + ry * ny + rz * nz;
      x = rx - rn * nx, y = ry - rn * ny, z = rz - rn * nz;
    };
    double fsx = get(f.fs, 0, l), fsy = get(f.fs, 1, l), fsz = get(f.fs, 2, l);
    double mbx = get(f.mb, 0, l), mby = get(f.mb, 1, l), mbz = get(f.mb, 2, l);
    spin(fsx, fsy, fsz), tilt(fsx, fsy, fsz);
    spin(mbx, mby, mbz), tilt(mbx, mby, mbz);

    // 2. The increments.
    const double vn = vx * nx + vy * ny + vz * nz;
    const double wn = ox * nx + oy * ny + oz * nz;
    const double ks = f.ks[l] * dt, kb = f.kb[l] * dt;
    const double fn = f.fn[l] + f.kn[l] * vn * dt;
    const double mt = f.mt[l] - f.kt[l] * wn * dt;
    fsx = fsx - ks * (vx - vn * nx), fsy = fsy - ks * (vy - vn * ny);
    fsz = fsz - ks * (vz - vn * nz);
    mbx = mbx - kb * (ox - wn * nx), mby = mby - kb * (oy - wn * ny);
    mbz = mbz - kb * (oz - wn * nz);
    f.new_fn[l] = fn, f.new_mt[l] = mt;
    put(f.new_fs, l, fsx, fsy, fsz);
    put(f.new_mb, l, mbx, mby, mbz);
    put(f.normal, l, nx, ny, nz);

    // 3. Loads: F_j = −fn n + Fs, F_i = −F_j, M = Mt n + Mb,
    // T_i = (x_c − x_i) × F_i + M, T_j = (x_c − x_j) × F_j − M.
    const double fjx = -fn * nx + fsx, fjy = -fn * ny + fsy, fjz = -fn * nz + fsz;
    const double fix = -fjx, fiy = -fjy, fiz = -fjz;
    const double mx = mt * nx + mbx, my = mt * ny + mby, mz = mt * nz + mbz;
    double tix, tiy, tiz, tjx, tjy, tjz;
    base::lane_cross(aix, aiy, aiz, fix, fiy, fiz, tix, tiy, tiz);
    base::lane_cross(ajx, ajy, ajz, fjx, fjy, fjz, tjx, tjy, tjz);
    put(f.force_i, l, fix, fiy, fiz);
    put(f.torque_i, l, tix + mx, tiy + my, tiz + mz);
    put(f.torque_j, l, tjx - mx, tjy - my, tjz - mz);

    // 4. Failure indices: σ = (fn + 4|Mb|/R)/A, τ = (|Fs| + 2|Mt|/R)/A, over σc and τc.
    const double mb_norm = std::sqrt(mbx * mbx + mby * mby + mbz * mbz);
    const double fs_norm = std::sqrt(fsx * fsx + fsy * fsy + fsz * fsz);
    const double tensile_stress = (fn + 4.0 * mb_norm * f.inv_radius[l]) * f.inv_area[l];
    const double shear_stress = (fs_norm + 2.0 * std::abs(mt) * f.inv_radius[l]) * f.inv_area[l];
    f.tensile[l] = tensile_stress / f.critical_normal[l];
    f.shearing[l] = shear_stress / f.critical_shear[l];
  }
}

}  // namespace

STALK_LANE_CLONES void update_lanes(BondLanes& b, int n, double dt) {
  const LaneFields f{b.fn,
                     b.mt,
                     b.fs[0],
                     b.mb[0],
                     b.previous_normal[0],
                     b.kn,
                     b.ks,
                     b.kt,
                     b.kb,
                     b.inv_area,
                     b.inv_radius,
                     b.critical_normal_stress,
                     b.critical_shear_stress,
                     b.new_fn,
                     b.new_mt,
                     b.new_fs[0],
                     b.new_mb[0],
                     b.normal[0],
                     b.force_i[0],
                     b.torque_i[0],
                     b.torque_j[0],
                     b.tensile,
                     b.shearing};
  update_body<kLanes, 1>(b, f, n, dt);
}

STALK_LANE_CLONES void update_rows(BondLanes& b, int n, std::size_t first, const BondColumns& c,
                                   double dt) {
  const BondConstants& k = *c.constants;
  const auto row = [first](Vec3* v) { return v[first].data(); };
  // In place: each lane reads its row before it writes it, and no two lanes share a row.
  const LaneFields f{c.normal_force + first,
                     c.twisting_moment + first,
                     row(c.shear_force),
                     row(c.bending_moment),
                     row(c.previous_normal),
                     k.normal.data() + first,
                     k.shear.data() + first,
                     k.twisting.data() + first,
                     k.bending.data() + first,
                     k.inv_area.data() + first,
                     k.inv_radius.data() + first,
                     k.critical_normal_stress.data() + first,
                     k.critical_shear_stress.data() + first,
                     c.normal_force + first,
                     c.twisting_moment + first,
                     row(c.shear_force),
                     row(c.bending_moment),
                     row(c.previous_normal),
                     row(c.force_i),
                     row(c.torque_i),
                     row(c.torque_j),
                     c.tensile_index + first,
                     c.shear_index + first};
  update_body<1, 3>(b, f, n, dt);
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
