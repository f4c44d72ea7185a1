// c3d-ar: the live AR runtime's command line (thin: parsing and exit codes).
//   c3d-ar calibrate IMAGES... -o camera.yml [--board 9x6] [--square 0.025] | [--rig RIG.json [--min-tags 4]]
//   c3d-ar run (--camera N | --camera-url URL | --video FILE | --images DIR | --desktop) --calib camera.yml --rig rig.json
//              [--record SESSION.sqlite] [--show | --out DIR | --video-out FILE] ...
//   c3d-ar synth-video SESSION --rig rig.json --calib camera.yml -o DIR|FILE [--fps 30] [--eye x,y,z --target x,y,z]
//   c3d-ar retrack OLD.sqlite -o NEW.sqlite [--rig FILE] [--calib FILE] [--current-tracker] [--static-camera|--moving-camera] [--filter|--no-filter]
//   c3d-ar print-rig RIG.json -o SHEET.svg [--page a4|letter]
// Exit codes: 0 fine, 1 an error (a message naming the file), 2 a usage error.
#include "ar_commands.h"
#include "c3d/core/tools/subcommand_runner.h"

int main(int argc, char** argv) {
  CLI::App app{"c3d-ar: camera, AprilTag tracking and the AR overlay over the same core"};
  using namespace c3d::ar::tools;
  return c3d::tools::run_subcommands(app, argc, argv,
                                     {add_calibrate_command, add_run_command, add_synth_video_command,
                                      add_retrack_command, add_print_rig_command});
}
