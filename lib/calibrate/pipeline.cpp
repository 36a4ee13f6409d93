#include "calibrate/pipeline.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "base/error.h"
#include "calibrate/targets.h"

namespace stalk::calibrate {
namespace {

namespace fs = std::filesystem;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

int n_replicates(const study::Study& s) {
  return std::max<int>(1, static_cast<int>(s.replicate_values.size()));
}

/// A stage's study: `carried` factors in `coding` (actual units, their own unit), the others
/// fixed at their values through `set`, every load case with its own overrides.
study::Study stage_study(const Calibration& cal, const std::string& name,
                         const std::vector<int>& carried, const std::vector<doe::Factor>& coding,
                         const std::vector<double>& fixed_values, doe::Design design) {
  study::Study s;
  s.name = cal.name + "/" + name, s.folder = cal.folder, s.workers = cal.workers;
  for (const auto& lt : cal.load_cases)
    s.load_cases.push_back(lt.name), s.case_sets.push_back(lt.set);
  for (std::size_t j = 0; j < cal.factors.size(); ++j)
    if (std::find(carried.begin(), carried.end(), static_cast<int>(j)) == carried.end()) {
      const auto& f = cal.factors[j].factor;
      s.common.push_back(f.range.name + "=" + study::quantity_text(fixed_values[j], f.unit));
    }
  for (std::size_t k = 0; k < carried.size(); ++k) {
    study::StudyFactor f = cal.factors[static_cast<std::size_t>(carried[k])].factor;
    f.range.low = coding[k].low, f.range.high = coding[k].high;
    s.factors.push_back(f);
  }
  s.design = std::move(design);
  study::expand_runs(s);
  return s;
}

/// Runs a stage's study and reads every point's responses (the mean over its replicates).
void run_stage(const Calibration& cal, const material::Library& library, const fs::path& out,
               const CalibrationControl& control, StageResult& st) {
  st.folder = out / st.name;
  study::check_runs(st.study, library);
  if (control.on_stage) control.on_stage(st.name, static_cast<int>(st.study.runs.size()));
  study::StudyControl sc;
  sc.interrupt = control.interrupt, sc.on_run = control.on_run;
  st.records = study::run_study(st.study, library, st.folder, sc);
  for (const auto& r : st.records)
    if (r.status == "interrupted")
      throw std::runtime_error("interrupted: run the calibration again to finish it");
  const int n_points = st.study.design.n_runs(), n_cases = static_cast<int>(cal.load_cases.size());
  const int n_rep = n_replicates(st.study);
  const int n_resp = static_cast<int>(cal.responses.size());
  st.y = Eigen::MatrixXd::Constant(n_points, n_resp, kNaN);
  st.objective.assign(static_cast<std::size_t>(n_points), kNaN);
  st.status.assign(static_cast<std::size_t>(n_points), "finished");
  for (int p = 0; p < n_points; ++p) {
    std::vector<double> y(static_cast<std::size_t>(n_resp));
    for (int r = 0; r < n_resp; ++r) {
      const Response& resp = cal.responses[static_cast<std::size_t>(r)];
      double sum = 0;
      int count = 0;
      for (int q = 0; q < n_rep; ++q) {
        const int run = (p * n_cases + resp.load_case) * n_rep + q;
        const study::RunRecord& rec = st.records[static_cast<std::size_t>(run)];
        if (rec.status != "finished") {
          st.status[static_cast<std::size_t>(p)] = fmt::format(
              "run {} {}{}", run, rec.status, rec.error.empty() ? "" : ": " + rec.error);
          continue;
        }
        const double v =
            response_value(cal, resp, rec.summary, st.folder / "runs" / fmt::format("{:04d}", run));
        if (std::isfinite(v)) sum += v, ++count;
      }
      y[static_cast<std::size_t>(r)] = count > 0 ? sum / count : kNaN;
      st.y(p, r) = y[static_cast<std::size_t>(r)];
    }
    st.objective[static_cast<std::size_t>(p)] = objective(cal, y);
  }
  st.is_run = true;
}

/// The rows of a stage whose every response has a value.
std::vector<int> complete_rows(const StageResult& st) {
  std::vector<int> rows;
  for (int p = 0; p < st.n_points(); ++p)
    if (st.y.row(p).allFinite()) rows.push_back(p);
  return rows;
}

std::vector<doe::SurfaceFit> fit_stage(const StageResult& st, int k, doe::ModelOrder order,
                                       std::vector<std::string>& notes) {
  const std::vector<int> rows = complete_rows(st);
  const std::vector<doe::Term> terms = doe::model_terms(k, order);
  if (rows.size() < terms.size())
    throw std::runtime_error(fmt::format(
        "{}: {} of {} points finished, fewer than the {} terms of its model (see {}/results.csv)",
        st.name, rows.size(), st.n_points(), terms.size(), st.folder.string()));
  if (static_cast<int>(rows.size()) < st.n_points())
    notes.push_back(fmt::format("{}: {} of {} points fitted (the others have no value)", st.name,
                                rows.size(), st.n_points()));
  Eigen::MatrixXd x(static_cast<Eigen::Index>(rows.size()), k);
  std::vector<doe::SurfaceFit> fits;
  for (std::size_t i = 0; i < rows.size(); ++i)
    x.row(static_cast<Eigen::Index>(i)) = st.study.design.coded.row(rows[i]);
  for (Eigen::Index r = 0; r < st.y.cols(); ++r) {
    Eigen::VectorXd y(static_cast<Eigen::Index>(rows.size()));
    for (std::size_t i = 0; i < rows.size(); ++i)
      y(static_cast<Eigen::Index>(i)) = st.y(rows[i], r);
    fits.push_back(doe::fit_surface(x, y, terms));
  }
  return fits;
}

std::vector<doe::Factor> screening_coding(const Calibration& cal, const std::vector<int>& which) {
  std::vector<doe::Factor> c;
  for (const int j : which)
    c.push_back(cal.factors[static_cast<std::size_t>(j)].factor.range);
  return c;
}

/// Stage 1: which factors go on.
void screen_factors(const Calibration& cal, CalibrationResult& res) {
  const int k = static_cast<int>(cal.factors.size());
  res.screening_fits = fit_stage(res.screening, k, doe::ModelOrder::linear, res.notes);
  std::vector<double> best_t(static_cast<std::size_t>(k), 0.0);
  std::vector<bool> significant(static_cast<std::size_t>(k), false);
  for (const auto& fit : res.screening_fits) {
    res.screenings.push_back(doe::screen(fit, k, cal.stages.alpha, cal.stages.method));
    for (const doe::Effect& e : res.screenings.back().effects) {
      auto j = static_cast<std::size_t>(e.factor);
      best_t[j] = std::max(best_t[j], std::abs(e.t));
      significant[j] = significant[j] || e.is_significant;
    }
  }
  std::vector<int> order(static_cast<std::size_t>(k));
  for (int j = 0; j < k; ++j)
    order[static_cast<std::size_t>(j)] = j;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return best_t[static_cast<std::size_t>(a)] > best_t[static_cast<std::size_t>(b)];
  });
  int n_significant = 0;
  for (const int j : order)
    n_significant += significant[static_cast<std::size_t>(j)];
  for (const int j : order) {
    const auto n = static_cast<int>(res.kept.size());
    const bool sig = significant[static_cast<std::size_t>(j)];
    if (n >= cal.stages.keep_max) break;
    if (sig) {
      res.kept.push_back(j), res.kept_because.push_back("significant");
    } else if (n < cal.stages.keep_min) {
      res.kept.push_back(j), res.kept_because.push_back(fmt::format(
                                 "not significant; kept as the next largest effect (keep_min {})",
                                 cal.stages.keep_min));
    }
  }
  if (n_significant > cal.stages.keep_max)
    res.notes.push_back(
        fmt::format("screening: {} factors significant; the {} largest go on (keep_max)",
                    n_significant, cal.stages.keep_max));
}

