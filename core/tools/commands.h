#pragma once
// The subcommands of the `c3d` executable. Each adds itself to the app and
// returns the function that runs it (its exit code).
#include "c3d/core/tools/subcommand_runner.h"

namespace c3d::tools {

Runner add_eval_command(CLI::App& app);
Runner add_export_command(CLI::App& app);
Runner add_replay_command(CLI::App& app);
Runner add_journal_command(CLI::App& app);
Runner add_ops_command(CLI::App& app);

}  // namespace c3d::tools
