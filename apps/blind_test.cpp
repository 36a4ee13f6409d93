// stalk blind-test BLIND.yaml [--out DIR] [--workers N] [--check]: datasets made from truth
// models with a known effect, diagnosed without their labels, and scored (lib/diagnose/blind.h);
// an interrupted blind test resumes where it stopped.
// stalk blind-score DIR... [--out DIR]: finished blind tests of one diagnosis scored as one
// (lib/diagnose/blind_pool.h).
#include <iostream>

#include <fmt/format.h>

#include "apps/commands.h"
#include "apps/inputs.h"
#include "base/error.h"
#include "diagnose/blind.h"
#include "diagnose/blind_pool.h"
#include "diagnose/blind_score.h"

namespace stalk::apps {
namespace {

struct BlindOptions {
  InputOptions input;
  std::string out;
  int workers = -1;
  bool quiet = false;
  bool check = false;
};

void run_blind_command(BlindOptions& o) {
  const config::Document doc = load_input(o.input, nullptr);
  const material::Library library = make_library(o.input);
  diagnose::BlindTest b = diagnose::read_blind_test(doc, library);
  if (o.workers > 0) b.workers = o.workers;
  const std::size_t n_sets =
      (b.effects.size() + b.outside.size()) * b.levels.size() + static_cast<std::size_t>(b.nulls);
  if (o.check) {
    std::cout << fmt::format(
        "blind test {}: {} datasets ({} effects, {} outside, {} levels, {} nulls) of {} load "
        "cases for diagnosis {}; every input read and checked\n",
        b.name, n_sets, b.effects.size(), b.outside.size(), b.levels.size(), b.nulls,
        b.model.cases.size(), b.model.name);
    return;
  }
  const std::filesystem::path out = o.out.empty() ? "out/" + b.name : o.out;
  if (std::filesystem::exists(out) && !std::filesystem::is_directory(out))
    throw base::InputError({"command line (--out " + out.string() + ")"}, "",
                           "expected a folder for the output, found a file");
  std::cout << fmt::format("blind test {}: {} datasets for diagnosis {}, into {}\n", b.name, n_sets,
                           b.model.name, out.string());
  diagnose::DiagnosisControl control;
  control.interrupt = &interrupt_flag();
  control.on_stage = print_stage;
  control.on_run = run_printer(o.quiet);
  control.command = "stalk blind-test";
  catch_interrupt();
  const diagnose::BlindResult res = diagnose::run_blind_test(b, library, out, control);
  release_interrupt();
  const diagnose::BlindScore score = diagnose::score_blind_test(b, res);
  diagnose::write_blind_report(b, res, score, out);
  std::cout << fmt::format("labels sha256 {}\n{}\n", res.sealed.hash,
                           diagnose::score_lines(b, score));
  std::cout << fmt::format("wrote {0}/report.md and score.json\n", out.string());
}

struct PoolOptions {
  std::vector<std::string> folders;
  std::string out;
};

/// The pool's output folder may not be a blind test's, one of those pooled among them (its
/// report and score would be lost), nor lie under a file.
void check_pool_out(const std::filesystem::path& out) {
  namespace fs = std::filesystem;
  const base::SourceLocation where{"command line (--out " + out.string() + ")"};
  for (fs::path p = fs::absolute(out); !p.empty(); p = p.parent_path()) {
    if (fs::exists(p) && !fs::is_directory(p))
      throw base::InputError(where, "",
                             "expected a folder for the output, found the file " + p.string());
    if (fs::exists(p) || p == p.parent_path()) break;
  }
  if (fs::exists(out / "labels.json"))
    throw base::InputError(where, "",
                           "expected a folder of its own for the pool, found a blind test's "
                           "folder (its report.md and score.json would be replaced)");
}

void run_pool_command(const PoolOptions& o) {
  std::vector<std::filesystem::path> folders(o.folders.begin(), o.folders.end());
  const diagnose::BlindPool pool = diagnose::read_blind_pool(folders);
  const std::filesystem::path out = o.out.empty() ? "out/" + pool.diagnosis + "_pool" : o.out;
  check_pool_out(out);
  const diagnose::BlindScore score =
      diagnose::score_blind_test(pool.targets, pool.labels, pool.outcomes);
  diagnose::write_pool_report(pool, score, out);
  for (const std::string& line : pool.shared)
    std::cerr << "warning: " << line << "\n";
  std::cout << fmt::format("{} blind tests of diagnosis {}, {} datasets, pooled:\n{}\n",
                           pool.sources.size(), pool.diagnosis, pool.labels.size(),
                           diagnose::score_lines(pool.targets, score));
  std::cout << fmt::format("wrote {0}/report.md and score.json\n", out.string());
}

}  // namespace

void add_blind_score_command(CLI::App& app) {
  auto options = std::make_shared<PoolOptions>();
  CLI::App* cmd = app.add_subcommand(
      "blind-score",
      "Score finished blind tests of one diagnosis as one: their datasets pooled, every rate "
      "with its 95 % interval");
  cmd->add_option("folders", options->folders, "Folders of finished blind tests")->required();
  cmd->add_option("--out,-o", options->out, "Output folder (default: out/<diagnosis name>_pool)");
  cmd->callback([options] { run_pool_command(*options); });
}

void add_blind_test_command(CLI::App& app) {
  auto options = std::make_shared<BlindOptions>();
  CLI::App* cmd = app.add_subcommand(
      "blind-test",
      "Test the gap diagnosis blind: datasets from truth models with a known effect, diagnosed "
      "without their labels, then scored");
  cmd->add_option("blind", options->input.file, "Blind-test file")->required();
  cmd->add_option("--out,-o", options->out, "Output folder (default: out/<blind-test name>)");
  cmd->add_option("--workers", options->workers, "Runs at once (default: the file's workers)");
  cmd->add_flag("--quiet", options->quiet, "No line per run");
  cmd->add_flag("--check", options->check,
                "Read and check the blind test and its diagnosis, run nothing");
  add_input_options(*cmd, options->input);
  cmd->callback([options] { run_blind_command(*options); });
}

}  // namespace stalk::apps