/// Stage 2: the path along −∇J of the first-order models, truncated at physical limits.
void climb(const Calibration& cal, const material::Library& library, const fs::path& out,
           const CalibrationControl& control, CalibrationResult& res,
           const std::vector<double>& fixed) {
  const int k = static_cast<int>(res.kept.size());
  Eigen::VectorXd grad = Eigen::VectorXd::Zero(k);
  for (std::size_t r = 0; r < cal.responses.size(); ++r) {
    const Response& resp = cal.responses[r];
    const doe::SurfaceFit& fit = res.screening_fits[r];
    const double at_centre = fit.coefficients(0);
    const double de = 2.0 * resp.weight * (at_centre - resp.target) / (resp.target * resp.target);
    for (int i = 0; i < k; ++i)
      grad(i) += de * fit.coefficients(1 + res.kept[static_cast<std::size_t>(i)]);
  }
  res.direction = -grad;
  if (res.direction.cwiseAbs().maxCoeff() == 0.0)
    throw std::runtime_error("ascent: the first-order models give no direction (zero gradient)");
  doe::Design path = doe::steepest_ascent(Eigen::VectorXd::Zero(k), res.direction,
                                          cal.stages.ascent_step, cal.stages.ascent_steps);
  const std::vector<doe::Factor> coding = screening_coding(cal, res.kept);
  // Keep the points whose inputs are physical (a stiffness that would turn negative).
  int usable = path.n_runs();
  for (int p = 1; p < path.n_runs(); ++p) {
    doe::Design one;
    one.coded = path.coded.row(p);
    one.kind = {doe::PointKind::path};
    const study::Study probe = stage_study(cal, "ascent", res.kept, coding, fixed, one);
    try {
      study::check_runs(probe, library);
    } catch (const base::InputError& e) {
      usable = p;
      res.notes.push_back(fmt::format(
          "ascent: the path stops after step {}: step {} is outside a physical limit ({})", p - 1,
          p, e.what()));
      break;
    }
  }
  if (usable < 2)
    throw std::runtime_error(
        "ascent: the first step of the path already leaves the physical "
        "limits; lower ascent.step");
  path.coded.conservativeResize(usable, Eigen::NoChange);
  path.kind.resize(static_cast<std::size_t>(usable));
  res.ascent.name = "2-ascent";
  res.ascent.factors = res.kept;
  res.ascent.study = stage_study(cal, "ascent", res.kept, coding, fixed, path);
  run_stage(cal, library, out, control, res.ascent);
  int best = -1;
  for (int p = 0; p < res.ascent.n_points(); ++p) {
    const double j = res.ascent.objective[static_cast<std::size_t>(p)];
    if (std::isfinite(j) && (best < 0 || j < res.ascent.objective[static_cast<std::size_t>(best)]))
      best = p;
  }
  if (best < 0) throw std::runtime_error("ascent: no point of the path finished");
  res.best_step = best;
}

}  // namespace

