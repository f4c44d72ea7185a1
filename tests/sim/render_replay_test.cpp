// Replaying sessions for display: the time-to-frame mapping, the c3d-sim
// replay command (frames, snapshot, determinism across processes, headless,
// errors), the session renderer behind it (the same frames, the observer for
// a device without samples, divergence), the session player's UI state
// (highlight and preview in the frames where the layer shows them), one frame
// of every recorded session.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "c3d/core/journal/journal_open.h"
#include "c3d/core/journal/replay.h"
#include "c3d/core/state_hash.h"
#include "c3d/sim/render/construction_scene.h"
#include "c3d/sim/render/frame_schedule.h"
#include "c3d/sim/render/renderer.h"
#include "c3d/sim/render/session_player.h"
#include "c3d/sim/render/session_render.h"
#include "c3d/sim/render/view_presets.h"

namespace c3d::sim::render {
namespace {

namespace fs = std::filesystem;

std::string source(const std::string& rel) { return std::string(C3D_SOURCE_DIR) + "/" + rel; }
const std::string kElementary = source("recordings/sessions/elementary_session.jsonl");
const std::string kHelixSession = source("recordings/sessions/synth/curvature_circle_helix.sqlite");

fs::path fresh_dir(const std::string& name) {
  const fs::path p = fs::path(C3D_BINARY_DIR) / "render_test_out" / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

/// Runs c3d-sim with the display variables removed (headless) and `env`
/// set; its messages are shown when it fails.
int run_sim_with_env(const std::string& env, const std::string& args) {
  // One log per call and process: ctest may run the tests of this file in parallel.
  static int calls = 0;
  const fs::path log = fs::path(C3D_BINARY_DIR) / "render_test_out" /
                       ("c3d-sim-" + std::to_string(getpid()) + "-" + std::to_string(++calls) + ".log");
  const std::string cmd = std::string("env -u DISPLAY -u WAYLAND_DISPLAY ") + env + " " + C3D_SIM_BINARY +
                          " replay " + args + " > " + log.string() + " 2>&1";
  const int status = std::system(cmd.c_str());
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (code != 0) {
    std::ifstream in(log);
    std::cout << "c3d-sim " << args << " -> " << code << ": " << in.rdbuf() << "\n";
  }
  fs::remove(log);
  return code;
}
int run_sim(const std::string& args) { return run_sim_with_env("", args); }

std::string bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::size_t png_count(const fs::path& dir) {
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir)) n += e.path().extension() == ".png";
  return n;
}

TEST(RenderReplay, FrameScheduleMapsFramesToSessionTimes) {
  FrameSchedule s{.fps = 10, .rate = 2, .from = 1, .to = 3};
  ASSERT_EQ(s.frame_count(), 11u);  // 2 s of session at 5 session-s per ... 0.2 s apart
  const auto t = s.times();
  EXPECT_DOUBLE_EQ(t.front(), 1.0);
  EXPECT_NEAR(t[1], 1.2, 1e-12);
  EXPECT_NEAR(t.back(), 3.0, 1e-12);
  EXPECT_EQ(s.frame_at(1.25), 1u);
  EXPECT_EQ(s.frame_at(3.0), 10u);
  EXPECT_FALSE(s.frame_at(0.99).has_value());
  EXPECT_FALSE(s.frame_at(3.01).has_value());
  FrameSchedule one{.fps = 30, .rate = 1, .from = 2, .to = 2};
  EXPECT_EQ(one.frame_count(), 1u);
  FrameSchedule partial{.fps = 4, .rate = 1, .from = 0, .to = 1.1};
  EXPECT_EQ(partial.frame_count(), 5u);  // 0, 0.25, 0.5, 0.75, 1.0
  EXPECT_THROW((FrameSchedule{.fps = 0, .rate = 1, .from = 0, .to = 1}.frame_count()), Error);
  EXPECT_THROW((FrameSchedule{.fps = 30, .rate = -1, .from = 0, .to = 1}.frame_count()), Error);
  EXPECT_THROW((FrameSchedule{.fps = 30, .rate = 1, .from = 2, .to = 1}.frame_count()), Error);
}

TEST(RenderReplay, CommandWritesOneFramePerScheduledTime) {
  const fs::path dir = fresh_dir("frames");
  ASSERT_EQ(run_sim(kElementary + " -o " + dir.string() +
                    " --view observer --fps 2 --from 1 --to 3 --rate 2 --size 64x48 --frames -q"),
            0);
  EXPECT_EQ(png_count(dir), 3u);  // t = 1, 2, 3
  EXPECT_TRUE(fs::exists(dir / "frame_000002.png"));
  const Image im = read_png((dir / "frame_000000.png").string());
  EXPECT_EQ(im.width, 64);
  EXPECT_EQ(im.height, 48);
}

TEST(RenderReplay, FramesAreByteIdenticalAcrossProcessesWithoutADisplay) {
  const fs::path a = fresh_dir("determinism_a"), b = fresh_dir("determinism_b");
  const std::string args = " --view hmd0 --fps 1 --from 30 --to 32 --size 320x180 --frames -q";
  ASSERT_EQ(run_sim(kHelixSession + " -o " + a.string() + args), 0);
  ASSERT_EQ(run_sim(kHelixSession + " -o " + b.string() + args), 0);
  ASSERT_EQ(png_count(a), 3u);
  for (const char* f : {"frame_000000.png", "frame_000001.png", "frame_000002.png"})
    EXPECT_EQ(bytes_of(a / f), bytes_of(b / f)) << f;
}

TEST(RenderReplay, FramesDoNotDependOnLlvmpipesThreadCount) {
  const fs::path a = fresh_dir("threads_1"), b = fresh_dir("threads_3");
  const std::string args = " --snapshot 20 --size 320x180 -q";
  ASSERT_EQ(run_sim_with_env("LP_NUM_THREADS=1", kHelixSession + " -o " + a.string() + args), 0);
  ASSERT_EQ(run_sim_with_env("LP_NUM_THREADS=3", kHelixSession + " -o " + b.string() + args), 0);
  EXPECT_EQ(bytes_of(a / "snapshot_20.000.png"), bytes_of(b / "snapshot_20.000.png"));
}

TEST(RenderReplay, VideoIsWrittenInAnMp4Container) {
  const fs::path dir = fresh_dir("video");
  ASSERT_EQ(run_sim(kElementary + " -o " + dir.string() + " --fps 4 --size 160x96 --video " +
                    (dir / "v.mp4").string() + " -q"),
            0);
  ASSERT_TRUE(fs::exists(dir / "v.mp4"));
  EXPECT_GT(fs::file_size(dir / "v.mp4"), 1000u);
  EXPECT_EQ(bytes_of(dir / "v.mp4").substr(4, 4), "ftyp");  // an MP4 container
  EXPECT_EQ(png_count(dir), 0u);  // --video alone writes no PNG sequence
}

TEST(RenderReplay, SnapshotStereoAndContactSheet) {
  const fs::path dir = fresh_dir("snapshot");
  ASSERT_EQ(run_sim(kHelixSession + " -o " + dir.string() + " --view stereo0 --snapshot 25 --size 320x120 -q"), 0);
  const Image im = read_png((dir / "snapshot_25.000.png").string());
  EXPECT_EQ(im.width, 320);
  const fs::path sheet = dir / "sheet.png";
  ASSERT_EQ(run_sim(kElementary + " -o " + dir.string() + " --fps 2 --size 160x90 --contact-sheet " +
                    sheet.string() + " -q"),
            0);
  EXPECT_GT(read_png(sheet.string()).width, 160 * 3);
}

TEST(RenderReplay, BadOptionsAndFilesExitNonZero) {
  const fs::path dir = fresh_dir("bad");
  EXPECT_EQ(run_sim(kElementary + " -o " + dir.string() + " --view side"), 2);
  EXPECT_EQ(run_sim(kElementary + " -o " + dir.string() + " --size 10"), 2);
  EXPECT_EQ(run_sim(kElementary + " -o " + dir.string() + " --fps 0"), 2);
  EXPECT_EQ(run_sim(kElementary + " -o " + dir.string() + " --from 3 --to 1"), 2);
  EXPECT_EQ(run_sim(dir.string() + "/missing.sqlite -o " + dir.string()), 1);
  const fs::path garbage = dir / "garbage.jsonl";
  std::ofstream(garbage) << "this is not a session\n";
  EXPECT_EQ(run_sim(garbage.string() + " -o " + dir.string()), 1);
  EXPECT_EQ(png_count(dir), 0u);
}

TEST(RenderReplay, SessionViewsAreParsedByName) {
  using Type = SessionView::Type;
  EXPECT_EQ(parse_session_view("observer")->type, Type::Observer);
  EXPECT_EQ(parse_session_view("hmd")->type, Type::Hmd);
  EXPECT_EQ(parse_session_view("hmd")->user, 0);
  EXPECT_EQ(parse_session_view("stereo12")->type, Type::Stereo);
  EXPECT_EQ(parse_session_view("stereo12")->user, 12);
  EXPECT_EQ(parse_session_view("pip3")->type, Type::Pip);
  EXPECT_EQ(parse_session_view("pip3")->user, 3);
  for (const char* bad : {"side", "hmd1234", "HMD0", "observer1", "pip-1", ""})
    EXPECT_FALSE(parse_session_view(bad).has_value()) << bad;
}

TEST(RenderReplay, SessionRendererGivesTheFramesOfTheReplayCommand) {
  const fs::path dir = fresh_dir("session_renderer");
  ASSERT_EQ(run_sim(kHelixSession + " -o " + dir.string() + " --view hmd0 --snapshot 25 --size 160x90 -q"), 0);
  auto reader = journal::open_journal_reader(kHelixSession);
  SessionRenderOptions o;
  o.view = *parse_session_view("hmd0");
  o.width = 160;
  o.height = 90;
  SessionRenderer session(*reader, o);
  EXPECT_EQ(session.ui_source(), UiSource::Layer);
  const Image frame = session.render(25);
  EXPECT_EQ(frame.width, 160);
  EXPECT_EQ(frame.height, 90);
  write_png(frame, (dir / "library.png").string());
  EXPECT_EQ(bytes_of(dir / "library.png"), bytes_of(dir / "snapshot_25.000.png"));
  EXPECT_FALSE(session.showed_observer_instead());
  EXPECT_THROW(session.render(1), Error);  // time never goes back
}

TEST(RenderReplay, SessionRendererShowsTheObserverForADeviceWithoutSamples) {
  auto reader = journal::open_journal_reader(kHelixSession);
  SessionRenderOptions o;
  o.width = 96;
  o.height = 64;
  o.renderer.msaa_samples = 1;
  SessionRenderer observer(*reader, o);
  o.view = *parse_session_view("pip7");  // no user 7 in the session
  SessionRenderer pip7(*reader, o);
  o.view = *parse_session_view("stereo0");
  SessionRenderer stereo(*reader, o);
  for (double t : {0.0, 10.0, 30.0}) {
    const Image a = observer.render(t), b = pip7.render(t), c = stereo.render(t);
    EXPECT_EQ(a.pixels, b.pixels) << t;
    EXPECT_EQ(c.width, 96) << t;  // both eyes in the frame's width
    EXPECT_NE(a.pixels, c.pixels) << t;
  }
  EXPECT_FALSE(observer.showed_observer_instead());
  EXPECT_TRUE(pip7.showed_observer_instead());
}

TEST(RenderReplay, SessionRendererStopsAtTheFirstRecordThatDiverges) {
  const fs::path dir = fresh_dir("session_renderer_diverged");
  const fs::path edited = dir / "edited.jsonl";
  {
    // The elementary session with its first recorded hash changed.
    std::ifstream in(kElementary);
    std::ofstream out(edited);
    std::string line;
    bool changed = false;
    while (std::getline(in, line)) {
      const auto at = line.find("\"hash\":\"");
      if (!changed && at != std::string::npos) {
        const std::size_t digit = at + 8;
        line[digit] = line[digit] == '0' ? '1' : '0';
        changed = true;
      }
      out << line << "\n";
    }
    ASSERT_TRUE(changed);
  }
  auto reader = journal::open_journal_reader(edited.string());
  SessionRenderOptions o;
  o.width = 64;
  o.height = 48;
  o.backend = Backend::Null;
  o.verify = true;
  SessionRenderer session(*reader, o);
  try {
    session.render(session.overview().end);
    FAIL() << "the edited hash was not noticed";
  } catch (const ReplayDiverged& e) {
    EXPECT_EQ(e.divergence().reason, journal::Divergence::Reason::HashMismatch);
    EXPECT_NE(std::string(e.what()).find("replay diverged at record"), std::string::npos) << e.what();
  }
}

TEST(RenderReplay, PlayerReachesTheSameConstructionAsCoreReplay) {
  auto reader = journal::open_journal_reader(kHelixSession);
  Construction reference;
  journal::replay(*reader, reference);
  SessionPlayer player(*reader, {.verify = true});
  EXPECT_EQ(player.ui_source(), UiSource::Layer);  // a synthetic recording: the samples drove it
  const auto& r = player.advance_to(player.overview().end);
  EXPECT_FALSE(r.divergence.has_value());
  EXPECT_EQ(state_hash(player.construction()), state_hash(reference));
  EXPECT_TRUE(player.warnings().empty()) << player.warnings().front();
  EXPECT_THROW(player.advance_to(0), Error);  // time never goes back
}

TEST(RenderReplay, TypedSessionTakesItsUiFromTheRecordedEvents) {
  auto reader = journal::open_journal_reader(kElementary);
  SessionPlayer player(*reader);
  EXPECT_EQ(player.ui_source(), UiSource::Events);
  player.advance_to(1.0);
  EXPECT_EQ(player.construction().size(), 2u);  // A and B at t 0.5 and 1.0
}

/// Renders the player's state now, and the same without highlights,
/// selections or previews.
std::pair<Image, Image> render_with_and_without_ui(SessionPlayer& player, Renderer& r,
                                                   ConstructionSceneBuilder& b, const Camera& cam,
                                                   const DisplayOptions& o) {
  DisplayState d = player.display_state(std::nullopt, o);
  DisplayState bare = d;
  bare.previews.clear();
  for (auto& u : bare.users) {
    u.highlight.reset();
    u.selection.clear();
  }
  return {r.render(b.build(player.construction(), d), cam), r.render(b.build(player.construction(), bare), cam)};
}

std::size_t differing_pixels(const Image& a, const Image& b) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < a.pixels.size(); i += 3)
    n += a.pixels[i] != b.pixels[i] || a.pixels[i + 1] != b.pixels[i + 1] || a.pixels[i + 2] != b.pixels[i + 2];
  return n;
}

