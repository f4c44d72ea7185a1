#include <iostream>
#include <memory>

#include "ar_commands.h"
#include "c3d/ar_runtime/ar_error.h"
#include "c3d/ar_runtime/retrack.h"
#include "c3d/core/journal/key_file.h"

namespace c3d::ar::tools {
namespace {

struct RetrackArgs {
  std::string old_journal, out, rig, calib, key_file;
  bool static_camera = false, moving_camera = false, filter = false, no_filter = false, current_tracker = false;
};

int retrack(const RetrackArgs& a) {
  try {
    RetrackOptions o;
    if (!a.rig.empty()) o.rig = read_rig_file(a.rig);
    if (!a.calib.empty()) o.camera = read_camera_file(a.calib);
    // Unless told otherwise, the session is re-tracked as its header says it was tracked.
    o.current_settings = a.current_tracker;
    if (a.static_camera || a.moving_camera) o.static_camera = a.static_camera;
    if (a.filter || a.no_filter) o.filter = a.filter;
    // A missing key file is an error, never a new key (as for run --key-file).
    if (!a.key_file.empty()) o.key = journal::read_key_file(a.key_file);
    Construction construction;
    print_summary(std::cout, retrack_journal(a.old_journal, a.out, o, construction));
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "c3d-ar retrack: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

Runner add_retrack_command(CLI::App& app) {
  auto a = std::make_shared<RetrackArgs>();
  CLI::App* cmd = app.add_subcommand("retrack", "Re-run an AR session's journaled detections with the current tracker");
  cmd->add_option("journal", a->old_journal, "The old session (a journal written by c3d-ar run)")->required();
  cmd->add_option("-o,--out", a->out, "The new journal (a new .sqlite file; never overwritten)")->required();
  cmd->add_option("--rig", a->rig, "A rig file instead of the old header's (e.g. a corrected tip offset)");
  cmd->add_option("--calib", a->calib, "A camera file instead of the old header's");
  auto* fixed = cmd->add_flag("--static-camera", a->static_camera,
                              "The camera stood still (on the table); default: as the old header's tracker says");
  cmd->add_flag("--moving-camera", a->moving_camera, "The camera moved (on the head)")->excludes(fixed);
  auto* unfiltered = cmd->add_flag("--no-filter", a->no_filter, "No smoothing; default: as the old header says");
  cmd->add_flag("--filter", a->filter, "Smoothing by the filter the settings name (the old header's, One Euro for a header without one; --current-tracker: the motion model)")->excludes(unfiltered);
  cmd->add_flag("--current-tracker", a->current_tracker,
                "This runtime's tracker settings instead of the old header's (its camera mode and filter switch kept)");
  cmd->add_option("--key-file", a->key_file,
                  "Sign the new journal with the class key in this file (the old one must be signed with it)")
      ->check(CLI::ExistingFile);
  return [a] { return retrack(*a); };
}

}  // namespace c3d::ar::tools
