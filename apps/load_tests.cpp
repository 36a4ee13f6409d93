// stalk shear|bend|tension|compress [LOADCASE.yaml] --out DIR [--rate-study]: the laboratory
// tests of the registry (lib/loadcase/registry.h), one subcommand each, sharing everything
// but the fixtures and the derived results.
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <iostream>
#include <stdexcept>

#include <fmt/format.h>

#include "apps/commands.h"
#include "apps/inputs.h"
#include "base/embedded.h"
#include "base/error.h"
#include "loadcase/driver.h"
#include "loadcase/rate_study.h"
#include "loadcase/registry.h"

namespace stalk::apps {
namespace {

struct TestOptions {
  InputOptions input;
  std::string out;
  bool rate_study = false;
  bool no_frames = false;
  bool quiet = false;
};

/// The load-case file: a path, or the name of a built-in load case (loadcases/NAME.yaml).
config::Document load_case_document(TestOptions& o, const loadcase::TestKind& kind) {
  if (!o.input.file.empty() && !std::filesystem::exists(o.input.file)) {
    const std::string builtin = "loadcases/" + o.input.file + ".yaml";
    if (base::embedded_file(builtin)) {
      InputOptions copy = o.input;
      copy.file.clear();
      return load_input(copy, builtin.c_str());
    }
  }
  return load_input(o.input, kind.default_file.c_str());
}

std::string clock_text(double seconds) {
  const auto s = static_cast<long>(std::max(0.0, seconds));
  return fmt::format("{}:{:02d}:{:02d}", s / 3600, (s / 60) % 60, s % 60);
}

/// A progress line on a terminal, four times a second; nothing when stderr is not one.
std::function<void(const loadcase::Progress&)> progress_line(const loadcase::LoadCase& lc) {
  if (isatty(STDERR_FILENO) == 0) return {};
  auto last = std::make_shared<std::chrono::steady_clock::time_point>();
  return [last, &lc](const loadcase::Progress& p) {
    const auto now = std::chrono::steady_clock::now();
    if (now - *last < std::chrono::milliseconds(250)) return;
    *last = now;
    const double total = lc.gap + p.limit;
    const double eta = p.travel > 0 ? p.wall * (total - p.travel) / p.travel : 0.0;
    std::cerr << fmt::format(
        "\r{}: {} {:6.3f}/{:.3f} mm  F {:8.2f} N  peak {:8.2f} N  broken {:5d}  {}  ETA ≤ {}  ",
        lc.name, p.preloaded ? "δ" : "approach", 1e3 * (p.preloaded ? p.displacement : p.travel),
        1e3 * p.limit, p.force, p.peak, p.broken, clock_text(p.wall), clock_text(eta));
  };
}

void print_result(const loadcase::RunResult& r, const std::filesystem::path& out, bool frames) {
  const auto& s = r.summary;
  const auto& d = s["derived"];
  std::cout << fmt::format("{}: {} ({}) after {} steps of {:.4g} s in {:.1f} s\n",
                           s["inputs"]["name"].get<std::string>(), r.status, r.reason,
                           s["steps"].get<long>(), s["time_step"].get<double>(),
                           s["wall_seconds"].get<double>());
  if (d.contains("peak_force"))
    std::cout << fmt::format(
        "  peak force {:.2f} N at {:.3f} mm, initial stiffness {:.4g} N/mm, work to peak "
        "{:.4g} mJ, {} bonds broken, kinetic/work {:.2e}\n",
        d["peak_force"].get<double>(), 1e3 * d["peak_displacement"].get<double>(),
        1e-3 * d["initial_stiffness"]["slope"].get<double>(), 1e3 * d["work_to_peak"].get<double>(),
        s["broken_bonds"].get<long>(), s["kinetic_over_external_work"].get<double>());
  if (s.contains("laboratory_rate"))
    std::cout << fmt::format("  at the laboratory speed ({}) this run would take about {}\n",
                             s["laboratory_rate"]["source"].get<std::string>(),
                             clock_text(s["laboratory_rate"]["estimated_wall_seconds"]));
  for (const auto& w : r.warnings)
    std::cerr << "warning: " << w << "\n";
  std::cout << "  wrote " << out.string() << "/{curve.csv, summary.json, curve.png, curve.svg"
            << (frames ? ", *.pvd, frames/, breaks.vtp}\n" : "}\n");
}

void run_test(TestOptions& o, const loadcase::TestKind& kind) {
  // --set specimen.KEY=VALUE reaches the specimen file the load case names, and
  // --set interactions.A.B.KEY=VALUE the interaction pairs.
  std::vector<std::string> own;
  loadcase::InputOverrides others;
  loadcase::split_overrides(o.input.overrides, own, others);
  o.input.overrides = own;
  const config::Document doc = load_case_document(o, kind);
  const loadcase::LoadCase lc = loadcase::read_load_case(doc, make_library(o.input), others);
  if (lc.kind != &kind)
    lc.fail("test", fmt::format("expected a {} load case for `stalk {}`, found test: {}", kind.name,
                                kind.name, lc.kind->name));
  for (const auto& w : lc.scene.warnings)
    std::cerr << w << "\n";
  const std::filesystem::path out = o.out.empty() ? "out/" + lc.name : o.out;
  if (std::filesystem::exists(out) && !std::filesystem::is_directory(out))
    throw base::InputError({"command line (--out " + out.string() + ")"}, "",
                           "expected a folder for the output, found a file");

  loadcase::RunControl control;
  control.interrupt = &interrupt_flag();
  control.frames = !o.no_frames;
  if (!o.quiet) control.progress = progress_line(lc);
  catch_interrupt();
  const bool tty = static_cast<bool>(control.progress);
  if (o.rate_study) {
    const loadcase::RateStudy s = loadcase::run_rate_study(lc, out, control);
    if (tty) std::cerr << "\n";
    for (std::size_t k = 0; k < s.points.size(); ++k)
      std::cout << fmt::format(
          "  v = {:.4g} mm/s: peak {:.2f} N, stiffness {:.4g} N/mm{}\n", 1e3 * s.points[k].speed,
          s.points[k].peak_force, 1e-3 * s.points[k].stiffness,
          k < s.peak_change.size()
              ? fmt::format(" (peak {:+.2f} %, stiffness {:.2f} % to v/{})", 100 * s.peak_change[k],
                            100 * s.stiffness_change[k], 2 << k)
              : "");
    std::cout << fmt::format(
        "rate study: {} at {:.4g} mm/s (tolerance {:.0f} %); wrote {}/rate_study.md\n",
        s.converged ? "converged" : "NOT converged", 1e3 * lc.speed, 100 * loadcase::kRateTolerance,
        out.string());
  } else {
    const loadcase::RunResult r = loadcase::run_load_case(lc, out, control);
    if (tty) std::cerr << "\n";
    print_result(r, out, control.frames);
  }
  if (interrupt_flag().load())
    throw std::runtime_error("interrupted: the run folder's files are complete up to the stop");
}

}  // namespace

void add_test_commands(CLI::App& app) {
  for (const loadcase::TestKind& kind : loadcase::registry()) {
    auto options = std::make_shared<TestOptions>();
    CLI::App* cmd = app.add_subcommand(kind.name, "Load test: " + kind.summary);
    cmd->add_option(
        "loadcase", options->input.file,
        "Load-case file or built-in load case (default: the built-in " + kind.default_file + ")");
    cmd->add_option("--out,-o", options->out, "Output folder (default: out/<load case name>)");
    cmd->add_flag("--rate-study", options->rate_study,
                  "Run at v, v/2 and v/4 and report how the peak and stiffness converge");
    cmd->add_flag("--no-frames", options->no_frames, "Write no VTK frames");
    cmd->add_flag("--quiet,-q", options->quiet, "No progress line");
    add_input_options(*cmd, options->input);
    cmd->callback([options, &kind] { run_test(*options, kind); });
  }
}

}  // namespace stalk::apps
