#include "study/study.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <iterator>
#include <mutex>
#include <thread>

#include <fmt/format.h>
#include <omp.h>

#include "base/error.h"
#include "io/atomic_file.h"
#include "loadcase/driver.h"
#include "loadcase/load_case.h"
#include "study/cluster.h"
#include "study/study_schema.h"

namespace stalk::study {

/// "5e9 N/m^3" → 5e9 and "N/m^3"; a plain number has no unit.
bool split_quantity(const std::string& text, double& value, std::string& unit) {
  std::size_t used = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    return false;
  }
  unit = text.substr(used);
  unit.erase(0, unit.find_first_not_of(' '));
  unit.erase(unit.find_last_not_of(' ') + 1);
  return std::isfinite(value);
}

std::string quantity_text(double v, const std::string& unit) {
  return unit.empty() ? fmt::format("{:.12g}", v) : fmt::format("{:.12g} {}", v, unit);
}

doe::CcdOptions read_ccd_options(const config::Reader& d) {
  doe::CcdOptions o;
  const std::string kind = d.text("kind"), alpha = d.text("alpha");
  o.kind = kind == "inscribed"      ? doe::CcdKind::inscribed
           : kind == "face_centred" ? doe::CcdKind::face_centred
                                    : doe::CcdKind::circumscribed;
  o.alpha_rule = alpha == "spherical" ? doe::AlphaRule::spherical
                 : alpha == "face"    ? doe::AlphaRule::face
                                      : doe::AlphaRule::rotatable;
  o.n_centre = static_cast<int>(d.integer("centre_points"));
  return o;
}

namespace {

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

doe::Design make_design(const config::Reader& d, int k) {
  const std::string type = d.text("type");
  if (k == 0 && type != "list") d.fail("type", "expected factors for a " + type + " design");
  try {
    if (type == "full_factorial") return doe::full_factorial(k);
    if (type == "fractional_factorial")
      return doe::fractional_factorial(k, d.text_list("generators"));
    if (type == "plackett_burman")
      return doe::plackett_burman(k, static_cast<int>(d.integer("runs")));
    if (type == "box_behnken")
      return doe::box_behnken(k, static_cast<int>(d.integer("centre_points")));
    if (type == "central_composite") {
      doe::CcdOptions o = read_ccd_options(d);
      o.generators = d.text_list("generators");
      return doe::central_composite(k, o);
    }
  } catch (const std::invalid_argument& e) {
    d.fail("type", std::string("expected a design these factors allow: ") + e.what());
  }
  d.fail("type", "expected a design type");
}

}  // namespace

StudyFactor read_factor(const config::Reader& f) {
  StudyFactor sf;
  sf.range.name = f.text("key");
  sf.where = f.location_of("key");
  std::string unit_high;
  if (!split_quantity(f.text("low"), sf.range.low, sf.unit))
    f.fail("low",
           "expected a number or a quantity such as '5e9 N/m^3', found '" + f.text("low") + "'");
  if (!split_quantity(f.text("high"), sf.range.high, unit_high))
    f.fail("high",
           "expected a number or a quantity such as '5e9 N/m^3', found '" + f.text("high") + "'");
  if (unit_high != sf.unit)
    f.fail("high", fmt::format("expected the unit of low ('{}'), found '{}'", sf.unit, unit_high));
  if (!(sf.range.high > sf.range.low))
    f.fail("high",
           fmt::format("expected a value above low ({}): the range is empty", f.text("low")));
  return sf;
}

int every_core_workers() {
  // Under mpirun one worker per rank (mpirun places the ranks on the cores).
  return this_rank().size > 1 ? 1 : omp_get_num_procs();
}

