#include "diagnose/evaluate.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "loadcase/curve_file.h"
#include "loadcase/derived.h"
#include "loadcase/registry.h"

namespace stalk::diagnose {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string value_text(double v, const std::string& unit) {
  return unit.empty() ? fmt::format("{:.10g}", v) : fmt::format("{:.10g} {}", v, unit);
}

}  // namespace

Evaluator::Evaluator(const Diagnosis& d, const material::Library& library)
    : d_(d), library_(library), n_rep_(std::max<std::size_t>(1, d.replicate_values.size())) {
  const study::Study one = point_study(d, {{{}}});
  for (int c = 0; c < n_cases(); ++c) {
    cases_.push_back(study::read_run(one, one.runs[static_cast<std::size_t>(c) * n_rep_], library));
    base_values_.emplace_back(), base_units_.emplace_back();
    for (const AbsorbParameter& a : d.absorb) {
      std::string unit;
      base_values_.back().push_back(base_value(d, c, a.key, {}, unit));
      base_units_.back().push_back(unit);
    }
  }
}

std::vector<std::string> Evaluator::parameters(int c, const Eigen::VectorXd& x) const {
  std::vector<std::string> o;
  if (x.size() == 0) return o;
  for (std::size_t j = 0; j < d_.absorb.size(); ++j)
    o.push_back(d_.absorb[j].key + "=" +
                value_text(base_values_[static_cast<std::size_t>(c)][j] *
                               std::exp(x(static_cast<Eigen::Index>(j))),
                           base_units_[static_cast<std::size_t>(c)][j]));
  return o;
}

std::optional<std::vector<std::string>> Evaluator::effect(int c, int e, double s,
                                                          const std::vector<std::string>& with,
                                                          std::string& why) const {
  const EffectInfo& info = *d_.effects[static_cast<std::size_t>(e)];
  const ResolvedBase rb = resolve_base(d_, c, with, library_);
  BaseModel bm = rb.base;
  bm.spec = &rb.spec;
  auto o = effect_overrides(info, s, bm, why);
  if (!o) return o;
  std::vector<std::string> all = with;
  all.insert(all.end(), o->begin(), o->end());
  // An effect this specimen cannot take at s (an outline its rings no longer fit) does not
  // apply here, with the reason.
  try {
    const study::Study one = point_study(d_, {{all}});
    study::check_run(one, one.runs[static_cast<std::size_t>(c) * n_rep_], library_);
  } catch (const base::InputError& e) {
    why = fmt::format("at strength {:.3g} the model cannot be built: {}", s, e.message());
    return std::nullopt;
  }
  return all;
}

std::vector<study::RunRecord> Evaluator::run(const study::Study& s,
                                             const std::filesystem::path& folder,
                                             const DiagnosisControl& control,
                                             const std::string& stage) const {
  study::check_runs(s, library_);
  if (control.on_stage) control.on_stage(stage, static_cast<int>(s.runs.size()));
  study::StudyControl sc;
  sc.interrupt = control.interrupt;
  sc.on_run = control.on_run;
  std::vector<study::RunRecord> records = study::run_study(s, library_, folder, sc);
  if (control.interrupt != nullptr && control.interrupt->load())
    throw std::runtime_error(
        fmt::format("interrupted in {}: run `{}` again to resume", stage, control.command));
  return records;
}

std::vector<double> Evaluator::run_values(int c, const std::filesystem::path& dir,
                                          const nlohmann::json& summary, double compliance,
                                          bool rederive) const {
  const DiagnosisCase& dc = d_.cases[static_cast<std::size_t>(c)];
  std::vector<double> out(dc.quantities.size(), kNaN);
  std::vector<double> disp, force;
  if (!loadcase::read_curve_file(dir, disp, force)) return out;
  std::vector<std::pair<std::string, double>> flat;
  if (compliance > 0 || rederive) {
    std::vector<double> d2, f2;
    compliant_curve(disp, force, compliance * kComplianceUnit, d2, f2);
    // The machine stops at its stop displacement, which now includes the fixture's share.
    const loadcase::LoadCase& stop_lc = cases_[static_cast<std::size_t>(c)];
    if (stop_lc.stop.displacement > 0)
      while (d2.size() > 2 && d2.back() > stop_lc.stop.displacement)
        d2.pop_back(), f2.pop_back();
    disp = std::move(d2), force = std::move(f2);
    if (disp.size() < 2) return out;
    const loadcase::LoadCase& lc = cases_[static_cast<std::size_t>(c)];
    loadcase::DeriveOptions o;
    o.window_low = lc.fit_low, o.window_high = lc.fit_high;
    const loadcase::Curve curve = loadcase::curve_of(disp, force);
    flat =
        study::flat_results({{"derived", lc.kind->derive(lc, curve, loadcase::derive(curve, o))}});
  } else {
    flat = study::flat_results(summary);
  }
  const FeatureValues fv = curve_features(disp, force, d_.feature_options);
  for (std::size_t k = 0; k < dc.quantities.size(); ++k) {
    const int f = feature_index(dc.quantities[k]);
    if (f >= 0) {
      out[k] = fv[static_cast<std::size_t>(f)];
      continue;
    }
    for (const auto& [name, v] : flat)
      if (name == dc.quantities[k]) out[k] = v;
  }
  return out;
}

