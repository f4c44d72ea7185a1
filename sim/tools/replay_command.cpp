// `c3d-sim replay SESSION -o DIR`: replays a session (.sqlite journal or
// .jsonl) headlessly and renders what a user's HMD or an observer saw, with
// OSMesa (no display, no GPU): a PNG sequence, a video, a contact sheet or a
// single snapshot. Same session and options, same PNG bytes.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <regex>
#include <string>

#include "c3d/core/journal/journal_open.h"
#include "c3d/sim/render/contact_sheet.h"
#include "c3d/sim/render/frame_schedule.h"
#include "c3d/sim/render/session_render.h"
#include "c3d/sim/render/video_writer.h"
#include "sim_commands.h"

namespace c3d::sim::tools {

namespace {

namespace fs = std::filesystem;
using namespace c3d::sim::render;

struct ReplayRenderOptions {
  std::string session, out_dir;
  std::string view = "hmd0";
  double fps = 30, rate = 1;
  std::string size = "1280x720";
  std::optional<double> from, to;
  std::optional<std::string> snapshot;  // seconds, or "end"
  bool frames = false;
  std::string video, contact_sheet;
  bool verify = false;
  std::string ui = "auto";
  double eye_distance = 0.064, fov = 60, orbit_speed = 0, surface_opacity = 1;
  int msaa = 4;
  bool comb = false, no_devices = false, no_hud = false, no_grid = false, no_labels = false, null_backend = false, quiet = false;
  std::string curvature = "none";
};

bool parse_size(const std::string& s, int& w, int& h) {
  std::smatch m;
  static const std::regex re("^([0-9]{1,5})x([0-9]{1,5})$");
  if (!std::regex_match(s, m, re)) return false;
  w = std::stoi(m[1]);
  h = std::stoi(m[2]);
  return w >= 16 && h >= 16 && w <= 8192 && h <= 8192;
}

/// A progress bar on standard error, only when it is a terminal.
class Progress {
 public:
  Progress(std::size_t total, bool enabled) : total_(total), enabled_(enabled && isatty(2)) {}
  void update(std::size_t done) {
    if (!enabled_) return;
    const int width = 40;
    const int filled = total_ ? static_cast<int>(width * done / total_) : width;
    std::fprintf(stderr, "\r[%s%s] %zu/%zu frames", std::string(filled, '#').c_str(),
                 std::string(width - filled, ' ').c_str(), done, total_);
    std::fflush(stderr);
  }
  void finish() {
    if (enabled_) std::fprintf(stderr, "\n");
  }

 private:
  std::size_t total_;
  bool enabled_;
};

std::string frame_name(std::size_t k) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "frame_%06zu.png", k);
  return buf;
}

int fail(const std::string& message, int code = 1) {
  std::cerr << "c3d-sim replay: " << message << "\n";
  return code;
}

/// The time of --snapshot T (nullopt: "end"), or an error message.
std::optional<double> snapshot_time(const std::string& text, std::string& error) {
  if (text == "end") return std::nullopt;
  double t = 0;
  std::size_t used = 0;
  try {
    t = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !std::isfinite(t))
    error = "--snapshot needs a time in seconds or 'end' (got '" + text + "')";
  return t;
}