Study read_study(const config::Document& doc) {
  const config::Reader r(doc, study_schema());
  Study s;
  s.name = r.text("name");
  s.folder = doc.folder();
  s.load_cases = r.text_list("load_cases");
  if (s.load_cases.empty()) r.fail("load_cases", "expected at least one load case");
  s.common = r.has("set") ? r.text_list("set") : std::vector<std::string>{};
  s.workers = static_cast<int>(r.integer("workers"));
  if (s.workers == 0) s.workers = every_core_workers();
  if (r.has("factors"))
    for (const config::Reader& f : r.list("factors")) {
      StudyFactor sf = read_factor(f);
      for (const StudyFactor& other : s.factors)
        if (other.range.name == sf.range.name) f.fail("key", "the key is already a factor");
      s.factors.push_back(sf);
    }
  const int k = static_cast<int>(s.factors.size());
  const config::Reader d = r.map("design");
  if (d.text("type") == "list") {
    if (!d.has("points")) d.fail("points", "expected the runs of a list design");
    const std::vector<config::Reader> points = d.list("points");
    s.design.name = "list";
    s.design.coded.resize(static_cast<Eigen::Index>(points.size()), k);
    for (std::size_t p = 0; p < points.size(); ++p) {
      const auto values = points[p].text_list("values");
      if (static_cast<int>(values.size()) != k)
        points[p].fail("values", fmt::format("expected {} values, one per factor", k));
      for (int j = 0; j < k; ++j) {
        double v = 0;
        std::string unit;
        const auto& f = s.factors[static_cast<std::size_t>(j)];
        if (!split_quantity(values[static_cast<std::size_t>(j)], v, unit) || unit != f.unit)
          points[p].fail("values", fmt::format("expected value {} in the unit '{}' of {}", j + 1,
                                               f.unit, f.range.name));
        s.design.coded(static_cast<Eigen::Index>(p), j) = f.range.coded(v);
      }
      s.design.kind.push_back(doe::PointKind::factorial);
    }
  } else {
    s.design = make_design(d, k);
  }
  if (r.has("replicates")) {
    const config::Reader rep = r.map("replicates");
    s.replicate_key = rep.text("key");
    s.replicate_values = rep.text_list("values");
    if (s.replicate_values.empty()) rep.fail("values", "expected at least one value");
  }
  expand_runs(s);
  return s;
}

void expand_runs(Study& s) {
  s.runs.clear();
  const std::size_t n_rep = std::max<std::size_t>(1, s.replicate_values.size());
  const int k = static_cast<int>(s.factors.size());
  int index = 0;
  for (int p = 0; p < s.design.n_runs(); ++p)
    for (std::size_t c = 0; c < s.load_cases.size(); ++c)
      for (std::size_t q = 0; q < n_rep; ++q) {
        Run run;
        run.index = index++, run.point = p, run.load_case = s.load_cases[c];
        run.overrides = s.common;
        if (c < s.case_sets.size())
          run.overrides.insert(run.overrides.end(), s.case_sets[c].begin(), s.case_sets[c].end());
        run.first_factor = static_cast<int>(run.overrides.size());
        for (int j = 0; j < k; ++j) {
          const auto& f = s.factors[static_cast<std::size_t>(j)];
          const double x = s.design.coded(p, j);
          run.coded.push_back(x), run.actual.push_back(f.range.actual(x));
          run.overrides.push_back(f.range.name + "=" + quantity_text(run.actual.back(), f.unit));
        }
        if (!s.replicate_values.empty()) {
          run.replicate = s.replicate_values[q];
          run.overrides.push_back(s.replicate_key + "=" + run.replicate);
        }
        s.runs.push_back(std::move(run));
      }
}

namespace {}  // namespace

config::Document load_case_file(const Study& s, const std::string& name) {
  const std::filesystem::path file = s.folder / name;
  if (std::filesystem::is_regular_file(file)) return config::Document::load_file(file);
  if (auto doc = config::Document::load_embedded("loadcases/" + name + ".yaml"))
    return std::move(*doc);
  throw base::InputError({s.name}, "load_cases",
                         "expected a load-case file or a built-in load case, found '" + name + "'");
}

namespace {}  // namespace

loadcase::LoadCase read_run(const Study& s, const Run& run, const material::Library& library) {
  std::vector<std::string> own;
  loadcase::InputOverrides others;
  loadcase::split_overrides(run.overrides, own, others);
  config::Document doc = load_case_file(s, run.load_case);
  for (const std::string& o : own)
    doc.apply_override(o);
  return loadcase::read_load_case(doc, library, others);
}

void check_runs(const Study& s, const material::Library& library) {
  for (const Run& run : s.runs)
    check_run(s, run, library);
}

void check_run(const Study& s, const Run& run, const material::Library& library) {
  {
    try {
      (void)read_run(s, run, library);
    } catch (const base::InputError& e) {
      // An override of a factor is reported where the study names that factor (a specimen
      // override reaches the specimen without its "specimen." prefix).
      base::SourceLocation where = e.where();
      const std::string origin = e.where().str();
      for (std::size_t j = 0; j < s.factors.size(); ++j) {
        const std::string& o = run.overrides[static_cast<std::size_t>(run.first_factor) + j];
        const std::string bare = o.starts_with(loadcase::kSpecimenPrefix)
                                     ? o.substr(loadcase::kSpecimenPrefix.size())
                                     : o;
        if (origin.find("(--set " + o + ")") != std::string::npos ||
            origin.find("(--set " + bare + ")") != std::string::npos)
          where = s.factors[j].where;
      }
      throw base::InputError(where, e.key(),
                             fmt::format("{} (run {} of the study, load case {}; nothing was run)",
                                         e.message(), run.index, run.load_case));
    }
  }
}

