// stalk diagnose DIAG.yaml [--out DIR] [--workers N] [--check]: where a model disagrees with a
// measured dataset, which unmodelled effect explains it and how far adding it closes the gap
// (lib/diagnose/runner.h), with a report; an interrupted diagnosis resumes where it stopped.
#include <iostream>

#include <fmt/format.h>

#include "apps/commands.h"
#include "apps/inputs.h"
#include "base/error.h"
#include "diagnose/diagnosis.h"
#include "diagnose/report.h"
#include "diagnose/runner.h"

namespace stalk::apps {
namespace {

struct DiagnoseOptions {
  InputOptions input;
  std::string out;
  int workers = -1;
  bool quiet = false;
  bool check = false;
};

void run_diagnose_command(DiagnoseOptions& o) {
  const config::Document doc = load_input(o.input, nullptr);
  const material::Library library = make_library(o.input);
  diagnose::Diagnosis d = diagnose::read_diagnosis(doc, library);
  if (o.workers > 0) d.workers = o.workers;
  std::size_t n_quantities = 0;
  for (const auto& c : d.cases)
    n_quantities += c.quantities.size();
  if (o.check) {
    std::cout << fmt::format(
        "diagnosis {}: dataset {} ({} load cases), {} quantities, {} base parameters, {} "
        "effects; every input read and checked\n",
        d.name, d.dataset.name, d.cases.size(), n_quantities, d.absorb.size(), d.effects.size());
    return;
  }
  const std::filesystem::path out = o.out.empty() ? "out/" + d.name : o.out;
  if (std::filesystem::exists(out) && !std::filesystem::is_directory(out))
    throw base::InputError({"command line (--out " + out.string() + ")"}, "",
                           "expected a folder for the output, found a file");
  std::cout << fmt::format("diagnosis {}: dataset {}, {} quantities in {} load cases, into {}\n",
                           d.name, d.dataset.name, n_quantities, d.cases.size(), out.string());
  diagnose::DiagnosisControl control;
  control.interrupt = &interrupt_flag();
  control.on_stage = print_stage;
  control.on_run = run_printer(o.quiet);
  catch_interrupt();
  const diagnose::DiagnosisResult res = diagnose::run_diagnosis(d, library, out, control);
  release_interrupt();
  for (const std::string& w : diagnose::write_report(d, res, out))
    std::cerr << "warning: " << w << "\n";
  std::cout << diagnose::verdict_line(d, res) << "\n";
  for (const auto& g : res.confirmed)
    std::cout << fmt::format(
        "  {}: chi2 {:.2f} (n {}), closure {:.1f} %{}\n", g.label, g.chi2, g.n, 100 * g.closure,
        g.n_held_out ? fmt::format(", held out chi2 {:.2f} (n {})", g.chi2_held_out, g.n_held_out)
                     : "");
  std::cout << fmt::format("wrote {0}/report.md, diagnosis.json and figures/\n", out.string());
}

}  // namespace

void add_diagnose_command(CLI::App& app) {
  auto options = std::make_shared<DiagnoseOptions>();
  CLI::App* cmd = app.add_subcommand(
      "diagnose",
      "Diagnose the gap between a model and measured data: where it lies, which unmodelled "
      "effect explains it, how far adding it closes it");
  cmd->add_option("diagnosis", options->input.file, "Diagnosis file")->required();
  cmd->add_option("--out,-o", options->out, "Output folder (default: out/<diagnosis name>)");
  cmd->add_option("--workers", options->workers, "Runs at once (default: the file's workers)");
  cmd->add_flag("--quiet", options->quiet, "No line per run");
  cmd->add_flag("--check", options->check,
                "Read and check the diagnosis, its dataset and model, run nothing, write nothing");
  add_input_options(*cmd, options->input);
  cmd->callback([options] { run_diagnose_command(*options); });
}

}  // namespace stalk::apps