int run(const ReplayRenderOptions& opt) {
  SessionRenderOptions ro;
  const auto view = parse_session_view(opt.view);
  if (!view) return fail("--view must be hmdN, stereoN, pipN or observer (got '" + opt.view + "')", 2);
  ro.view = *view;
  if (!parse_size(opt.size, ro.width, ro.height))
    return fail("--size must be WxH with 16 to 8192 pixels a side (got '" + opt.size + "')", 2);
  if (opt.msaa < 1 || opt.msaa > 16) return fail("--msaa must be 1 to 16", 2);
  if (opt.ui == "auto") ro.ui = UiSource::Auto;
  else if (opt.ui == "layer") ro.ui = UiSource::Layer;
  else if (opt.ui == "events") ro.ui = UiSource::Events;
  else return fail("--ui must be auto, layer or events", 2);
  if (opt.curvature == "none") ro.surface_coloring = SurfaceColoring::Plain;
  else if (opt.curvature == "gaussian") ro.surface_coloring = SurfaceColoring::Gaussian;
  else if (opt.curvature == "mean") ro.surface_coloring = SurfaceColoring::Mean;
  else return fail("--curvature must be none, gaussian or mean", 2);
  if (!std::isfinite(opt.eye_distance) || opt.eye_distance < 0 || opt.eye_distance > 1)
    return fail("--eye-distance must be 0 to 1 metre", 2);
  if (!(opt.fov > 1 && opt.fov < 179)) return fail("--fov must be 1 to 179 degrees", 2);
  if (!(opt.surface_opacity > 0 && opt.surface_opacity <= 1)) return fail("--surface-opacity must be above 0 and at most 1", 2);
  const bool want_frames = opt.frames || (opt.video.empty() && opt.contact_sheet.empty() && !opt.snapshot);
  ro.fov_degrees = opt.fov;
  ro.eye_distance = opt.eye_distance;
  ro.orbit_degrees_per_second = opt.orbit_speed;
  ro.hud = !opt.no_hud;
  ro.backend = opt.null_backend ? Backend::Null : Backend::OSMesa;
  ro.renderer.msaa_samples = opt.msaa;
  ro.verify = opt.verify;
  ro.curvature_comb = opt.comb;
  ro.grid = !opt.no_grid;
  ro.labels = !opt.no_labels;
  ro.devices = !opt.no_devices;
  ro.surface_opacity = static_cast<float>(opt.surface_opacity);

  std::unique_ptr<journal::JournalReader> reader;
  try {
    reader = journal::open_journal_reader(opt.session);
  } catch (const Error& e) {
    const std::string m = e.what();
    return fail(m.rfind(opt.session, 0) == 0 ? m : opt.session + ": " + m);
  }

  try {
    fs::create_directories(opt.out_dir);
    SessionRenderer session(*reader, ro);
    const SessionOverview& ov = session.overview();

    FrameSchedule schedule;
    schedule.fps = opt.fps;
    schedule.rate = opt.rate;
    schedule.from = opt.from.value_or(std::min(0.0, ov.start));
    schedule.to = opt.to.value_or(ov.end);
    std::vector<double> times;
    if (opt.snapshot) {
      std::string error;
      const std::optional<double> t = snapshot_time(*opt.snapshot, error);
      if (!error.empty()) return fail(error, 2);
      times = {t.value_or(ov.end)};
    } else {
      try {
        times = schedule.times();
      } catch (const Error& e) {
        return fail(e.what(), 2);
      }
    }

    std::unique_ptr<VideoWriter> video;
    if (!opt.video.empty() && !opt.snapshot) {
      video = std::make_unique<VideoWriter>(opt.video, opt.fps / 1.0, ro.width, ro.height);
      if (!video->warning().empty()) std::cerr << "c3d-sim replay: warning: " << opt.video << ": " << video->warning() << "\n";
    }
    const std::vector<std::size_t> sheet_frames = contact_sheet_frames(times.size());
    std::vector<ContactFrame> sheet;
    std::size_t next_sheet = 0;

    Progress progress(times.size(), !opt.quiet);
    for (std::size_t k = 0; k < times.size(); ++k) {
      const double t = times[k];
      const bool told_fallback = session.showed_observer_instead();
      const Image frame = session.render(t);
      if (!told_fallback && session.showed_observer_instead())
        std::cerr << "c3d-sim replay: note: no samples of "
                  << (view->type == SessionView::Type::Pip ? "pip" : "hmd") << view->user
                  << " yet; showing the observer's view until there are\n";
      if (opt.snapshot) {
        char name[64];
        if (*opt.snapshot == "end") std::snprintf(name, sizeof name, "snapshot_end.png");
        else std::snprintf(name, sizeof name, "snapshot_%.3f.png", t);
        write_png(frame, (fs::path(opt.out_dir) / name).string());
      } else {
        if (want_frames) write_png(frame, (fs::path(opt.out_dir) / frame_name(k)).string());
        if (video) video->write(frame);
        if (!opt.contact_sheet.empty() && next_sheet < sheet_frames.size() && sheet_frames[next_sheet] == k) {
          sheet.push_back({t, frame});
          ++next_sheet;
        }
      }
      progress.update(k + 1);
    }
    progress.finish();
    if (video) video->close();
    if (!opt.contact_sheet.empty() && !sheet.empty()) write_png(make_contact_sheet(sheet), opt.contact_sheet);
    for (const auto& w : session.warnings()) std::cerr << opt.session << ": warning: " << w << "\n";
    if (!opt.quiet)
      std::cerr << "c3d-sim replay: " << times.size() << " frame" << (times.size() == 1 ? "" : "s") << " of "
                << opt.session << " (" << (session.ui_source() == UiSource::Layer ? "UI from the samples" : "UI from the events")
                << ")\n";
  } catch (const ReplayDiverged& e) {
    return fail(opt.session + ": " + e.what());
  } catch (const Error& e) {
    return fail(e.what());
  } catch (const std::exception& e) {
    return fail(std::string("unexpected failure: ") + e.what());
  }
  return 0;
}

}  // namespace

