#include "c3d/ar_runtime/ar_runner.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <ostream>

#include <opencv2/highgui.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "c3d/ar_runtime/ar_error.h"
#include "c3d/ar_runtime/ar_records.h"
#include "c3d/ar_runtime/desktop_keys.h"
#include "c3d/core/journal/journal_recorder.h"
#include "c3d/core/journal/sqlite_journal.h"
#include "c3d/core/state_hash.h"

namespace c3d::ar {
namespace {

double now_ms() {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// The video writer for a path: MJPG in .avi (always available in OpenCV),
/// mp4v in .mp4, FFV1 (lossless) in .mkv.
cv::VideoWriter open_writer(const std::string& path, cv::Size size, double fps) {
  const std::string ext = std::filesystem::path(path).extension().string();
  int fourcc = cv::VideoWriter::fourcc('M', 'J', 'P', 'G');
  if (ext == ".mp4") fourcc = cv::VideoWriter::fourcc('m', 'p', '4', 'v');
  if (ext == ".mkv") fourcc = cv::VideoWriter::fourcc('F', 'F', 'V', '1');
  cv::VideoWriter w(path, fourcc, fps > 0 ? fps : 30, size, true);
  if (!w.isOpened()) throw ArError("video " + path + ": cannot be written (use .avi, .mp4 or .mkv)");
  return w;
}

struct Window {
  std::string name = "c3d-ar";
  ButtonInput buttons;
  ToggleButton space;
  explicit Window(bool show) : open(show) {
    if (!open) return;
    cv::namedWindow(name, cv::WINDOW_AUTOSIZE);
    cv::setMouseCallback(name, &Window::on_mouse, this);
  }
  ~Window() {
    if (open) cv::destroyWindow(name);
  }
  static void on_mouse(int event, int, int, int, void* self) {
    auto* w = static_cast<Window*>(self);
    if (event == cv::EVENT_LBUTTONDOWN) w->buttons.mouse = true;
    if (event == cv::EVENT_LBUTTONUP) w->buttons.mouse = false;
  }
  bool open;
};

/// The journal: a recorder on a new SQLite file, or nothing.
struct Journal {
  std::unique_ptr<journal::Recorder> recorder;
  Journal(const std::string& path, const journal::SessionHeader& header) {
    if (path.empty()) return;
    if (std::filesystem::exists(path)) throw ArError("journal " + path + " exists (a journal is never overwritten)");
    recorder = std::make_unique<journal::Recorder>(std::make_unique<journal::SqliteJournalWriter>(path), header);
  }
  RecordSink sink() {
    if (!recorder) return {};
    return [r = recorder.get()](const journal::Record& rec) { r->record(rec); };
  }
  void close() {
    if (recorder) recorder->close();
  }
};

}  // namespace

RunSummary run_tracked(FrameSource& source, const Rig& rig, const CameraModel& camera, const RunOptions& options,
                       Construction& construction) {
  RigTracker tracker(rig, camera, options.tracker);
  Journal journal(options.record, ar_session_header(rig, camera, options.source_name.empty() ? source.describe()
                                                                                            : options.source_name));
  ArSession session(tracker, construction, journal.sink(), options.session);
  const bool draw = options.show || !options.out_dir.empty() || !options.video_out.empty();
  std::unique_ptr<Overlay> overlay;
  if (draw) overlay = std::make_unique<Overlay>(camera, options.overlay);
  if (!options.out_dir.empty()) std::filesystem::create_directories(options.out_dir);
  Window window(options.show);
  cv::VideoWriter overlay_video, camera_video;
  RunSummary summary;
  double latency_sum = 0;
  while (options.max_frames < 0 || summary.frames < options.max_frames) {
    const double t0 = now_ms();
    auto frame = source.next();
    if (!frame) break;
    const double t_in = now_ms();
    if (!options.camera_video.empty()) {
      if (!camera_video.isOpened())
        camera_video = open_writer(options.camera_video, frame->image.size(), source.fps());
      camera_video.write(frame->image);
    }
    const FrameOutcome out = session.process_frame(*frame, window.buttons);
    const double t_tracked = now_ms();
    summary.tracked_frames += out.tracked.world_visible;
    cv::Mat composed;
    if (overlay) composed = overlay->compose(frame->image, out.tracked.world_from_camera, construction, session.layer());
    const double t_out = now_ms();
    const double total = t_out - t_in;
    latency_sum += total;
    summary.max_latency_ms = std::max(summary.max_latency_ms, total);
    if (options.latency) {
      nlohmann::ordered_json l;
      l["frame"] = frame->index;
      l["capture_ms"] = t_in - t0;
      l["track_ms"] = t_tracked - t_in;
      l["overlay_ms"] = t_out - t_tracked;
      l["total_ms"] = total;
      session.record(journal::EventRecord{frame->t, kLatencyRecordKey, l});
    }
    if (!options.out_dir.empty()) {
      char name[64];
      std::snprintf(name, sizeof name, "frame_%06lld.png", static_cast<long long>(frame->index));
      if (!cv::imwrite((std::filesystem::path(options.out_dir) / name).string(), composed))
        throw ArError("cannot write " + (std::filesystem::path(options.out_dir) / name).string());
    }
    if (!options.video_out.empty()) {
      if (!overlay_video.isOpened()) overlay_video = open_writer(options.video_out, composed.size(), source.fps());
      overlay_video.write(composed);
    }
    ++summary.frames;
    if (window.open) {
      cv::imshow(window.name, composed);
      const int key = cv::waitKeyEx(1);
      if (is_quit_key(key)) break;
      if (key == ' ') window.buttons.key = window.space.press();
    }
  }
  journal.close();
  summary.commands = session.layer().command_count();
  summary.final_hash = state_hash(construction);
  summary.mean_latency_ms = summary.frames ? latency_sum / static_cast<double>(summary.frames) : 0;
  return summary;
}

RunSummary run_desktop(const RunOptions& options, Construction& construction, const CameraModel& view) {
  if (!options.show) throw ArError("desktop mode needs --show: its keys come from the window");
  // A rig with no tags: the desktop session has no tracker, only the layer.
  Rig rig;
  RigTracker tracker(rig, view, options.tracker);
  journal::SessionHeader header = ar_session_header(rig, view, "desktop");
  header.fields["desktop"] = true;
  Journal journal(options.record, header);
  ArSession session(tracker, construction, journal.sink(), options.session);
  Overlay overlay(view, options.overlay);
  Window window(true);
  const Clock clock = steady_clock_seconds();
  const double origin = clock();
  RunSummary summary;
  while (options.max_frames < 0 || summary.frames < options.max_frames) {
    const auto hmd = session.layer().view(0).viewpoint.value_or(interaction::DesktopRig::home_hmd());
    const auto cam = sim::render::Camera::from_device_pose(hmd.position, hmd.rotation, render_intrinsics(view));
    const cv::Mat image = overlay.render(cam, construction, session.layer());
    cv::imshow(window.name, image);
    ++summary.frames;
    const int key = cv::waitKeyEx(30);
    if (is_quit_key(key)) break;
    const double t = clock() - origin;
    if (const auto name = desktop_key_name(key)) {
      if (*name == "space") {
        session.process_key({t, 0, "space", window.space.press()});
      } else {
        session.process_key({t, 0, *name, true});
      }
    }
    if (window.buttons.mouse != window.buttons.key) {  // the mouse button presses and releases
      window.buttons.key = window.buttons.mouse;
      session.process_key({t, 0, "space", window.buttons.mouse});
    }
  }
  journal.close();
  summary.commands = session.layer().command_count();
  summary.final_hash = state_hash(construction);
  return summary;
}

void print_summary(std::ostream& out, const RunSummary& s) {
  out << "frames " << s.frames << " (board tracked in " << s.tracked_frames << ")\n"
      << "commands " << s.commands << "\n";
  if (s.timed) out << "latency mean " << s.mean_latency_ms << " ms, max " << s.max_latency_ms << " ms\n";
  else out << "latency not measured (re-tracked from a journal)\n";
  out << "hash " << s.final_hash << "\n";
}

}  // namespace c3d::ar
