#pragma once
// How every executable of the tree (c3d, c3d-sim, c3d-grade, c3d-ar,
// c3d-class) runs its subcommands: each subcommand adds itself to the app and
// returns the function that runs it; the runner parses the command line and
// runs the one subcommand given. Header-only, for the tools (which link CLI11);
// the libraries do not include it.
//
// Exit codes: the subcommand's own; 0 after --help; 2 for a usage error (with
// CLI11's message on stderr).
#include <cstddef>
#include <functional>
#include <map>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

namespace c3d::tools {

/// Runs a parsed subcommand: its exit code.
using Runner = std::function<int()>;
/// Adds one subcommand to the app and returns its runner.
using AddSubcommand = Runner (*)(CLI::App&);

inline int run_subcommands(CLI::App& app, int argc, const char* const* argv,
                           const std::vector<AddSubcommand>& subcommands) {
  app.require_subcommand(1);
  std::map<const CLI::App*, Runner> runners;
  for (AddSubcommand add : subcommands) {
    const std::size_t before = app.get_subcommands({}).size();
    Runner run = add(app);
    runners[app.get_subcommands({}).at(before)] = std::move(run);
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  for (auto& [sub, run] : runners)
    if (sub->parsed()) return run();
  return 2;
}

}  // namespace c3d::tools
