#pragma once
// The subcommands of c3d-ar; each registers itself on the app and runs from
// its callback, leaving its exit code for main.
#include <CLI/CLI.hpp>

namespace c3d::ar::tools {

void add_calibrate_command(CLI::App& app);
void add_run_command(CLI::App& app);
void add_synth_video_command(CLI::App& app);
void add_retrack_command(CLI::App& app);
void add_print_rig_command(CLI::App& app);
/// The exit code of the subcommand that ran.
int exit_code();
void set_exit_code(int code);

}  // namespace c3d::ar::tools
