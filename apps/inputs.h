// Shared handling of input files for the subcommands: the embedded defaults, --set overrides
// and the material search path.
#pragma once

#include <atomic>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "config/document.h"
#include "material/material.h"
#include "study/study.h"

namespace stalk::apps {

/// The built-in default specimen (`stalk build` without a file).
inline constexpr const char* kDefaultSpecimen = "specimens/tomato_shear_80mm.yaml";

struct InputOptions {
  std::string file;                    ///< "" for the built-in default
  std::vector<std::string> overrides;  ///< --set KEY=VALUE
  std::vector<std::string> material_folders;
};

/// Registers --set and --materials on a subcommand.
void add_input_options(CLI::App& cmd, InputOptions& options);

/// Loads the file (or the built-in default) and applies the overrides.
config::Document load_input(const InputOptions& options, const char* default_path);

material::Library make_library(const InputOptions& options);

/// Ctrl-C for a long command: after catch_interrupt() the first SIGINT sets the flag (the
/// command stops cleanly, its files complete) and a second one ends the process at once;
/// release_interrupt() restores the default.
const std::atomic<bool>& interrupt_flag();
void catch_interrupt();
void release_interrupt();

/// The progress lines of a command that runs studies in stages (calibrate, diagnose): a line
/// per stage, and one per run unless `quiet`.
/// A stage line: "stage: N runs", or the stage alone for runs < 0.
void print_stage(const std::string& stage, int runs);
std::function<void(const study::RunRecord&, int, int)> run_printer(bool quiet);

}  // namespace stalk::apps
