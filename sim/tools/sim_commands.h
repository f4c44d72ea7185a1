#pragma once
// The subcommands of the `c3d-sim` executable. Each adds itself to the app and
// returns the function that runs it (its exit code).
#include "c3d/core/tools/subcommand_runner.h"

namespace c3d::sim::tools {

using c3d::tools::Runner;

Runner add_synth_command(CLI::App& app);   // c3d-sim synth SCRIPT.jsonl -o SESSION.sqlite
Runner add_replay_command(CLI::App& app);  // c3d-sim replay SESSION -o DIR

}  // namespace c3d::sim::tools
