// The `stalk` subcommands, one file each; main() registers them in this order.
#pragma once

#include <CLI/CLI.hpp>

namespace stalk::apps {

void add_build_command(CLI::App& app);
void add_explain_command(CLI::App& app);
void add_list_command(CLI::App& app);
void add_run_command(CLI::App& app);
void add_test_commands(CLI::App& app);
void add_study_command(CLI::App& app);
void add_calibrate_command(CLI::App& app);
void add_diagnose_command(CLI::App& app);
void add_blind_test_command(CLI::App& app);
void add_blind_score_command(CLI::App& app);

}  // namespace stalk::apps