fs::path StageResult::run_folder(int point, int load_case) const {
  const int n_cases = static_cast<int>(study.load_cases.size());
  const int run = (point * n_cases + load_case) * n_replicates(study);
  return folder / "runs" / fmt::format("{:04d}", run);
}

CalibrationResult run_calibration(const Calibration& cal, const material::Library& library,
                                  const fs::path& out, const CalibrationControl& control) {
  CalibrationResult res;
  const int n = static_cast<int>(cal.factors.size());
  std::vector<double> fixed;
  for (const CalFactor& f : cal.factors)
    fixed.push_back(f.fixed);
  std::vector<int> all(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j)
    all[static_cast<std::size_t>(j)] = j;

  // 1. Screening.
  if (cal.stages.screen) {
    doe::Design pb = doe::plackett_burman(n, cal.stages.screening_runs);
    const int c = cal.stages.screening_centre;
    if (c > 0) {
      const Eigen::Index rows = pb.coded.rows();
      pb.coded.conservativeResize(rows + c, Eigen::NoChange);
      pb.coded.bottomRows(c).setZero();
      pb.kind.insert(pb.kind.end(), static_cast<std::size_t>(c), doe::PointKind::centre);
    }
    res.screening.name = "1-screening";
    res.screening.factors = all;
    res.screening.study = stage_study(cal, "screening", all, screening_coding(cal, all), fixed, pb);
    run_stage(cal, library, out, control, res.screening);
    screen_factors(cal, res);
  } else {
    res.kept = all;
    res.kept_because.assign(all.size(), "carried without a screening");
  }
  const int k = static_cast<int>(res.kept.size());

  // 2. Steepest ascent, and the coding of the central composite design around its best step.
  const std::vector<doe::Factor> screen_coding = screening_coding(cal, res.kept);
  Eigen::VectorXd centre = Eigen::VectorXd::Zero(k);  // screening coding
  Eigen::VectorXd step = Eigen::VectorXd::Ones(k);    // one step, screening coding
  if (cal.stages.screen && cal.stages.climb) {
    climb(cal, library, out, control, res, fixed);
    centre = res.ascent.study.design.coded.row(res.best_step).transpose();
    step = res.ascent.study.design.coded.row(std::min(1, res.ascent.n_points() - 1)).transpose();
    if (res.best_step == 0)
      res.notes.push_back(
          "ascent: the path's start is its best point; the design is centred there");
    if (res.best_step == res.ascent.n_points() - 1)
      res.notes.push_back(
          "ascent: the last step is the best one; the optimum may lie beyond the path (more "
          "ascent.steps or a larger ascent.step)");
  } else if (cal.stages.screen) {
    res.notes.push_back("ascent skipped: the design is centred on the screening's centre");
  }
  for (int i = 0; i < k; ++i) {
    const doe::Factor& f = screen_coding[static_cast<std::size_t>(i)];
    const double c = f.actual(centre(i));
    const double h = std::max(std::abs(step(i)), cal.stages.min_half_range) * f.half_range();
    res.ccd_coding.push_back({f.name, c - h, c + h});
  }

  // 3–4. Central composite designs, each with its quadratic models and their optimum; a
  // later round is centred on the optimum before it, its half-ranges shrunk.
  for (int round = 1; round <= cal.stages.ccd_rounds; ++round) {
    if (round > 1) {
      res.earlier_rounds.push_back({res.ccd, res.ccd_coding, res.ccd_fits, res.optimum});
      std::vector<doe::Factor> next;
      for (int i = 0; i < k; ++i) {
        const doe::Factor& f = res.ccd_coding[static_cast<std::size_t>(i)];
        const double c = f.actual(res.optimum.coded(i));
        const double h = cal.stages.ccd_shrink * f.half_range();
        next.push_back({f.name, c - h, c + h});
      }
      res.ccd_coding = next;
      res.ccd = StageResult{};
    }
    res.ccd.name = round == 1 ? "3-ccd" : fmt::format("3-ccd-round{}", round);
    res.ccd.factors = res.kept;
    res.ccd.study = stage_study(cal, "ccd", res.kept, res.ccd_coding, fixed,
                                doe::central_composite(k, cal.stages.ccd));
    run_stage(cal, library, out, control, res.ccd);
    res.ccd_fits = fit_stage(res.ccd, k, doe::ModelOrder::quadratic, res.notes);
    std::vector<doe::Surface> surfaces;
    std::vector<double> targets, weights;
    for (std::size_t r = 0; r < cal.responses.size(); ++r) {
      surfaces.push_back(doe::Surface::of(res.ccd_fits[r]));
      targets.push_back(cal.responses[r].target), weights.push_back(cal.responses[r].weight);
    }
    const double reach = cal.stages.axial_region ? res.ccd.study.design.alpha : 1.0;
    res.optimum =
        doe::optimise_targets(surfaces, targets, weights, Eigen::VectorXd::Constant(k, -reach),
                              Eigen::VectorXd::Constant(k, reach));
  }
  res.parameters = fixed;
  for (int i = 0; i < k; ++i)
    res.parameters[static_cast<std::size_t>(res.kept[static_cast<std::size_t>(i)])] =
        res.ccd_coding[static_cast<std::size_t>(i)].actual(res.optimum.coded(i));

  // 5. Confirmation.
  doe::Design at;
  at.name = "optimum";
  at.coded = res.optimum.coded.transpose();
  at.kind = {doe::PointKind::centre};
  res.confirm.name = "4-confirm";
  res.confirm.factors = res.kept;
  res.confirm.study = stage_study(cal, "confirm", res.kept, res.ccd_coding, fixed, at);
  res.confirm.study.replicate_key = cal.replicate_key;
  res.confirm.study.replicate_values = cal.replicate_values;
  study::expand_runs(res.confirm.study);
  run_stage(cal, library, out, control, res.confirm);
  for (Eigen::Index r = 0; r < res.confirm.y.cols(); ++r)
    res.confirmed.push_back(res.confirm.y(0, r));
  return res;
}

}  // namespace stalk::calibrate