Runner add_replay_command(CLI::App& app) {
  auto opt = std::make_shared<ReplayRenderOptions>();
  CLI::App* sub = app.add_subcommand("replay", "Replay a session headlessly and render it with OSMesa");
  sub->add_option("session", opt->session, "session file (.sqlite journal or .jsonl)")->required();
  sub->add_option("-o,--out", opt->out_dir, "output folder (PNG frames, snapshots)")->required();
  sub->add_option("--view", opt->view, "hmdN (user N's HMD), stereoN (side by side), pipN (user N's panel) or observer")
      ->capture_default_str();
  sub->add_option("--fps", opt->fps, "frames per second of the output")->capture_default_str();
  sub->add_option("--size", opt->size, "image size WxH (stereo: both eyes together)")->capture_default_str();
  sub->add_option("--from", opt->from, "first session time shown (seconds; default the start)");
  sub->add_option("--to", opt->to, "last session time shown (seconds; default the end)");
  sub->add_option("--rate", opt->rate, "session seconds per video second")->capture_default_str();
  sub->add_flag("--frames", opt->frames, "write the PNG sequence DIR/frame_NNNNNN.png (default without other outputs)");
  sub->add_option("--video", opt->video, "also write a video (H.264 in MP4, e.g. FILE.mp4)");
  sub->add_option("--contact-sheet", opt->contact_sheet, "also write thumbnails over time to this PNG");
  sub->add_option("--snapshot", opt->snapshot, "render only the frame at session time T (seconds, or 'end') to DIR/snapshot_T.png");
  sub->add_flag("--verify", opt->verify, "compare every recorded state hash; exit 1 at the first difference");
  sub->add_option("--ui", opt->ui, "where highlight, selection, preview and PIP come from: auto, layer, events")
      ->capture_default_str();
  sub->add_option("--eye-distance", opt->eye_distance, "stereo eye distance (metres)")->capture_default_str();
  sub->add_option("--fov", opt->fov, "vertical field of view (degrees)")->capture_default_str();
  sub->add_option("--orbit", opt->orbit_speed, "observer: degrees per session second about the scene")
      ->capture_default_str();
  sub->add_option("--msaa", opt->msaa, "antialiasing samples (1 = off)")->capture_default_str();
  sub->add_flag("--comb", opt->comb, "curvature combs on curves");
  sub->add_option("--curvature", opt->curvature, "false colour on surfaces: none, gaussian, mean")
      ->capture_default_str();
  sub->add_flag("--no-grid", opt->no_grid, "no ground grid and axes");
  sub->add_flag("--no-labels", opt->no_labels, "no point labels");
  sub->add_flag("--no-devices", opt->no_devices, "no pens, PIPs and HMDs");
  sub->add_flag("--no-hud", opt->no_hud, "no time stamp and status lines over the picture");
  sub->add_option("--surface-opacity", opt->surface_opacity, "opacity of surfaces and solids (0..1]")
      ->capture_default_str();
  sub->add_flag("--null-backend", opt->null_backend, "draw nothing (the null renderer): checks and timing only");
  sub->add_flag("-q,--quiet", opt->quiet, "no progress bar and summary");
  return [opt] { return run(*opt); };
}

}  // namespace c3d::sim::tools