PointValues Evaluator::values(const study::Study& s, const std::vector<study::RunRecord>& records,
                              const std::filesystem::path& folder, int point, double compliance,
                              bool rederive) const {
  PointValues v(d_.cases.size());
  for (std::size_t c = 0; c < d_.cases.size(); ++c)
    v[c].resize(d_.cases[c].quantities.size());
  for (const study::Run& run : s.runs) {
    if (run.point != point) continue;
    const int c =
        static_cast<int>((static_cast<std::size_t>(run.index) / n_rep_) % d_.cases.size());
    const study::RunRecord& rec = records[static_cast<std::size_t>(run.index)];
    auto& slot = v[static_cast<std::size_t>(c)];
    const std::vector<double> vals =
        is_usable(rec) ? run_values(c, folder / "runs" / fmt::format("{:04d}", run.index),
                                    rec.summary, compliance, rederive)
                       : std::vector<double>(slot.size(), kNaN);
    for (std::size_t k = 0; k < vals.size(); ++k)
      slot[k].push_back(vals[k]);
  }
  return v;
}

std::vector<GapRow> Evaluator::rows(const PointValues& v) const {
  std::vector<GapRow> rows;
  for (std::size_t c = 0; c < d_.cases.size(); ++c) {
    const DiagnosisCase& dc = d_.cases[c];
    const DatasetCase& data = *d_.dataset.find(dc.data);
    for (std::size_t k = 0; k < dc.quantities.size(); ++k) {
      const Measured& m = *data.find(dc.quantities[k]);
      GapRow r;
      r.load_case = static_cast<int>(c), r.case_name = dc.data, r.name = m.name;
      const int f = feature_index(m.name);
      r.phase = f >= 0 ? kFeatures[static_cast<std::size_t>(f)].phase : "result";
      r.unit = m.unit, r.held_out = dc.held_out;
      r.measured = m.mean, r.measured_sd = m.sd, r.n = std::max(1, m.n);
      if (!std::isfinite(m.sd) && d_.assumed_cv > 0)
        r.measured_sd = d_.assumed_cv * std::abs(m.mean), r.sd_assumed = true;
      const Stats st = stats(v[c][k]);
      r.simulated = st.mean, r.n_simulated = std::max(1, st.n);
      r.simulated_sd = st.n > 1 ? st.sd : 0.0;
      if (c < resolution_shift_.size() && k < resolution_shift_[c].size())
        r.resolution_shift = resolution_shift_[c][k];
      r.resolution_joint = d_.resolution_covariance == ResolutionCovariance::rank_one;
      rows.push_back(r);
    }
  }
  score_rows(rows);
  return rows;
}

std::filesystem::path Evaluator::run_folder(const std::filesystem::path& folder, int point,
                                            int c) const {
  return folder / "runs" / fmt::format("{:04d}", first_run(point, c));
}

bool is_usable(const study::RunRecord& rec) {
  return rec.status == "finished" ||
         (rec.status == "diverged" && rec.summary.value("broken_bonds", 0) > 0);
}

void finish_gap(ModelGap& g, const ModelGap* base) {
  g.chi2 = chi_square(g.rows, false, g.n);
  g.chi2_held_out = chi_square(g.rows, true, g.n_held_out);
  g.chi2_t = chi_square_t(g.rows, false);
  g.chi2_t_held_out = chi_square_t(g.rows, true);
  g.aicc = aicc(g.chi2, g.parameters, g.n);
  g.bic = bic(g.chi2, g.parameters, g.n);
  // A closure compares χ² over the same rows only.
  if (base != nullptr) {
    g.closure = g.n == base->n ? closure(base->chi2, g.chi2, g.n) : std::nan("");
    g.closure_held_out = g.n_held_out == base->n_held_out
                             ? closure(base->chi2_held_out, g.chi2_held_out, g.n_held_out)
                             : std::nan("");
  }
}

Eigen::VectorXd standardised_difference(const std::vector<GapRow>& rows,
                                        const std::vector<int>& which,
                                        const std::vector<std::size_t>& quantity,
                                        const PointValues& v, const PointValues& v0, double scale) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(which.size()));
  for (std::size_t i = 0; i < which.size(); ++i) {
    const std::size_t row = static_cast<std::size_t>(which[i]);
    const GapRow& r = rows[row];
    const auto at = [&](const PointValues& p) {
      return stats(p[static_cast<std::size_t>(r.load_case)][quantity[row]]).mean;
    };
    out(static_cast<Eigen::Index>(i)) = (at(v) - at(v0)) / (scale * r.se);
  }
  return out;
}

