#include "c3d/ar_runtime/ar_runner.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <ostream>
#include <variant>

#include <opencv2/highgui.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "c3d/ar_runtime/ar_error.h"
#include "c3d/ar_runtime/ar_records.h"
#include "c3d/ar_runtime/desktop_keys.h"
#include "c3d/ar_runtime/key_source.h"
#include "c3d/core/journal/checkpoint_maker.h"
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

/// DIR/frame_NNNNNN.png.
void write_frame_png(const std::string& dir, int64_t index, const cv::Mat& image) {
  char name[64];
  std::snprintf(name, sizeof name, "frame_%06lld.png", static_cast<long long>(index));
  const std::string path = (std::filesystem::path(dir) / name).string();
  if (!cv::imwrite(path, image)) throw ArError("cannot write " + path);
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

/// The journal on a new SQLite file, or nothing. Live: a recorder, whose
/// writer thread commits every 20 ms, so the file's pages (not its records)
/// depend on timing. `in_order` (a key file's run): written on this thread
/// with the recorder's checkpoints and a commit every 4096 records, so the
/// file is the same bytes every time.
struct Journal {
  static constexpr std::size_t kRecordsPerCommit = 4096;
  std::unique_ptr<journal::Recorder> recorder;
  std::unique_ptr<journal::SqliteJournalWriter> writer;  // in order
  std::unique_ptr<journal::CheckpointMaker> checkpoints;
  std::size_t records = 0;
  Journal(const RunOptions& options, journal::SessionHeader header, bool in_order = false) {
    const std::string& path = options.record;
    if (path.empty()) return;
    for (const auto& [key, value] : options.header_extra.items()) header.fields[key] = value;
    if (!options.session.given.empty()) header.fields["given"] = options.session.given;
    if (options.provenance) options.provenance->to_header(header);
    if (std::filesystem::exists(path)) throw ArError("journal " + path + " exists (a journal is never overwritten)");
    journal::SqliteJournalOptions store;
    store.key = options.key;
    if (in_order) {
      writer = std::make_unique<journal::SqliteJournalWriter>(path, store);
      writer->write_header(header);
      checkpoints = std::make_unique<journal::CheckpointMaker>();
    } else {
      recorder = std::make_unique<journal::Recorder>(std::make_unique<journal::SqliteJournalWriter>(path, store),
                                                     header);
    }
  }
  RecordSink sink() {
    if (writer) return [this](const journal::Record& rec) { append(rec); };
    if (!recorder) return {};
    return [r = recorder.get()](const journal::Record& rec) { r->record(rec); };
  }
  void append(const journal::Record& rec) {
    writer->append(rec);
    if (const auto* c = std::get_if<journal::CommandRecord>(&rec))
      if (auto cp = checkpoints->after(*c)) writer->append_checkpoint(*cp);
    if (++records % kRecordsPerCommit == 0) writer->flush();
  }
  void close() {
    if (recorder) recorder->close();
    if (writer) writer->close();
  }
};

}  // namespace

RunSummary run_tracked(FrameSource& source, const Rig& rig, const CameraModel& camera, const RunOptions& options,
                       Construction& construction) {
  RigTracker tracker(rig, camera, options.tracker);
  Journal journal(options, ar_session_header(rig, camera,
                                             options.source_name.empty() ? source.describe() : options.source_name,
                                             &options.tracker));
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
    if (overlay)
      composed = overlay->compose(frame->image,
                                  predict_display_poses(tracker, out.tracked, options.tracker.display_latency_s),
                                  construction, session.layer());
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
    if (!options.out_dir.empty()) write_frame_png(options.out_dir, frame->index, composed);
    if (!options.video_out.empty()) {
      if (!overlay_video.isOpened()) overlay_video = open_writer(options.video_out, composed.size(), source.fps());
      overlay_video.write(composed);
    }
    ++summary.frames;
    if (window.open) {
      cv::imshow(window.name, composed);
      const int key = cv::waitKeyEx(1);
      if (is_quit_key(key)) break;
      if (desktop_key_name(key) == "space") window.buttons.key = window.space.press();  // GTK adds modifier bits
    }
  }
  journal.close();
  summary.commands = session.layer().command_count();
  summary.final_hash = state_hash(construction);
  summary.mean_latency_ms = summary.frames ? latency_sum / static_cast<double>(summary.frames) : 0;
  return summary;
}

RunSummary run_desktop(const RunOptions& options, Construction& construction, const CameraModel& view,
                       KeySource* keys) {
  if (!keys && !options.show)
    throw ArError("desktop mode needs --show (the window's keys) or --keys FILE (a key file)");
  if (!(options.fps > 0)) throw ArError("desktop mode needs a frame rate > 0");
  // A rig with no tags: the desktop session has no tracker, only the layer.
  Rig rig;
  RigTracker tracker(rig, view, options.tracker);
  journal::SessionHeader header = ar_session_header(rig, view, "desktop");
  header.fields["desktop"] = true;
  header.fields["devices"] = {"hmd0", "pen0", "pip0"};  // the key map's virtual devices
  Journal journal(options, header, /*in_order=*/keys != nullptr);
  ArSession session(tracker, construction, journal.sink(), options.session);
  const bool draw = options.show || !options.out_dir.empty() || !options.video_out.empty();
  std::unique_ptr<Overlay> overlay;
  if (draw) overlay = std::make_unique<Overlay>(view, options.overlay);
  if (!options.out_dir.empty()) std::filesystem::create_directories(options.out_dir);
  Window window(options.show);
  std::unique_ptr<KeySource> window_keys;
  if (!keys) keys = (window_keys = make_window_key_source(window.buttons)).get();
  cv::VideoWriter video;
  RunSummary summary;
  cv::Mat image;
  bool changed = true;  // only keys change the scene: frames without keys show the last image
  bool last = false;
  while (options.max_frames < 0 || summary.frames < options.max_frames) {
    if (draw) {
      if (changed) {
        const auto hmd = session.layer().view(0).viewpoint.value_or(interaction::DesktopRig::home_hmd());
        const auto cam = sim::render::Camera::from_device_pose(hmd.position, hmd.rotation, render_intrinsics(view));
        image = overlay->render(cam, construction, session.layer());
        if (window.open) cv::imshow(window.name, image);
      }
      if (!options.out_dir.empty()) write_frame_png(options.out_dir, summary.frames, image);
      if (!options.video_out.empty()) {
        if (!video.isOpened()) video = open_writer(options.video_out, image.size(), options.fps);
        video.write(image);
      }
      if (window.open && !window_keys) cv::waitKey(1);  // a scripted run's window only needs its events handled
    }
    ++summary.frames;
    if (last) break;
    // Frame i spans [i/fps, (i+1)/fps): its keys are drawn in frame i+1.
    // The window's keys: OpenCV keeps one key per wait, so a key pressed
    // while a frame is drawn waits, a second one is lost; drawing only after
    // keys keeps that window short.
    const KeyPoll poll = keys->poll(static_cast<double>(summary.frames) / options.fps);
    for (const auto& k : poll.keys) session.process_key(k);
    changed = !poll.keys.empty();
    last = poll.quit;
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
