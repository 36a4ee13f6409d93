#include "apps/inputs.h"

#include <csignal>
#include <iostream>

#include <fmt/format.h>

namespace stalk::apps {

void add_input_options(CLI::App& cmd, InputOptions& options) {
  cmd.add_option("--set", options.overrides,
                 "Override a key: --set outline.diameter=\"9 mm\" (repeatable)");
  cmd.add_option("--materials", options.material_folders,
                 "Extra folder searched for material files after the specimen's own folder");
}

config::Document load_input(const InputOptions& options, const char* default_path) {
  config::Document doc = options.file.empty()
                             ? config::Document::load_embedded(default_path).value()
                             : config::Document::load_file(options.file);
  for (const auto& o : options.overrides)
    doc.apply_override(o);
  return doc;
}

material::Library make_library(const InputOptions& options) {
  std::vector<std::filesystem::path> folders;
  for (const auto& f : options.material_folders) {
    if (!std::filesystem::is_directory(f))
      throw base::InputError({"command line (--materials " + f + ")"}, "",
                             "expected a folder of material files, found " +
                                 std::string(std::filesystem::exists(f) ? "a file" : "nothing"));
    folders.emplace_back(f);
  }
  return material::Library(std::move(folders));
}

namespace {

std::atomic<bool> g_interrupt{false};

extern "C" void on_interrupt(int) {
  g_interrupt.store(true);
  std::signal(SIGINT, SIG_DFL);  // a second Ctrl-C ends the process at once
}

}  // namespace

const std::atomic<bool>& interrupt_flag() {
  return g_interrupt;
}

void catch_interrupt() {
  std::signal(SIGINT, on_interrupt);
}

void release_interrupt() {
  std::signal(SIGINT, SIG_DFL);
}

void print_stage(const std::string& stage, int runs) {
  if (runs < 0)
    std::cout << stage << "\n" << std::flush;
  else
    std::cout << fmt::format("{}: {} runs\n", stage, runs) << std::flush;
}

std::function<void(const study::RunRecord&, int, int)> run_printer(bool quiet) {
  return [quiet](const study::RunRecord& r, int done, int total) {
    if (quiet) return;
    std::cout << fmt::format("  run {:4d} ({}/{}) {}{}{}\n", r.index, done, total, r.status,
                             r.reused ? " (kept from before)" : "",
                             r.error.empty() ? "" : ": " + r.error)
              << std::flush;
  };
}

}  // namespace stalk::apps
