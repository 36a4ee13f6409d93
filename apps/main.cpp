// stalk: the command line. Exit codes: 0 ok, 1 run failed, 2 bad input.
#include <iostream>

#include <yaml-cpp/yaml.h>

#include "apps/commands.h"
#include "base/error.h"
#include "study/cluster.h"

namespace {

int run(int argc, char** argv);

}  // namespace

int main(int argc, char** argv) {
  // Under mpirun a study spreads over the ranks (lib/study/cluster.h); otherwise a no-op.
  stalk::study::start_cluster(argc, argv);
  const int code = run(argc, argv);
  stalk::study::finish_cluster();
  return code;
}

namespace {

int run(int argc, char** argv) {
  using namespace stalk;
  CLI::App app{"stalkdem: discrete-element models of plant stalks", "stalk"};
  app.require_subcommand(1);
  apps::add_build_command(app);
  apps::add_explain_command(app);
  apps::add_list_command(app);
  apps::add_run_command(app);
  apps::add_test_commands(app);
  apps::add_study_command(app);
  apps::add_calibrate_command(app);
  apps::add_diagnose_command(app);
  apps::add_blind_test_command(app);
  apps::add_blind_score_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::cerr << "command line: error: " << e.what() << "\n";
    return base::kExitBadInput;
  } catch (const base::InputError& e) {
    std::cerr << e.what() << "\n";
    return base::kExitBadInput;
  } catch (const YAML::Exception& e) {
    // Input the schema could not see, such as a tag yaml-cpp cannot convert.
    std::cerr << "error: YAML: " << e.what() << "\n";
    return base::kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return base::kExitRunFailed;
  }
  return base::kExitOk;
}

}  // namespace