TEST(RenderReplay, HighlightAndPreviewAppearExactlyInTheFramesWhereTheLayerShowsThem) {
  auto reader = journal::open_journal_reader(kHelixSession);
  Construction final_c;
  journal::replay(*reader, final_c);
  const BBox box = construction_bounds(final_c);
  DisplayOptions o = display_options_for(box);
  o.labels = false;
  o.pens = o.pips = o.hmds = false;  // only the construction and its UI looks
  const Camera cam = observer_camera(box, Intrinsics::from_vertical_fov(50, 240, 180));
  SessionPlayer player(*reader);
  auto r = make_osmesa_renderer({.msaa_samples = 1});
  ConstructionSceneBuilder b;
  std::size_t highlighted = 0, previewed = 0, plain = 0;
  for (double t = 0; t <= player.overview().end; t += 0.5) {
    player.advance_to(t);
    const auto views = player.user_views();
    const bool has_highlight = !views.empty() && (views[0].highlight || !views[0].selection.empty());
    const DisplayState d = player.display_state(std::nullopt, o);
    const bool has_preview = !d.previews.empty();
    auto [with, without] = render_with_and_without_ui(player, *r, b, cam, o);
    const std::size_t diff = differing_pixels(with, without);
    if (has_highlight || has_preview) {
      EXPECT_GT(diff, 0u) << "t " << t << ": the highlight or preview is not visible";
      highlighted += has_highlight;
      previewed += has_preview;
    } else {
      EXPECT_EQ(diff, 0u) << "t " << t << ": something was drawn with no highlight or preview";
      ++plain;
    }
  }
  EXPECT_GT(highlighted, 3u);
  EXPECT_GT(previewed, 0u);
  EXPECT_GT(plain, 3u);
}

