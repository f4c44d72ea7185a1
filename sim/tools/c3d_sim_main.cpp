// c3d-sim: synthetic sessions and headless rendering of sessions.
#include "c3d/core/tools/subcommand_runner.h"
#include "sim_commands.h"

int main(int argc, char** argv) {
  CLI::App app{"c3d-sim: synthesize Construct3D sessions and replay them headlessly"};
  return c3d::tools::run_subcommands(app, argc, argv,
                                     {c3d::sim::tools::add_synth_command, c3d::sim::tools::add_replay_command});
}
