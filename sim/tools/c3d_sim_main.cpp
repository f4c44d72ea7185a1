// c3d-sim: synthetic sessions and headless rendering of sessions.
#include <map>

#include "sim_commands.h"

int main(int argc, char** argv) {
  CLI::App app{"c3d-sim: synthesize Construct3D sessions and replay them headlessly"};
  app.require_subcommand(1);
  std::map<CLI::App*, c3d::sim::tools::Runner> runners;
  auto add = [&](c3d::sim::tools::Runner (*adder)(CLI::App&)) {
    const std::size_t before = app.get_subcommands({}).size();
    c3d::sim::tools::Runner r = adder(app);
    runners[app.get_subcommands({}).at(before)] = std::move(r);
  };
  add(c3d::sim::tools::add_synth_command);
  add(c3d::sim::tools::add_replay_command);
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
