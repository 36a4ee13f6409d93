// stalk calibrate CAL.yaml [--out DIR] [--workers N]: screening, steepest ascent, central
// composite design, optimum and confirmation (lib/calibrate/pipeline.h), a report and the
// calibrated parameter files; an interrupted calibration resumes where it stopped.
#include <atomic>
#include <iostream>
#include <stdexcept>

#include <fmt/format.h>

#include "apps/commands.h"
#include "apps/inputs.h"
#include "base/error.h"
#include "calibrate/calibration.h"
#include "calibrate/pipeline.h"
#include "calibrate/report.h"
#include "calibrate/targets.h"

namespace stalk::apps {
namespace {

struct CalibrateOptions {
  InputOptions input;
  std::string out;
  int workers = -1;
  bool quiet = false;
  bool check = false;
};

void run_calibrate_command(CalibrateOptions& o) {
  const config::Document doc = load_input(o.input, nullptr);
  const material::Library library = make_library(o.input);
  calibrate::Calibration cal = calibrate::read_calibration(doc, library);
  if (o.workers > 0) cal.workers = o.workers;
  if (o.check) {
    std::cout << fmt::format(
        "calibration {}: {} factors, {} load cases, {} responses; every input read and checked\n",
        cal.name, cal.factors.size(), cal.load_cases.size(), cal.responses.size());
    return;
  }
  const std::filesystem::path out = o.out.empty() ? "out/" + cal.name : o.out;
  if (std::filesystem::exists(out) && !std::filesystem::is_directory(out))
    throw base::InputError({"command line (--out " + out.string() + ")"}, "",
                           "expected a folder for the output, found a file");
  std::cout << fmt::format("calibration {}: {} factors, {} responses, into {}\n", cal.name,
                           cal.factors.size(), cal.responses.size(), out.string());
  calibrate::CalibrationControl control;
  control.interrupt = &interrupt_flag();
  control.on_stage = print_stage;
  control.on_run = run_printer(o.quiet);
  catch_interrupt();
  const calibrate::CalibrationResult res = calibrate::run_calibration(cal, library, out, control);
  release_interrupt();
  for (const std::string& w : calibrate::write_report(cal, res, out))
    std::cerr << "warning: " << w << "\n";
  calibrate::write_calibrated_files(cal, res, library, out);
  std::cout << "calibrated:\n";
  for (const std::string& a : calibrate::calibrated_assignments(cal, res))
    std::cout << "  " << a << "\n";
  for (std::size_t r = 0; r < cal.responses.size(); ++r) {
    const auto& resp = cal.responses[r];
    std::cout << fmt::format(
        "  {}: target {:.5g} {}, predicted {:.5g}, confirmed {:.5g} ({:+.2f} %)\n", resp.label,
        resp.target, resp.unit, res.optimum.predicted[r], res.confirmed[r],
        100 * calibrate::relative_error(resp, res.confirmed[r]));
  }
  std::cout << fmt::format("wrote {0}/report.md, calibration.json, figures/ and calibrated/\n",
                           out.string());
}

}  // namespace

void add_calibrate_command(CLI::App& app) {
  auto options = std::make_shared<CalibrateOptions>();
  CLI::App* cmd = app.add_subcommand(
      "calibrate",
      "Calibrate parameters to targets: screening, steepest ascent, central composite design, "
      "optimum, confirmation, with a report");
  cmd->add_option("calibration", options->input.file, "Calibration file")->required();
  cmd->add_option("--out,-o", options->out, "Output folder (default: out/<calibration name>)");
  cmd->add_option("--workers", options->workers, "Runs at once (default: the file's workers)");
  cmd->add_flag("--quiet", options->quiet, "No line per run");
  cmd->add_flag("--check", options->check,
                "Read and check the calibration, its targets and every factor's levels, run "
                "nothing, write nothing");
  add_input_options(*cmd, options->input);
  cmd->callback([options] { run_calibrate_command(*options); });
}

}  // namespace stalk::apps