std::vector<std::size_t> quantity_indices(const std::vector<GapRow>& rows, int n_cases) {
  std::vector<std::size_t> count(static_cast<std::size_t>(n_cases), 0), out;
  for (const GapRow& r : rows)
    out.push_back(count[static_cast<std::size_t>(r.load_case)]++);
  return out;
}

Eigen::VectorXd standardised_change(const std::vector<GapRow>& rows, const std::vector<int>& which,
                                    const std::vector<std::size_t>& quantity, const PointValues& v,
                                    double scale) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(which.size()));
  for (std::size_t i = 0; i < which.size(); ++i) {
    const std::size_t row = static_cast<std::size_t>(which[i]);
    const GapRow& r = rows[row];
    const double y = stats(v[static_cast<std::size_t>(r.load_case)][quantity[row]]).mean;
    out(static_cast<Eigen::Index>(i)) = (y - r.simulated) / (scale * r.se);
  }
  return out;
}

std::vector<int> fitted_rows(const std::vector<GapRow>& rows) {
  return scored_rows(rows, false);
}

Eigen::VectorXd standardised_residual(const std::vector<GapRow>& rows,
                                      const std::vector<int>& which) {
  Eigen::VectorXd r(static_cast<Eigen::Index>(which.size()));
  for (std::size_t i = 0; i < which.size(); ++i) {
    const GapRow& row = rows[static_cast<std::size_t>(which[i])];
    r(static_cast<Eigen::Index>(i)) = (row.measured - row.simulated) / row.se;
  }
  return r;
}

std::vector<std::vector<double>> resolution_shift(
    const Diagnosis& d, const std::vector<GapRow>& rows, const std::vector<int>& which,
    const Eigen::MatrixXd& jac, const std::vector<int>& held, const Eigen::MatrixXd& jac_held,
    const PointValues& base, const PointValues& scaled, std::vector<std::string>& notes) {
  if (jac_held.rows() != static_cast<Eigen::Index>(held.size()) ||
      (!held.empty() && jac_held.cols() != jac.cols()) ||
      jac.rows() != static_cast<Eigen::Index>(which.size()))
    throw std::logic_error("resolution_shift: the sensitivities do not match the rows");
  const std::vector<std::size_t> q = quantity_indices(rows, static_cast<int>(base.size()));
  std::vector<double> change(rows.size());  // y(k r) − y(r), NaN without a value
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const auto c = static_cast<std::size_t>(rows[r].load_case);
    change[r] = stats(scaled[c][q[r]]).mean - stats(base[c][q[r]]).mean;
    if (!std::isfinite(change[r]) && std::isfinite(rows[r].se))
      notes.push_back(fmt::format(
          "{} in {} has no value in the base run or in the resolution run (particles × {:g}): "
          "its resolution SD is 0",
          rows[r].name, rows[r].case_name, d.resolution));
  }
  // The positions in `which` of the fitted rows with a change, and J's rows there: a row
  // without one takes no part.
  std::vector<Eigen::Index> kept;
  for (std::size_t i = 0; i < which.size(); ++i)
    if (std::isfinite(change[static_cast<std::size_t>(which[i])]))
      kept.push_back(static_cast<Eigen::Index>(i));
  const auto row_of = [&](std::size_t k) { return static_cast<std::size_t>(which[kept[k]]); };
  Eigen::VectorXd fitted(static_cast<Eigen::Index>(kept.size()));
  for (std::size_t k = 0; k < kept.size(); ++k)
    fitted(static_cast<Eigen::Index>(k)) = change[row_of(k)] / rows[row_of(k)].se;
  const Eigen::MatrixXd fitted_jac = jac(kept, Eigen::all);
  const Eigen::VectorXd left = unabsorbed(fitted, fitted_jac, 1.0 / kParameterHalfRange);
  for (std::size_t k = 0; k < kept.size(); ++k)
    change[row_of(k)] = left(static_cast<Eigen::Index>(k)) * rows[row_of(k)].se;
  // The held-out rows: their change less J_held δ, δ the parameters' change that takes up the
  // fitted rows' (J δ = their change less `left`).
  if (!held.empty() && fitted_jac.cols() > 0 && !kept.empty()) {
    int rank = 0;
    const Eigen::VectorXd delta =
        pseudo_inverse(fitted_jac, rank, nullptr, 1.0 / kParameterHalfRange) * fitted;
    for (std::size_t i = 0; i < held.size() && rank > 0; ++i) {
      const auto r = static_cast<std::size_t>(held[i]);
      if (std::isfinite(change[r]) && std::isfinite(rows[r].se))
        change[r] -= rows[r].se * jac_held.row(static_cast<Eigen::Index>(i)).dot(delta);
    }
  }
  std::vector<std::vector<double>> shift(base.size());
  for (std::size_t r = 0; r < rows.size(); ++r) {
    std::vector<double>& in_case = shift[static_cast<std::size_t>(rows[r].load_case)];
    in_case.resize(std::max(in_case.size(), q[r] + 1), 0.0);
    in_case[q[r]] = std::isfinite(change[r]) ? change[r] : 0.0;
  }
  return shift;
}

}  // namespace stalk::diagnose
