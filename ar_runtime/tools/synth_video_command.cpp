#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <variant>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "ar_commands.h"
#include "c3d/ar_runtime/ar_error.h"
#include "c3d/ar_runtime/synthetic_camera.h"
#include "c3d/core/journal/journal_open.h"

namespace c3d::ar::tools {
namespace {

struct SynthArgs {
  std::string session, rig, calib, output, follow;
  double fps = 30;
  std::vector<double> eye{-0.04, -0.66, 0.5}, target{-0.15, -0.21, 0.06};  // the closed loop's table camera
  bool painter = false;
};

int run(const SynthArgs& a) {
  try {
    if (a.eye.size() != 3 || a.target.size() != 3) throw ArError("--eye and --target take x y z");
    const auto reader = journal::open_journal_reader(a.session);
    std::vector<journal::Sample> samples;
    reader->for_each(0, [&](std::size_t, const journal::Record& r) {
      if (const auto* s = std::get_if<journal::Sample>(&r)) samples.push_back(*s);
      return true;
    });
    const DeviceTrajectory truth(samples);
    SyntheticCameraOptions o;
    o.backend = a.painter ? SyntheticBackend::Painter : SyntheticBackend::Renderer;
    o.world_from_camera = camera_looking_at({a.eye[0], a.eye[1], a.eye[2]}, {a.target[0], a.target[1], a.target[2]});
    if (!a.follow.empty()) o.follow_device = a.follow;
    SyntheticCamera camera(read_rig_file(a.rig), read_camera_file(a.calib), o);
    const bool to_dir = std::filesystem::path(a.output).extension().empty();
    if (to_dir) std::filesystem::create_directories(a.output);
    cv::VideoWriter video;
    const int frames = static_cast<int>(truth.end_time() * a.fps);
    int written = 0;
    for (int i = 0; i < frames; ++i) {
      const auto image = camera.frame_at(truth, i / a.fps);
      if (!image) continue;
      if (to_dir) {
        char name[64];
        std::snprintf(name, sizeof name, "frame_%06d.png", i);
        cv::imwrite((std::filesystem::path(a.output) / name).string(), *image);
      } else {
        if (!video.isOpened()) {
          video.open(a.output, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), a.fps, image->size());
          if (!video.isOpened()) throw ArError("video " + a.output + ": cannot be written");
        }
        video.write(*image);
      }
      ++written;
    }
    std::cout << "wrote " << written << " frames to " << a.output << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "c3d-ar synth-video: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

Runner add_synth_video_command(CLI::App& app) {
  auto a = std::make_shared<SynthArgs>();
  CLI::App* cmd = app.add_subcommand("synth-video", "Film a session's devices as tags: a synthetic camera video");
  cmd->add_option("session", a->session, "A session (.sqlite or .jsonl) with samples")->required();
  cmd->add_option("--rig", a->rig, "Rig file")->required();
  cmd->add_option("--calib", a->calib, "Camera file (no distortion is drawn)")->required();
  cmd->add_option("-o,--output", a->output, "A folder (PNG frames, for --images) or a video file (.avi)")->required();
  cmd->add_option("--fps", a->fps, "Frames per second (default 30)");
  cmd->add_option("--eye", a->eye, "Fixed camera position x y z (metres)")->expected(3);
  cmd->add_option("--target", a->target, "Point the fixed camera looks at")->expected(3);
  cmd->add_option("--follow", a->follow, "Ride on this device (HMD convention), e.g. hmd0");
  cmd->add_flag("--painter", a->painter, "Draw by homography instead of the OSMesa renderer");
  return [a] { return run(*a); };
}

}  // namespace c3d::ar::tools
