#include <unistd.h>

#include <chrono>
#include <iostream>
#include <memory>

#include "ar_commands.h"
#include "c3d/ar_runtime/ar_error.h"
#include "c3d/ar_runtime/ar_runner.h"
#include "c3d/ar_runtime/exercise_start.h"
#include "c3d/core/journal/key_file.h"
#include "c3d/core/journal/recording_provenance.h"

namespace c3d::ar::tools {
namespace {

struct RunArgs {
  int camera = -1;
  std::string camera_url, video, images, calib, rig, record, out, video_out, save_camera, keys, exercise, student;
  std::string key_file, place, start_time;
  bool desktop = false, show = false, no_latency = false, static_camera = false, no_filter = false;
  double display_latency_ms = 0;
  double fps = 30;
  int64_t max_frames = -1;
  int width = 0, height = 0;
};

/// This machine's name: where a session was recorded unless --place says.
std::string host_name() {
  char name[256] = {};
  if (gethostname(name, sizeof name - 1) != 0 || name[0] == '\0') return "unknown machine";
  return name;
}

/// The header's provenance: read once here, the live front end, so that the
/// session itself never reads a clock.
journal::RecordingProvenance provenance_of(const RunArgs& a) {
  journal::RecordingProvenance p;
  p.recorder = journal::recorder_name("c3d-ar run");
  p.place = a.place.empty() ? host_name() : a.place;
  if (!a.student.empty()) p.student = a.student;
  p.start_time = a.start_time.empty() ? journal::format_utc_time(std::chrono::system_clock::now()) : a.start_time;
  if (!journal::is_utc_time(p.start_time))
    throw ArError("--start-time '" + p.start_time + "' is not an ISO 8601 UTC time such as 2026-12-18T11:52:13Z");
  return p;
}

int run(const RunArgs& a) {
  try {
    RunOptions o;
    o.record = a.record;
    o.show = a.show;
    o.out_dir = a.out;
    o.video_out = a.video_out;
    o.camera_video = a.save_camera;
    o.latency = !a.no_latency;
    o.max_frames = a.max_frames;
    o.fps = a.fps;
    o.tracker.static_camera = a.static_camera;
    o.tracker.filter = !a.no_filter;
    o.tracker.display_latency_s = a.display_latency_ms / 1000;
    if (!a.exercise.empty()) {
      const ExerciseStart start = read_exercise_start(a.exercise);
      o.session.given = start.given;
      o.header_extra["exercise"] = start.exercise;
    }
    if (!a.student.empty()) o.header_extra["student"] = a.student;
    // A live run reads its clock once for the start time; a run on a file
    // (video, images, a key file) journals the same bytes every time, so it
    // names its provenance only when --start-time gives the time.
    const bool live = a.camera >= 0 || !a.camera_url.empty() || (a.desktop && a.keys.empty());
    if (!a.record.empty() && (live || !a.start_time.empty())) o.provenance = provenance_of(a);
    // A missing key file is an error, never a new key: a journal signed with
    // a key the teacher does not hold would be refused by the grader.
    if (!a.key_file.empty()) o.key = journal::read_key_file(a.key_file);
    Construction construction;
    RunSummary s;
    if (a.desktop) {
      const CameraModel view = a.calib.empty() ? CameraModel::from_fov(1280, 720, 60) : read_camera_file(a.calib);
      std::unique_ptr<KeySource> keys;
      if (!a.keys.empty()) keys = make_script_key_source(read_key_file(a.keys));
      s = run_desktop(o, construction, view, keys.get());
    } else {
      if (a.calib.empty() || a.rig.empty()) throw ArError("--calib and --rig are needed (except with --desktop)");
      const CameraModel camera = read_camera_file(a.calib);
      const Rig rig = read_rig_file(a.rig);
      std::unique_ptr<FrameSource> source;
      if (a.camera >= 0) source = open_camera(a.camera, camera.width, camera.height);
      else if (!a.camera_url.empty()) source = open_camera_stream(a.camera_url, camera.width, camera.height);
      else if (!a.video.empty()) source = open_video_file(a.video);
      else source = open_image_folder(a.images, a.fps);
      s = run_tracked(*source, rig, camera, o, construction);
    }
    print_summary(std::cout, s);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "c3d-ar run: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

Runner add_run_command(CLI::App& app) {
  auto a = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand("run", "Track a camera, a video or images (or the keyboard) into a session");
  auto* cam = cmd->add_option("--camera", a->camera, "Camera device index (OpenCV VideoCapture)");
  auto* url = cmd->add_option("--camera-url", a->camera_url,
                              "A live camera by address: an IP camera or a phone's camera app (http://HOST:PORT/video, "
                              "rtsp://...)");
  auto* vid = cmd->add_option("--video", a->video, "A video file (its own frame times)");
  auto* img = cmd->add_option("--images", a->images, "A folder of images in name order (frame i at i/fps)");
  auto* desk = cmd->add_flag("--desktop", a->desktop,
                             "No camera: the keyboard drives pen and PIP (needs --show or --keys)");
  cmd->add_option("--keys", a->keys, "Desktop mode's keys from a key file (JSON Lines, docs/ar.md); no window needed")
      ->needs(desk);
  cam->excludes(url, vid, img, desk);
  url->excludes(vid, img, desk);
  vid->excludes(img, desk);
  img->excludes(desk);
  cmd->add_option("--calib", a->calib, "Camera file (OpenCV YAML, c3d-ar calibrate)");
  cmd->add_option("--rig", a->rig, "Rig file (JSON, docs/ar.md)");
  cmd->add_option("--record", a->record, "Journal the session to a new SQLite file");
  cmd->add_option("--exercise", a->exercise, "Start from this exercise's given objects (exercise.md); c3d-grade grades the journal");
  cmd->add_option("--student", a->student, "The student's name in the journal's header");
  cmd->add_option("--key-file", a->key_file,
                  "Sign the journal with the class key in this file (c3d-grade --key-file checks it)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--place", a->place, "The room or machine named in the journal's header (default: the host name)");
  cmd->add_option("--start-time", a->start_time,
                  "The recording's start in the header, ISO 8601 UTC (default: now for a live run; a run on a file "
                  "names its provenance only with it)");
  cmd->add_option("--save-camera", a->save_camera, "The camera frames as a video beside the journal (.avi/.mkv/.mp4)");
  cmd->add_flag("--show", a->show, "Show the overlay in a window (space: pen button, mouse: pen button, q/Esc: quit)");
  cmd->add_option("--out", a->out, "Write the overlay frames as PNG files into DIR");
  cmd->add_option("--video-out", a->video_out, "Write the overlay frames as a video");
  cmd->add_option("--fps", a->fps, "Frames per second of --images or --desktop (default 30)");
  cmd->add_option("--max-frames", a->max_frames, "Stop after this many frames");
  cmd->add_flag("--no-latency", a->no_latency, "Do not journal per-frame latency (byte-identical journals of a file)");
  cmd->add_flag("--static-camera", a->static_camera, "The camera stands still (on the table)");
  cmd->add_flag("--no-filter", a->no_filter, "No One Euro smoothing");
  cmd->add_option("--display-latency", a->display_latency_ms,
                  "Milliseconds from capture to display: the overlay draws the poses predicted for then (default 0)")
      ->check(CLI::Range(0.0, 10000.0));
  return [a] {
    if (a->camera < 0 && a->camera_url.empty() && a->video.empty() && a->images.empty() && !a->desktop) {
      std::cerr << "c3d-ar run: one of --camera, --camera-url, --video, --images or --desktop is needed\n";
      return 2;
    }
    return run(*a);
  };
}

}  // namespace c3d::ar::tools
