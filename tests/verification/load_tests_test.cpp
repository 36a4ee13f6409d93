// The load tests end to end (docs/verification.md, cases 10–12): bending a slender bonded
// beam against the beam value of its bonds, tension of a uniform tube against the strength of
// the bonds that cross its failing section, and the agreement of curve.csv, the last bonds
// frame and breaks.vtp on the number of broken bonds, read back through VTK's XML readers.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include "config/document.h"
#include "loadcase/driver.h"
#include "loadcase/rate_study.h"
#include "loadcase/registry.h"
#include "sim_support.h"

namespace stalk::test {
namespace {

namespace fs = std::filesystem;

loadcase::LoadCase read_case(const std::string& name) {
  const fs::path file = fs::path(STALK_SOURCE_DIR) / "tests/loadcases" / name;
  return loadcase::read_load_case(config::Document::load_file(file),
                                  material::Library(std::vector<std::filesystem::path>{}));
}

struct Lattice {
  int nx = 3, ny = 3, nz = 49;
  double r = 0.75e-3, bond_radius = 0.75e-3, sn = 1e10, st = 1e10;
};

/// Replaces the load case's specimen with a simple-cubic lattice beam along z (chains nx × ny,
/// spacing 2r), bonded to its axis neighbours, and places the fixture again.
void make_lattice(loadcase::LoadCase& lc, const Lattice& b) {
  SystemBuilder s;
  const double L = 2 * b.r;
  const double density = lc.scene.materials[0].density;
  for (int k = 0; k < b.nz; ++k)
    for (int j = 0; j < b.ny; ++j)
      for (int i = 0; i < b.nx; ++i)
        s.add({(i - 0.5 * (b.nx - 1)) * L, (j - 0.5 * (b.ny - 1)) * L, k * L}, b.r, density,
              1.2 * b.r);
  const auto id = [&](int i, int j, int k) {
    return static_cast<std::uint32_t>((k * b.ny + j) * b.nx + i);
  };
  for (int k = 0; k < b.nz; ++k)
    for (int j = 0; j < b.ny; ++j)
      for (int i = 0; i < b.nx; ++i) {
        if (i + 1 < b.nx) s.bond(id(i, j, k), id(i + 1, j, k), b.bond_radius, b.sn, b.st);
        if (j + 1 < b.ny) s.bond(id(i, j, k), id(i, j + 1, k), b.bond_radius, b.sn, b.st);
        if (k + 1 < b.nz) s.bond(id(i, j, k), id(i, j, k + 1), b.bond_radius, b.sn, b.st);
      }
  lc.scene.particles = std::move(s.particles);
  lc.scene.bonds = std::move(s.bonds);
  lc.scene.velocity.assign(lc.scene.particles.size(), Vec3::Zero());
  lc.scene.angular_velocity.assign(lc.scene.particles.size(), Vec3::Zero());
  lc.layer_names = {"lattice"}, lc.family_names = {"lattice"};
  lc.geometry = loadcase::measure(lc.scene, b.ny * L, 0.5 * b.ny * L);
  lc.position = 0.5 * (lc.geometry.lower.z() + lc.geometry.upper.z());
  loadcase::place_fixtures(lc);
}

/// Cells of a .vtp file, and how many have `array` equal to `value`.
std::pair<long, long> count_cells(const fs::path& file, const char* array, double value) {
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkPolyData* data = reader->GetOutput();
  REQUIRE(data != nullptr);
  long n = 0;
  if (vtkDataArray* a = data->GetCellData()->GetArray(array))
    for (vtkIdType c = 0; c < a->GetNumberOfTuples(); ++c)
      n += a->GetTuple1(c) == value ? 1 : 0;
  return {data->GetNumberOfCells(), n};
}

/// The file of the last DataSet of a .pvd collection.
fs::path last_frame(const fs::path& pvd) {
  std::ifstream in(pvd);
  std::string line, file;
  while (std::getline(in, line))
    if (const auto at = line.find("file=\""); at != std::string::npos)
      file = line.substr(at + 6, line.find('"', at + 6) - at - 6);
  REQUIRE_FALSE(file.empty());
  return pvd.parent_path() / file;
}

TEST_CASE("bending a slender bonded beam gives E = Sn·L through Eq. (2)", "[verification][load]") {
  loadcase::LoadCase lc = read_case("beam_bend.yaml");
  const Lattice b;
  make_lattice(lc, b);
  const fs::path out = fresh_folder("beam-bend");
  loadcase::RunControl control;
  control.frames = false, control.plot = false;
  const loadcase::RunResult r = loadcase::run_load_case(lc, out, control);
  REQUIRE(r.status == "finished");

  // The beam of the bonds: E = Sn·L, I = Σ A_b y² + n I_b over the n = nx·ny chains (y about
  // the centroid, bending about x), each chain a column of bonds of area A_b = π R_b².
  const double L = 2 * b.r, area = std::numbers::pi * b.bond_radius * b.bond_radius;
  double inertia = 0.0;
  for (int j = 0; j < b.ny; ++j) {
    const double y = (j - 0.5 * (b.ny - 1)) * L;
    inertia += b.nx * (area * y * y + 0.25 * area * b.bond_radius * b.bond_radius);
  }
  const double e_beam = b.sn * L;
  // Eq. (2) with the section of the bonds: E = k L1³/(48 I) = EI / I.
  const double rigidity = r.summary["derived"]["bend"]["flexural_rigidity"].get<double>();
  const double e_eq2 = rigidity / inertia;
  INFO("E from Eq. (2) " << e_eq2 << " Pa, beam value Sn·L " << e_beam << " Pa, fit R² "
                         << r.summary["derived"]["initial_stiffness"]["r_squared"]);
  record_verification("10 bend", "E from Eq. (2), lattice beam", "Sn·L, I of the bonds", 0.10,
                      e_eq2 / e_beam - 1);
}

TEST_CASE("tension of a uniform tube peaks at the strength of the bonds crossing a section",
          "[verification][load]") {
  loadcase::LoadCase lc = read_case("tube_tension.yaml");
  const fs::path out = fresh_folder("tube-tension");
  const loadcase::RunResult r = loadcase::run_load_case(lc, out);
  REQUIRE(r.status == "finished");

  // Bound: in pure tension a bond fails at fn = σc·A_b, so no section can carry more than the
  // sum of σc·π R_b² over the bonds that cross it; the weakest free section between the grips
  // sets the bound. Expected: F_peak within 15 % below it and at most 2 % above it (dynamic
  // overshoot of the drive).
  const auto& p = lc.scene.particles;
  const auto& bonds = lc.scene.bonds;
  const double z_lo = lc.geometry.lower.z() + lc.fixture.grip_length;
  const double z_hi = lc.geometry.upper.z() - lc.fixture.grip_length;
  double bound = std::numeric_limits<double>::infinity();
  for (double z = z_lo; z < z_hi; z += 0.25 * p.radius[0]) {
    double sum = 0.0;
    for (std::size_t k = 0; k < bonds.size(); ++k) {
      const double a = p.position[bonds.i[k]].z(), c = p.position[bonds.j[k]].z();
      if (std::min(a, c) < z && z < std::max(a, c))
        sum +=
            bonds.critical_normal_stress[k] * std::numbers::pi * bonds.radius[k] * bonds.radius[k];
    }
    if (sum > 0) bound = std::min(bound, sum);
  }
  const double peak = r.summary["derived"]["peak_force"].get<double>();
  INFO("peak " << peak << " N, bound " << bound << " N");
  CHECK(peak <= 1.02 * bound);
  CHECK(peak >= 0.85 * bound);
  record_verification("11 tension", "peak force, uniform tube", "Σ σc π R_b² across a section",
                      0.15, peak / bound - 1);

  SECTION("curve.csv, the last bonds frame and breaks.vtp agree on the broken bonds") {
    const long broken = r.summary["broken_bonds"].get<long>();
    REQUIRE(broken > 0);
    CHECK(r.curve.broken.back() == broken);
    std::ifstream csv(out / "curve.csv");
    std::string line, last;
    while (std::getline(csv, line))
      if (!line.empty()) last = line;
    std::vector<std::string> cells;
    std::stringstream row(last);
    for (std::string c; std::getline(row, c, ',');)
      cells.push_back(c);
    CHECK(std::stol(cells.at(6)) == broken);
    const auto [n_cells, n_status2] = count_cells(last_frame(out / "bonds.pvd"), "status", 2);
    CHECK(n_cells == static_cast<long>(bonds.size()));
    CHECK(n_status2 == broken);
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName((out / "breaks.vtp").c_str());
    reader->Update();
    CHECK(reader->GetOutput()->GetNumberOfPoints() == broken);
    for (const char* pvd : {"particles.pvd", "bonds.pvd"}) {
      vtkNew<vtkXMLPolyDataReader> frame;
      frame->SetFileName(last_frame(out / pvd).c_str());
      frame->Update();
      CHECK(frame->GetOutput()->GetNumberOfPoints() > 0);
    }
  }
}

TEST_CASE("a rate study runs v, v/2 and v/4 and the elastic tube converges", "[load]") {
  loadcase::LoadCase lc = read_case("tube_tension.yaml");
  lc.stop.displacement = 0.3e-3, lc.stop.drop_to = 0.0;
  const fs::path out = fresh_folder("rate-study");
  loadcase::RunControl control;
  control.frames = false, control.plot = false;
  const loadcase::RateStudy s = loadcase::run_rate_study(lc, out, control);
  REQUIRE(s.points.size() == 3);
  for (int k = 0; k < 3; ++k) {
    CHECK(s.points[k].speed == Approx(lc.speed / (1 << k)));
    // Each run reached the stop displacement at its own speed: the grip really moved slower.
    const auto j = nlohmann::json::parse(
        std::ifstream(out / ("speed_" + std::to_string(1 << k)) / "summary.json"));
    const double d = j["derived"]["final_displacement"].get<double>();
    CHECK(d == Approx(0.3e-3).epsilon(0.01));
    const double t_expected = d / s.points[k].speed;  // grips start at once: no gap
    CHECK(j["simulated_time"].get<double>() == Approx(t_expected).epsilon(0.05));
  }
  // Below the bonds' strength the tube is elastic: its stiffness does not depend on the rate.
  CHECK(s.stiffness_change[0] < loadcase::kRateTolerance);
  CHECK(s.converged);
  CHECK(fs::exists(out / "rate_study.md"));
}

TEST_CASE("a bowed tube fails in axial compression, the straight lattice does not", "[load]") {
  // The coarse weak-bond tube of the blind tests (1.0 mm spheres, σc = τc = 1 MPa) between
  // platens (docs/load-cases/compress.md): straight, its columns of spheres stay straight and it
  // reaches the stop without a broken bond; with the axis bowed by 0.5 mm (1/40 of its length)
  // it bends as it shortens, the bonds on the concave side fail and the force drops.
  const auto run = [](const std::string& bow) {
    loadcase::InputOverrides o;
    o.specimen = {"particle.radius=1.0 mm", "particle.contact_radius=1.2 mm",
                  "bonds.critical_normal_stress=1 MPa", "bonds.critical_shear_stress=1 MPa",
                  "outline.bow=" + bow};
    const fs::path file = fs::path(STALK_SOURCE_DIR) / "loadcases/compress.yaml";
    loadcase::LoadCase lc =
        loadcase::read_load_case(config::Document::load_file(file),
                                 material::Library(std::vector<std::filesystem::path>{}), o);
    lc.stop.displacement = 7e-3, lc.stop.drop_to = 0.8;
    loadcase::RunControl control;
    control.frames = false, control.plot = false;
    return loadcase::run_load_case(lc, fresh_folder("compress-bow-" + bow), control).summary;
  };
  const nlohmann::json straight = run("0 mm"), bowed = run("0.5 mm");
  INFO("straight: " << straight["derived"].dump());
  INFO("bowed: " << bowed["derived"].dump());
  CHECK(straight["status"].get<std::string>() == "finished");
  CHECK(bowed["status"].get<std::string>() == "finished");
  CHECK(straight["broken_bonds"].get<int>() == 0);
  CHECK(straight["stopped_because"].get<std::string>().find("displacement") != std::string::npos);
  CHECK(bowed["broken_bonds"].get<int>() > 100);
  CHECK(bowed["stopped_because"].get<std::string>().find("fell below") != std::string::npos);
  const double peak_straight = straight["derived"]["peak_force"].get<double>();
  const double peak_bowed = bowed["derived"]["peak_force"].get<double>();
  CHECK(peak_bowed < 0.5 * peak_straight);
  CHECK(bowed["derived"]["peak_displacement"].get<double>() < 5e-3);
}

TEST_CASE("the paper's step is above the loaded bound, yet the shear test keeps its energy",
          "[verification][load]") {
  // The finding of docs/load-cases/shear.md, pinned: at 1.57e-6 s (95 % of the unloaded bonds'
  // limit) the step is above the Gershgorin bound of the loaded specimen from the insert's
  // first touch, and the run warns so; but the bound is an upper estimate, and with rolling
  // friction resolved per step (theory §12) neither run creates energy to 3.2 mm of travel, and
  // both give the same force there. (Further on the bound falls to a quarter of the step: at
  // 50 mm/s the paper's step holds 1.2 times the work put in by 9.7 mm.)
  const fs::path file = fs::path(STALK_SOURCE_DIR) / "loadcases/shear.yaml";
  loadcase::LoadCase lc = loadcase::read_load_case(
      config::Document::load_file(file), material::Library(std::vector<std::filesystem::path>{}));
  lc.stop.displacement = 3.2e-3, lc.stop.drop_to = 0.0;
  loadcase::RunControl control;
  control.frames = false, control.plot = false;

  const loadcase::RunResult stable =
      loadcase::run_load_case(lc, fresh_folder("shear-auto"), control);
  const double ratio_stable = stable.summary["stored_over_work_max"].get<double>();
  INFO("automatic step " << stable.summary["time_step"] << " s: max stored/work " << ratio_stable);
  CHECK(ratio_stable < loadcase::kStoredOverWorkLimit);
  CHECK(stable.warnings.empty());
  CHECK_FALSE(stable.summary["stability"]["exceeded"].get<bool>());

  lc.scene.settings.time_step = 1.57e-6;
  const loadcase::RunResult paper =
      loadcase::run_load_case(lc, fresh_folder("shear-paper-step"), control);
  const double ratio_paper = paper.summary["stored_over_work_max"].get<double>();
  INFO("1.57e-6 s: max stored/work " << ratio_paper);
  CHECK(ratio_paper < loadcase::kStoredOverWorkLimit);
  const nlohmann::json& stability = paper.summary["stability"];
  INFO("1.57e-6 s: " << stability.dump());
  CHECK(stability["exceeded"].get<bool>());
  CHECK(stability["max_step_over_bound"].get<double>() > 2);
  REQUIRE(paper.warnings.size() == 1);
  CHECK(paper.warnings[0].find("exceeded the stability bound") != std::string::npos);
  const double f_stable = stable.summary["derived"]["peak_force"].get<double>();
  const double f_paper = paper.summary["derived"]["peak_force"].get<double>();
  INFO("force at 3.2 mm: " << f_stable << " N at the automatic step, " << f_paper
                           << " N at 1.57e-6 s");
  STALK_CHECK_REL(f_paper, f_stable, 0.01);
}

}  // namespace
}  // namespace stalk::test