namespace {

nlohmann::json run_json(const Run& r) {
  return {{"run", r.index},          {"point", r.point},   {"load_case", r.load_case},
          {"coded", r.coded},        {"actual", r.actual}, {"replicate", r.replicate},
          {"overrides", r.overrides}};
}

}  // namespace

std::vector<RunRecord> run_study(const Study& s, const material::Library& library,
                                 const std::filesystem::path& out, const StudyControl& control) {
  std::vector<RunRecord> records(s.runs.size());
  // Under mpirun each rank takes every size-th run, from its rank on.
  const Rank me = this_rank();
  std::vector<std::size_t> mine;
  for (std::size_t k = static_cast<std::size_t>(me.rank); k < s.runs.size();
       k += static_cast<std::size_t>(me.size))
    mine.push_back(k);
  std::atomic<std::size_t> next{0};
  std::atomic<int> done{0};
  std::mutex report;
  const auto work = [&] {
    while (true) {
      const std::size_t n = next.fetch_add(1);
      if (n >= mine.size()) return;
      const std::size_t k = mine[n];
      const Run& run = s.runs[k];
      RunRecord& rec = records[k];
      rec.index = run.index;
      const std::filesystem::path dir = out / "runs" / fmt::format("{:04d}", run.index);
      const nlohmann::json spec = run_json(run);
      // Resume: a run already complete with the same overrides is read back, not rerun.
      if (std::filesystem::exists(dir / "run.json") &&
          std::filesystem::exists(dir / "summary.json")) {
        try {
          const nlohmann::json old = nlohmann::json::parse(read_text(dir / "run.json"));
          const nlohmann::json summary = nlohmann::json::parse(read_text(dir / "summary.json"));
          const std::string status = summary.value("status", "");
          if (old == spec && (status == "finished" || status == "diverged")) {
            rec.status = status, rec.summary = summary, rec.reused = true;
            rec.error = status == "diverged" ? summary.value("stopped_because", "") : "";
          }
        } catch (const std::exception&) {
          // An unreadable leftover is run again.
        }
      }
      if (!rec.reused) {
        if (control.interrupt != nullptr && control.interrupt->load()) {
          rec.status = "interrupted";
        } else {
          try {
            loadcase::LoadCase lc = read_run(s, run, library);
            lc.scene.settings.n_threads = 1;
            std::filesystem::create_directories(dir);
            // A leftover of another run in this folder must not meet this run's run.json
            // (a resume would take it for this run's result): remove its results first.
            for (const char* stale : {"summary.json", "curve.csv"})
              std::filesystem::remove(dir / stale);
            io::write_atomic(dir / "run.json", spec.dump(2) + "\n");
            loadcase::RunControl rc;
            rc.frames = false, rc.plot = false, rc.interrupt = control.interrupt;
            const loadcase::RunResult result = loadcase::run_load_case(lc, dir, rc);
            rec.status = result.status, rec.summary = result.summary;
          } catch (const base::NumericalError& e) {
            rec.status = "diverged", rec.error = e.what();
            std::filesystem::path summary = dir / "summary.json";
            if (std::filesystem::exists(summary))
              rec.summary = nlohmann::json::parse(read_text(summary));
          } catch (const std::exception& e) {
            rec.status = "failed", rec.error = e.what();
          }
        }
      }
      const int count = ++done;
      if (control.on_run) {
        const std::lock_guard<std::mutex> lock(report);
        control.on_run(rec, count, static_cast<int>(mine.size()));
      }
    }
  };
  std::vector<std::thread> team;
  const int workers = std::max(1, std::min<int>(s.workers, static_cast<int>(mine.size())));
  for (int w = 1; w < workers; ++w)
    team.emplace_back(work);
  work();
  for (std::thread& t : team)
    t.join();
  if (me.size > 1) {
    // Every rank's records to rank 0, which alone writes the table.
    nlohmann::json own = nlohmann::json::array();
    for (const std::size_t k : mine)
      own.push_back({{"index", records[k].index},
                     {"status", records[k].status},
                     {"error", records[k].error},
                     {"reused", records[k].reused},
                     {"summary", records[k].summary}});
    const std::vector<std::string> all = gather_on_root(own.dump());
    if (me.rank != 0) return records;
    for (const std::string& text : all)
      for (const nlohmann::json& j : nlohmann::json::parse(text)) {
        RunRecord& r = records[j["index"].get<std::size_t>()];
        r.index = j["index"], r.status = j["status"], r.error = j["error"];
        r.reused = j["reused"], r.summary = j["summary"];
      }
  }
  io::write_atomic(out / "results.csv", results_csv(s, records));
  io::write_atomic(out / "results.json", results_json(s, records).dump(2) + "\n");
  return records;
}

