// `stalk diagnose` end to end on a dataset made in the test from the model itself with one
// effect the diagnosis model lacks: a fixture compliance of 3 µm/N in series with a coarse
// tomato stalk in tension and axial compression, three specimens per test of different
// diameters (10.3, 9.7 and 10 mm) and bond-stiffness scatter. The diagnosis must flag the gap,
// rank fixture_compliance first, estimate its strength (the recalibrated one within 15 %), and
// the model recalibrated with it must close more of the gap than recalibration alone, so that
// the verdict is "explained" by it.
#include <cmath>
#include <cstdlib>
#include <fstream>

#include <fmt/format.h>
#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include "diagnose/attribution.h"
#include "diagnose/effects.h"
#include "loadcase/curve_file.h"
#include "support.h"

namespace stalk::test {
namespace {

constexpr const char* kCoarse =
    " --set 'specimen.particle.radius=1.0 mm' --set 'specimen.particle.contact_radius=1.2 mm'";

/// One load case's replicates through a compliance of 3 µm/N, to the machine's 3 mm stop, and
/// their metadata.
void make_case(const std::filesystem::path& work, const std::filesystem::path& data,
               const std::string& test, const std::string& stop) {
  std::filesystem::create_directories(data / test);
  std::ofstream meta(data / test / "metadata.yaml");
  meta << "test: " << test << "\ndisplacement_unit: mm\nforce_unit: N\nspecimens:\n";
  const double diameters[] = {10.3, 9.7, 10.0};
  for (int k = 0; k < 3; ++k) {
    const auto run = work / fmt::format("{}{}", test, k);
    const std::string cmd = fmt::format(
        "{} {} --out {} --quiet --no-frames{} --set 'stop.displacement={}' --set "
        "'specimen.outline.diameter={} mm' --set specimen.bonds.scatter.stiffness_range=0.1 "
        "--set specimen.bonds.scatter.seed={} > /dev/null 2>&1",
        STALK_BINARY, test, run.string(), kCoarse, stop, diameters[k], k + 1);
    REQUIRE(std::system(cmd.c_str()) == 0);
    std::vector<double> d, f, d2, f2;
    REQUIRE(loadcase::read_curve_file(run, d, f));
    diagnose::compliant_curve(d, f, 3.0 * diagnose::kComplianceUnit, d2, f2);
    while (d2.back() > 3e-3)  // the machine's stop
      d2.pop_back(), f2.pop_back();
    std::ofstream csv(data / test / fmt::format("S{}.csv", k));
    csv << "displacement,force\n";
    for (std::size_t r = 0; r < d2.size(); ++r)
      csv << fmt::format("{:.6f},{:.6f}\n", 1e3 * d2[r], f2[r]);
    meta << fmt::format("  - {{id: S{0}, curve: S{0}.csv, diameter: {1} mm}}\n", k, diameters[k]);
  }
}

/// The tension case of both diagnoses, and their features and absorbed parameters.
constexpr const char* kTension =
    "  - {data: tension, case: tension, set: ['stop.displacement=3 mm']}\n";
constexpr const char* kFeaturesAbsorb =
    "features: [initial_stiffness, peak_force, work_to_peak]\n"
    "absorb:\n"
    "  - {key: specimen.bonds.normal_stiffness}\n"
    "  - {key: specimen.bonds.radius}\n";

/// Writes diag.yaml in `out` (the coarse model's `set` first, then `rest`), runs `stalk
/// diagnose` on it into out/run, and returns its diagnosis.json.
nlohmann::json diagnose_coarse(const std::filesystem::path& out, const std::string& name,
                               const std::string& rest) {
  {
    std::ofstream diag(out / "diag.yaml");
    diag << "name: " << name
         << "\ndataset: data\nset:\n"
            "  - 'specimen.particle.radius=1.0 mm'\n"
            "  - 'specimen.particle.contact_radius=1.2 mm'\n"
         << rest;
  }
  const std::string cmd =
      fmt::format("{} diagnose {} --out {} --quiet > {} 2>&1", STALK_BINARY,
                  (out / "diag.yaml").string(), (out / "run").string(), (out / "log.txt").string());
  REQUIRE(std::system(cmd.c_str()) == 0);
  return read_json(out / "run" / "diagnosis.json");
}

TEST_CASE("a diagnosis names the fixture compliance its data were made with", "[diagnose][slow]") {
  const auto out = fresh_folder("diagnose_recovery");
  make_case(out, out / "data", "tension", "3 mm");
  make_case(out, out / "data", "compress", "3 mm");
  const nlohmann::json j = diagnose_coarse(
      out, "recovery",
      std::string("load_cases:\n") + kTension +
          "  - {data: compress, case: compress, set: ['stop.displacement=3 mm']}\n" +
          kFeaturesAbsorb +
          "effects: [fixture_compliance, weak_interface, bast_core_stiffness]\n"
          "iterations: 1\n");
  INFO(j["verdict"] << " " << j["named_effect"]);

  // Where: compression, where the compliance acts, is flagged; the rows are all there.
  const auto& rows = j["where"]["rows"];
  CHECK(rows.size() == 6);
  bool compress_flagged = false;
  for (const auto& r : rows)
    if (r["load_case"] == "compress" && r["quantity"] == "initial_stiffness")
      compress_flagged = r["flagged"].get<bool>();
  CHECK(compress_flagged);
  // Which: fixture_compliance leads, with its strength near the 3 µm/N put in.
  CHECK(j["which"]["ranking"][0] == "fixture_compliance");
  CHECK(j["named_effect"] == "fixture_compliance");
  CHECK(j["linear_verdict"] != "undetermined");
  double strength = 0;
  for (const auto& e : j["which"]["effects"])
    if (e["effect"] == "fixture_compliance") strength = e["strength"].get<double>();
  // The signatures' linear estimate is one finite-difference step from the base model; the
  // recalibration steps on from it with the sensitivities run again.
  INFO("linear estimate of the compliance " << strength << " um/N");
  CHECK(std::abs(strength - 3.0) < 0.35 * 3.0);
  // The exported linear model gives back the attribution: Σ r² is the base χ², and r with
  // J's kept directions (σ ln 3 ≥ 1) projected out is the recalibrated χ² and, against the
  // compliance's column, its linear strength.
  const auto& linear = j["which"]["rows"];
  const auto n_rows = static_cast<Eigen::Index>(linear.size());
  REQUIRE(n_rows == j["which"]["n"].get<Eigen::Index>());
  REQUIRE(j["which"]["absorb"].size() == 2);
  const auto effects = j["which"]["effects"];
  Eigen::MatrixXd jac(n_rows, 2);
  Eigen::VectorXd resid(n_rows), compliance(n_rows);
  for (Eigen::Index i = 0; i < n_rows; ++i) {
    const auto& row = linear[static_cast<std::size_t>(i)];
    resid(i) = row["residual"].get<double>();
    for (Eigen::Index c = 0; c < 2; ++c)
      jac(i, c) = row["jacobian"][static_cast<std::size_t>(c)].get<double>();
    REQUIRE(row["signatures"].size() == effects.size());
    compliance(i) = row["signatures"][0].get<double>();  // the first effect listed
  }
  REQUIRE(effects[0]["effect"] == "fixture_compliance");
  CHECK(resid.squaredNorm() == Approx(j["which"]["chi2_base"].get<double>()).epsilon(1e-9));
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(jac * std::log(3.0), Eigen::ComputeThinU);
  const int kept = diagnose::kept_singular_values(svd.singularValues(), 1.0);
  const Eigen::MatrixXd u = svd.matrixU().leftCols(kept);
  const Eigen::VectorXd rp = resid - u * (u.transpose() * resid);
  const Eigen::VectorXd sp = compliance - u * (u.transpose() * compliance);
  CHECK(rp.squaredNorm() ==
        Approx(j["which"]["chi2_recalibrated"].get<double>()).epsilon(1e-6).margin(1e-9));
  CHECK(sp.dot(rp) / sp.squaredNorm() == Approx(strength).epsilon(1e-6));
  // How far: the effect closes more of the gap than recalibration alone.
  const auto& models = j["how_far"];
  REQUIRE(models.size() == 2);
  INFO("chi2 recalibrated " << models[0]["chi2"] << ", with the effect " << models[1]["chi2"]);
  CHECK(models[1]["chi2"].get<double>() < models[0]["chi2"].get<double>());
  // The recalibrated model is recalibrated from the base and again from the effect model's
  // best point with the effect removed, the lower χ²_t kept (theory §23.5).
  REQUIRE(models[0]["starts"].size() == 2);
  CHECK(models[0]["starts"][0]["start"] == models[0]["start"]);
  CHECK(models[0]["starts"][0]["chi2_t"] == models[0]["chi2_t"]);
  CHECK(models[0]["starts"][0]["chi2_t"].get<double>() <=
        models[0]["starts"][1]["chi2_t"].get<double>());
  CHECK(((models[0]["starts"][0]["start"] == "base" &&
          models[0]["starts"][1]["start"] == "recalibrated + fixture_compliance") ||
         (models[0]["starts"][1]["start"] == "base" &&
          models[0]["starts"][0]["start"] == "recalibrated + fixture_compliance")));
  // The effect model is recalibrated from the recalibrated one and from the base, the lower
  // χ²_t kept (theory §23.5).
  REQUIRE(models[1]["starts"].size() == 2);
  CHECK(models[1]["starts"][0]["chi2"] == models[1]["chi2"]);
  CHECK(models[1]["starts"][0]["chi2_t"] == models[1]["chi2_t"]);
  CHECK(models[1]["starts"][0]["chi2_t"].get<double>() <=
        models[1]["starts"][1]["chi2_t"].get<double>());
  CHECK(models[1]["starts"][0]["start"] != models[1]["starts"][1]["start"]);
  const double recalibrated = models[1]["strength"].get<double>();
  INFO("recalibrated compliance " << recalibrated << " um/N");
  CHECK(std::abs(recalibrated - 3.0) < 0.15 * 3.0);
  CHECK(j["verdict"] == "explained");
  CHECK(models[1]["closure"].get<double>() > 0.9);
  std::ifstream report(out / "run" / "report.md");
  const std::string md((std::istreambuf_iterator<char>(report)), std::istreambuf_iterator<char>());
  for (const char* section : {"## 1. Where the model disagrees", "## 2. Which effect explains it",
                              "## 3. How far the gap closes", "figures/gap_heatmap.png"})
    CHECK(md.find(section) != std::string::npos);
  std::filesystem::remove_all(out);
}

TEST_CASE("a diagnosis with a resolution run widens each row's SE by its unabsorbed change",
          "[diagnose][slow]") {
  // Tension alone, the base model run again with its particles × 1.1: the run is the
  // signature study's last point, every row's SE is √(s²/n + s_d²), and the fitted rows' s_d
  // is the change less what Sn and R_B take up (so not all of it, and not nothing).
  const auto out = fresh_folder("diagnose_resolution");
  make_case(out, out / "data", "tension", "3 mm");
  const nlohmann::json j =
      diagnose_coarse(out, "resolution",
                      std::string("load_cases:\n") + kTension + kFeaturesAbsorb +
                          "effects: [fixture_compliance]\nresolution: 1.1\n"
                          "confirm_effects: 0\niterations: 0\n");
  CHECK(j["resolution"].get<double>() == 1.1);
  // Points: base, Sn, R_B (the compliance is a transform), then the resolution run.
  const nlohmann::json run = read_json(out / "run" / "signatures" / "runs" / "0003" / "run.json");
  const auto& o = run["overrides"];
  CHECK(o[o.size() - 2] == "specimen.particle.radius=0.0011 m");
  CHECK(o[o.size() - 1] == "specimen.particle.contact_radius=0.00132 m");
  const auto& rows = j["where"]["rows"];
  REQUIRE(rows.size() == 3);
  double largest = 0;
  for (const auto& r : rows) {
    const double sd = r["measured_sd"].get<double>(), n = r["n"].get<double>();
    const double s_d = r["resolution_sd"].get<double>();
    INFO(r["quantity"] << ": SD " << sd << ", s_d " << s_d);
    CHECK(r["se"].get<double>() == Approx(std::sqrt(sd * sd / n + s_d * s_d)).epsilon(1e-12));
    largest = std::max(largest, s_d / r["se"].get<double>());
  }
  // Three rows, two absorbed directions: one direction of the change is left, in SEs.
  CHECK(largest > 0.01);
  // The rows of the recalibrated model carry the same shifts.
  for (std::size_t i = 0; i < rows.size(); ++i)
    CHECK(j["how_far"][0]["rows"][i]["resolution_shift"] == rows[i]["resolution_shift"]);
  // The shifts are one direction (the default): the base χ², and the attribution's, are
  // Δᵀ C⁻¹ Δ with C = diag(s²/n) + d dᵀ, not the Σ z² of independent SDs.
  CHECK(j["resolution_covariance"] == "rank_one");
  const auto n_rows = static_cast<Eigen::Index>(rows.size());
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(n_rows, n_rows);
  Eigen::VectorXd delta(n_rows), shift(n_rows);
  double sum_z = 0;
  for (Eigen::Index i = 0; i < n_rows; ++i) {
    const auto& r = rows[static_cast<std::size_t>(i)];
    const double sd = r["measured_sd"].get<double>();
    c(i, i) = sd * sd / r["n"].get<double>();
    shift(i) = r["resolution_shift"].get<double>();
    CHECK(r["resolution_sd"].get<double>() == std::abs(shift(i)));
    delta(i) = r["simulated"].get<double>() - r["measured"].get<double>();
    sum_z += r["z"].get<double>() * r["z"].get<double>();
  }
  c += shift * shift.transpose();
  const double gls = delta.dot(c.ldlt().solve(delta));
  INFO("χ² rank one " << gls << ", Σ z² " << sum_z);
  CHECK(j["where"]["chi2"].get<double>() == Approx(gls).epsilon(1e-9));
  CHECK(j["which"]["chi2_base"].get<double>() == Approx(gls).epsilon(1e-9));
  CHECK(gls != Approx(sum_z).epsilon(1e-6));
  // Entry by entry, the attribution's residual is (I − c ĥ ĥᵀ) z⁰, h = d/SE⁰.
  Eigen::VectorXd z0(n_rows), h(n_rows);
  for (Eigen::Index i = 0; i < n_rows; ++i) {
    const double se0 = std::sqrt(c(i, i) - shift(i) * shift(i));
    z0(i) = -delta(i) / se0, h(i) = shift(i) / se0;
  }
  const Eigen::VectorXd white =
      z0 - (1 - 1 / std::sqrt(1 + h.squaredNorm())) * h * (h.dot(z0) / h.squaredNorm());
  const auto& linear = j["which"]["rows"];
  REQUIRE(static_cast<Eigen::Index>(linear.size()) == n_rows);
  for (Eigen::Index i = 0; i < n_rows; ++i)
    CHECK(linear[static_cast<std::size_t>(i)]["residual"].get<double>() ==
          Approx(white(i)).epsilon(1e-9).margin(1e-12));
  std::filesystem::remove_all(out);
}

TEST_CASE("a diagnosis with curved signatures runs each effect at its further strengths",
          "[diagnose][slow]") {
  // Tension alone, bond damping (a run per strength) and the fixture compliance (a transform)
  // at 1, 2 and 4 × their reference, the weak interface at its reference alone (1.0 and 2.0
  // are above its range): the further runs follow the reference ones in the signature study,
  // which a linear diagnosis of the same model resumes, and every effect's strength is the
  // least f(s) = |r⊥ − s s⊥ − s² b⊥|² along its quadratic (a line for the weak interface).
  const auto out = fresh_folder("diagnose_curved");
  make_case(out, out / "data", "tension", "3 mm");
  const std::string model = std::string("load_cases:\n") + kTension + kFeaturesAbsorb +
                            "effects: [bond_damping, weak_interface, fixture_compliance]\n"
                            "confirm_effects: 0\niterations: 0\nsignatures: sig\n";
  const nlohmann::json lin = diagnose_coarse(out, "linear", model);
  for (const auto& row : lin["which"]["rows"])
    CHECK_FALSE(row.contains("curvature"));
  const auto written = [&](int run) {
    return std::filesystem::last_write_time(out / "sig" / "runs" / fmt::format("{:04d}", run) /
                                            "summary.json");
  };
  std::vector<std::filesystem::file_time_type> before;
  for (int run = 0; run < 4; ++run)
    before.push_back(written(run));
  const nlohmann::json j =
      diagnose_coarse(out, "curved", model + "signature_strengths: [1, 2, 4]\n");
  // The linear diagnosis' runs are resumed, not run again.
  for (int run = 0; run < 4; ++run)
    CHECK(written(run) == before[static_cast<std::size_t>(run)]);
  // Points: base, Sn, R_B, bond damping at 0.2, the weak interface at 0.5; then bond damping
  // at 0.4 and 0.8, and nothing more.
  const auto overrides = [&](int run) {
    return read_json(out / "sig" / "runs" / fmt::format("{:04d}", run) / "run.json")["overrides"];
  };
  CHECK(overrides(3).back() == "bond_damping=0.2");
  CHECK(overrides(5).back() == "bond_damping=0.4");
  CHECK(overrides(6).back() == "bond_damping=0.8");
  CHECK_FALSE(std::filesystem::exists(out / "sig" / "runs" / "0007"));
  int above = 0;
  for (const auto& note : j["notes"])
    above += note.get<std::string>().starts_with("weak_interface at ") &&
             note.get<std::string>().find("is above its range (0.95)") != std::string::npos;
  CHECK(above == 2);
  CHECK(file_text(out / "run" / "report.md").find("through its runs at 1, 2, 4 × its reference") !=
        std::string::npos);

  // The linear model written, and each effect's score recomputed from it.
  const auto& rows = j["which"]["rows"];
  const auto n = static_cast<Eigen::Index>(rows.size());
  REQUIRE(n == 3);
  Eigen::VectorXd r(n);
  Eigen::MatrixXd jac(n, 2), sig(n, 3), curv(n, 3);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto& row = rows[static_cast<std::size_t>(i)];
    REQUIRE(row.contains("curvature"));
    r(i) = row["residual"].get<double>();
    for (int k = 0; k < 2; ++k)
      jac(i, k) = row["jacobian"][k].get<double>();
    for (int k = 0; k < 3; ++k) {
      sig(i, k) = row["signatures"][k].get<double>();
      curv(i, k) = row["curvature"][k].get<double>();
    }
    // The tangent is the fit's, not the reference run's finite difference.
    CHECK(row["signatures"][0] !=
          lin["which"]["rows"][static_cast<std::size_t>(i)]["signatures"][0]);
  }
  // A compliance in series bends every row (k → k/(1 + ck)), and so does rate dependence.
  CHECK(curv.col(2).norm() > 0);
  CHECK(curv.col(0).norm() > 0);
  // One strength is a line: the weak interface's signature is its reference run's.
  CHECK(curv.col(1).norm() == 0.0);
  for (Eigen::Index i = 0; i < n; ++i)
    CHECK(sig(i, 1) == lin["which"]["rows"][static_cast<std::size_t>(i)]["signatures"][1]);
  // The projection of §23.3 (σ ≥ 1/ln 3) and, per effect, f along its curve on a fine grid of
  // its range: no point is below the score's.
  int rank = 0;
  Eigen::MatrixXd q;
  (void)diagnose::pseudo_inverse(jac, rank, &q, 1.0 / diagnose::kParameterHalfRange);
  const auto perp = [&](const Eigen::VectorXd& v) -> Eigen::VectorXd {
    return v - q * (q.transpose() * v);
  };
  const Eigen::VectorXd rp = perp(r);
  const double ranges[3][2] = {{0.0, 5.0}, {0.0, 0.95}, {0.0, 50.0}};
  for (int e = 0; e < 3; ++e) {
    const auto& score = j["which"]["effects"][static_cast<std::size_t>(e)];
    INFO(score.dump());
    const Eigen::VectorXd a = perp(sig.col(e)), b = perp(curv.col(e));
    const auto f = [&](double s) { return (rp - s * a - s * s * b).squaredNorm(); };
    const double s_hat = score["strength"].get<double>();
    CHECK(score["delta_chi2"].get<double>() ==
          Approx(std::max(0.0, rp.squaredNorm() - f(s_hat))).epsilon(1e-9).margin(1e-12));
    for (int k = 0; k <= 5000; ++k) {
      const double s = ranges[e][0] + (ranges[e][1] - ranges[e][0]) * k / 5000.0;
      CHECK(f(s_hat) <= f(s) + 1e-9 * (1 + f(s)));
    }
  }
  std::filesystem::remove_all(out);
}

}  // namespace
}  // namespace stalk::test
