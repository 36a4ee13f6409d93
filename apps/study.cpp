// stalk study STUDY.yaml [--out DIR] [--workers N]: many load-test runs (lib/study/study.h) in
// parallel, into one table; an interrupted study resumes where it stopped when run again.
#include <atomic>
#include <iostream>
#include <stdexcept>

#include <fmt/format.h>

#include "apps/commands.h"
#include "apps/inputs.h"
#include "base/error.h"
#include "study/cluster.h"
#include "study/study.h"

namespace stalk::apps {
namespace {

struct StudyOptions {
  InputOptions input;
  std::string out;
  int workers = -1;
  bool quiet = false;
  bool check = false;
};

std::string headline(const nlohmann::json& summary) {
  if (!summary.is_object() || !summary.contains("derived") ||
      !summary["derived"].contains("peak_force"))
    return "";
  return fmt::format("peak {:.2f} N at {:.3f} mm, {:.1f} s",
                     summary["derived"]["peak_force"].get<double>(),
                     1e3 * summary["derived"]["peak_displacement"].get<double>(),
                     summary.value("wall_seconds", 0.0));
}

void run_study_command(StudyOptions& o) {
  if (o.input.file.empty())
    throw base::InputError({"command line"}, "", "expected a study file: stalk study STUDY.yaml");
  if (study::launched_without_mpi())
    throw base::InputError({"command line"}, "",
                           "expected a stalk built with MPI under mpirun (this one has none: "
                           "install an MPI library such as libopenmpi-dev and build again)");
  const config::Document doc = load_input(o.input, nullptr);
  study::Study s = study::read_study(doc);
  if (o.workers >= 0) s.workers = o.workers > 0 ? o.workers : s.workers;
  const material::Library library = make_library(o.input);
  study::check_runs(s, library);  // every run's inputs, before the first run
  if (o.check) {
    std::cout << fmt::format("study {}: {} runs, every one's inputs read and checked\n", s.name,
                             s.runs.size());
    return;
  }
  const std::filesystem::path out = o.out.empty() ? "out/" + s.name : o.out;
  // Under mpirun rank 0 speaks for the study; the others only run their share.
  const study::Rank me = study::this_rank();
  if (me.rank != 0) o.quiet = true;
  if (std::filesystem::exists(out) && !std::filesystem::is_directory(out))
    throw base::InputError({"command line (--out " + out.string() + ")"}, "",
                           "expected a folder for the output, found a file");
  if (me.rank == 0)
    std::cout << fmt::format(
        "study {}: {} runs ({} points × {} load cases × {} replicates) on {} × {} workers into "
        "{}\n",
        s.name, s.runs.size(), s.design.n_runs(), s.load_cases.size(),
        std::max<std::size_t>(1, s.replicate_values.size()), me.size, s.workers, out.string());
  catch_interrupt();
  study::StudyControl control;
  control.interrupt = &interrupt_flag();
  const bool quiet = o.quiet;
  control.on_run = [quiet](const study::RunRecord& r, int done, int total) {
    if (quiet) return;
    std::cout << fmt::format("  run {:4d} ({}/{}) {}{}{}\n", r.index, done, total, r.status,
                             r.reused ? " (kept from before)" : "",
                             r.error.empty() ? ": " + headline(r.summary) : ": " + r.error);
  };
  const auto records = study::run_study(s, library, out, control);
  release_interrupt();
  if (me.rank != 0) return;
  int finished = 0, reused = 0, bad = 0, stopped = 0;
  for (const auto& r : records) {
    finished += r.status == "finished";
    reused += r.reused;
    bad += r.status == "diverged" || r.status == "failed";
    stopped += r.status == "interrupted";
  }
  std::cout << fmt::format(
      "study {}: {} finished ({} kept from before), {} diverged or failed, "
      "{} not run; wrote {}/results.csv and results.json\n",
      s.name, finished, reused, bad, stopped, out.string());
  if (stopped > 0)
    throw std::runtime_error("interrupted: run the study again to finish the runs not run");
}

}  // namespace

void add_study_command(CLI::App& app) {
  auto options = std::make_shared<StudyOptions>();
  CLI::App* cmd = app.add_subcommand(
      "study", "Run a study: design points × load cases × replicates, in parallel, into one table");
  cmd->add_option("study", options->input.file, "Study file")->required();
  cmd->add_option("--out,-o", options->out, "Output folder (default: out/<study name>)");
  cmd->add_option("--workers", options->workers, "Runs at once (default: the study's workers)");
  cmd->add_flag("--quiet", options->quiet, "No line per run");
  cmd->add_flag("--check", options->check,
                "Read and check every run's inputs, run nothing, write nothing");
  add_input_options(*cmd, options->input);
  cmd->callback([options] { run_study_command(*options); });
}

}  // namespace stalk::apps