namespace {

double wall_seconds(const nlohmann::json& summary) {
  return summary.is_object() ? summary.value("wall_seconds", 0.0) : 0.0;
}

}  // namespace

std::vector<std::pair<std::string, double>> flat_results(const nlohmann::json& summary) {
  std::vector<std::pair<std::string, double>> out;
  if (!summary.is_object() || !summary.contains("derived")) return out;
  for (const auto& [key, v] : summary["derived"].items()) {
    if (v.is_number()) out.emplace_back(key, v.get<double>());
    if (key == "initial_stiffness" && v.is_object() && v.contains("slope"))
      out.emplace_back("initial_stiffness", v["slope"].get<double>());
    if (v.is_object() && key != "initial_stiffness")
      for (const auto& [k2, v2] : v.items())
        if (v2.is_number()) out.emplace_back(key + "." + k2, v2.get<double>());
  }
  return out;
}

nlohmann::json results_json(const Study& s, const std::vector<RunRecord>& records) {
  nlohmann::json runs = nlohmann::json::array();
  for (const RunRecord& rec : records) {
    const Run& run = s.runs[static_cast<std::size_t>(rec.index)];
    nlohmann::json j = run_json(run);
    j["status"] = rec.status, j["error"] = rec.error, j["reused"] = rec.reused;
    nlohmann::json d = nlohmann::json::object();
    for (const auto& [key, v] : flat_results(rec.summary))
      d[key] = v;
    j["derived"] = d;
    j["wall_seconds"] = wall_seconds(rec.summary);
    runs.push_back(j);
  }
  nlohmann::json factors = nlohmann::json::array();
  for (const StudyFactor& f : s.factors)
    factors.push_back(
        {{"key", f.range.name}, {"low", f.range.low}, {"high", f.range.high}, {"unit", f.unit}});
  return {{"tool", "stalkdem"},         {"study", s.name},
          {"design", s.design.name},    {"factors", factors},
          {"load_cases", s.load_cases}, {"runs", runs}};
}

std::string results_csv(const Study& s, const std::vector<RunRecord>& records) {
  // Columns: the run, its factors (actual, then coded), then every derived result any run has.
  std::vector<std::string> derived;
  for (const RunRecord& rec : records)
    for (const auto& [key, v] : flat_results(rec.summary))
      if (std::find(derived.begin(), derived.end(), key) == derived.end()) derived.push_back(key);
  std::string out = "run,point,load_case,replicate,status";
  for (const StudyFactor& f : s.factors)
    out += "," + f.range.name + (f.unit.empty() ? "" : " [" + f.unit + "]");
  for (const StudyFactor& f : s.factors)
    out += ",coded:" + f.range.name;
  for (const std::string& d : derived)
    out += "," + d;
  out += ",wall_seconds,error\n";
  for (const RunRecord& rec : records) {
    const Run& run = s.runs[static_cast<std::size_t>(rec.index)];
    out += fmt::format("{},{},{},{},{}", run.index, run.point, run.load_case, run.replicate,
                       rec.status);
    for (const double v : run.actual)
      out += fmt::format(",{:.12g}", v);
    for (const double v : run.coded)
      out += fmt::format(",{:.12g}", v);
    const auto cols = flat_results(rec.summary);
    for (const std::string& d : derived) {
      const auto at =
          std::find_if(cols.begin(), cols.end(), [&](const auto& c) { return c.first == d; });
      out += at == cols.end() ? "," : fmt::format(",{:.12g}", at->second);
    }
    std::string error = rec.error;
    std::replace(error.begin(), error.end(), '"', '\'');
    std::replace(error.begin(), error.end(), '\n', ' ');
    out += fmt::format(",{:.4g},\"{}\"\n", wall_seconds(rec.summary), error);
  }
  return out;
}

}  // namespace stalk::study
