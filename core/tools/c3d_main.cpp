// c3d: the command-line front end of the construction kernel.
#include <iostream>
#include <map>

#include "commands.h"

int main(int argc, char** argv) {
  CLI::App app{"c3d: dynamic 3D geometry (Construct3D) - construction kernel tools"};
  app.require_subcommand(1);
  std::map<CLI::App*, c3d::tools::Runner> runners;
  auto add = [&](c3d::tools::Runner (*adder)(CLI::App&)) {
    const std::size_t before = app.get_subcommands({}).size();
    c3d::tools::Runner r = adder(app);
    runners[app.get_subcommands({}).at(before)] = std::move(r);
  };
  add(c3d::tools::add_eval_command);
  add(c3d::tools::add_export_command);
  add(c3d::tools::add_replay_command);
  add(c3d::tools::add_journal_command);
  add(c3d::tools::add_ops_command);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;  // usage error
  }
  for (auto& [sub, run] : runners)
    if (sub->parsed()) return run();
  return 2;
}