TEST(RenderReplay, EveryRecordedSessionRendersAFrameShowingItsConstruction) {
  std::vector<fs::path> sessions;
  for (const auto& e : fs::recursive_directory_iterator(source("recordings/sessions")))
    if (e.path().extension() == ".sqlite" || (e.path().extension() == ".jsonl" &&
                                              e.path().string().find(".script.") == std::string::npos))
      sessions.push_back(e.path());
  std::sort(sessions.begin(), sessions.end());
  ASSERT_GE(sessions.size(), 7u);  // the elementary session and the six synthetic ones
  auto r = make_osmesa_renderer({.msaa_samples = 1});
  for (const auto& path : sessions) {
    SCOPED_TRACE(path.string());
    auto reader = journal::open_journal_reader(path.string());
    SessionPlayer player(*reader, {.verify = true});
    const auto& res = player.advance_to(player.overview().end);
    ASSERT_FALSE(res.divergence.has_value()) << res.divergence->describe();
    ASSERT_GT(player.construction().size(), 0u);
    const BBox box = construction_bounds(player.construction());
    DisplayOptions o = display_options_for(box);
    o.grid = false;
    ConstructionSceneBuilder b;
    const Camera cam = observer_camera(box, Intrinsics::from_vertical_fov(50, 160, 120));
    const Image frame = r->render(b.build(player.construction(), player.display_state(std::nullopt, o)), cam);
    const Image empty = r->render(Scene{}, cam);
    EXPECT_GT(differing_pixels(frame, empty), 200u);
  }
}

}  // namespace
}  // namespace c3d::sim::render
