// c3d: the command-line front end of the construction kernel.
#include "c3d/core/tools/subcommand_runner.h"
#include "commands.h"

int main(int argc, char** argv) {
  CLI::App app{"c3d: dynamic 3D geometry (Construct3D) - construction kernel tools"};
  using namespace c3d::tools;
  return run_subcommands(app, argc, argv,
                         {add_eval_command, add_export_command, add_replay_command, add_journal_command,
                          add_ops_command});
}
