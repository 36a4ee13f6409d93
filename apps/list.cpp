// stalk list: the registered load cases, the laws, and the built-in inputs.
#include <filesystem>
#include <iostream>

#include <fmt/format.h>

#include "apps/commands.h"
#include "base/embedded.h"
#include "loadcase/registry.h"
#include "material/material.h"

namespace stalk::apps {
namespace {

void print_builtin(const char* folder) {
  std::cout << folder << ":";
  for (const auto& f : base::embedded_files())
    if (std::filesystem::path(f.path).parent_path() == folder) std::cout << " " << f.path;
  std::cout << "\n";
}

}  // namespace

void add_list_command(CLI::App& app) {
  CLI::App* cmd =
      app.add_subcommand("list", "List the load cases, laws, built-in specimens and materials");
  cmd->callback([] {
    std::cout << "load cases (stalk NAME [LOADCASE.yaml]):\n";
    for (const auto& t : loadcase::registry()) {
      std::string fixtures;
      for (const auto& f : t.fixtures)
        fixtures += (fixtures.empty() ? "" : ", ") + f;
      std::cout << fmt::format("  {:9s} {}; fixtures: {}; default: {}\n", t.name, t.summary,
                               fixtures, t.default_file);
    }
    std::cout << "laws:\n"
                 "  contact   hertz_mindlin: Hertz–Mindlin (no slip), EDEM damping or exact "
                 "restitution, type-A rolling friction (docs/theory.md)\n"
                 "  bond      parallel_bond: EDEM Bonding V2 parallel bond, tensile and shear "
                 "failure (docs/theory.md)\n";
    print_builtin("loadcases");
    print_builtin("specimens");
    std::cout << "materials:";
    for (const auto& n : material::Library::builtin_names())
      std::cout << " " << n;
    std::cout << "\n";
  });
}

}  // namespace stalk::apps
