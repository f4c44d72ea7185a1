#pragma once
// The subcommands of c3d-ar. Each adds itself to the app and returns the
// function that runs it (its exit code).
#include "c3d/core/tools/subcommand_runner.h"

namespace c3d::ar::tools {

using c3d::tools::Runner;

Runner add_calibrate_command(CLI::App& app);
Runner add_run_command(CLI::App& app);
Runner add_synth_video_command(CLI::App& app);
Runner add_retrack_command(CLI::App& app);
Runner add_print_rig_command(CLI::App& app);

}  // namespace c3d::ar::tools
