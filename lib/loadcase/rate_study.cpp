#include "loadcase/rate_study.h"

#include <cmath>

#include <fmt/format.h>

#include "io/atomic_file.h"
#include "loadcase/plot.h"
#include "loadcase/registry.h"

namespace stalk::loadcase {
namespace {

double change(double a, double b) {
  return b != 0 ? std::abs(a - b) / std::abs(b) : (a == 0 ? 0.0 : 1.0);
}

std::string table(const LoadCase& lc, const RateStudy& s) {
  std::string md = fmt::format(
      "# Rate study: {} ({})\n\nThe same test at v, v/2 and v/4. Change: against the next "
      "slower speed. Converged (both changes below {:.0f} %) at v: **{}**.\n\n"
      "| speed (mm/s) | peak force (N) | change | stiffness (N/mm) | change | δ at peak (mm) | "
      "kinetic / work at peak | wall (s) | status |\n"
      "|---:|---:|---:|---:|---:|---:|---:|---:|---|\n",
      lc.name, lc.kind->name, 100 * kRateTolerance, s.converged ? "yes" : "no");
  for (std::size_t k = 0; k < s.points.size(); ++k) {
    const RatePoint& p = s.points[k];
    const bool has = k < s.peak_change.size();
    md += fmt::format(
        "| {:.4g} | {:.4g} | {} | {:.4g} | {} | {:.4g} | {:.2e} | {:.1f} | {} |\n", 1e3 * p.speed,
        p.peak_force, has ? fmt::format("{:.2f} %", 100 * s.peak_change[k]) : "—",
        1e-3 * p.stiffness, has ? fmt::format("{:.2f} %", 100 * s.stiffness_change[k]) : "—",
        1e3 * p.peak_displacement, p.kinetic_ratio_at_peak, p.wall_seconds, p.status);
  }
  return md;
}

}  // namespace

RateStudy run_rate_study(const LoadCase& lc, const std::filesystem::path& out,
                         const RunControl& control) {
  RateStudy s;
  RatePlot plot;
  plot.name = "rate_study", plot.title = lc.name + " (" + lc.kind->name + "): rate study";
  for (const int divisor : {1, 2, 4}) {
    LoadCase run = lc;
    run.speed = lc.speed / divisor;
    const std::filesystem::path folder = out / fmt::format("speed_{}", divisor);
    const RunResult r = run_load_case(run, folder, control);
    RatePoint p;
    p.speed = run.speed;
    p.status = r.status;
    const auto& d = r.summary["derived"];
    if (d.contains("peak_force")) {
      p.peak_force = d["peak_force"].get<double>();
      p.stiffness = d["initial_stiffness"]["slope"].get<double>();
      p.peak_displacement = d["peak_displacement"].get<double>();
      p.kinetic_ratio_at_peak = d["kinetic_ratio_at_peak"].get<double>();
    }
    p.wall_seconds = r.summary["wall_seconds"].get<double>();
    s.points.push_back(p);
    plot.series.push_back({folder.filename() / "curve.csv",
                           fmt::format("v/{} = {:.4g} mm/s", divisor, 1e3 * run.speed)});
    if (r.status == "interrupted") break;
  }
  for (std::size_t k = 0; k + 1 < s.points.size(); ++k) {
    s.peak_change.push_back(change(s.points[k].peak_force, s.points[k + 1].peak_force));
    s.stiffness_change.push_back(change(s.points[k].stiffness, s.points[k + 1].stiffness));
  }
  s.converged = !s.peak_change.empty() && s.peak_change[0] < kRateTolerance &&
                s.stiffness_change[0] < kRateTolerance;
  io::write_atomic(out / "rate_study.json", to_json(s).dump(2) + "\n");
  io::write_atomic(out / "rate_study.md", table(lc, s));
  if (control.plot) plot_rate_study(out, plot);
  return s;
}

nlohmann::json to_json(const RateStudy& s) {
  nlohmann::json points = nlohmann::json::array();
  for (const auto& p : s.points)
    points.push_back({{"speed", p.speed},
                      {"peak_force", p.peak_force},
                      {"stiffness", p.stiffness},
                      {"peak_displacement", p.peak_displacement},
                      {"kinetic_ratio_at_peak", p.kinetic_ratio_at_peak},
                      {"wall_seconds", p.wall_seconds},
                      {"status", p.status}});
  return {{"points", points},
          {"peak_change", s.peak_change},
          {"stiffness_change", s.stiffness_change},
          {"tolerance", kRateTolerance},
          {"converged", s.converged}};
}

}  // namespace stalk::loadcase
