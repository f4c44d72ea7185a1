// An animated session rendered: the bundled animation_circle session (a
// point glued to a circle run back and forth by Animate, then once round)
// replayed by the session player; the point stands at the closed form of the
// run at each set's sample time, the frames differ along the run exactly
// where the moving point (and the midpoint that follows it) is predicted,
// and a second replay gives the same frames to the byte.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "animation_closed_form.h"
#include "c3d/core/journal/journal_open.h"
#include "c3d/core/journal/replay.h"
#include "c3d/sim/render/construction_scene.h"
#include "c3d/sim/render/renderer.h"
#include "c3d/sim/render/session_player.h"
#include "c3d/sim/render/view_presets.h"

namespace c3d::sim::render {
namespace {

const std::string kSession = std::string(C3D_SOURCE_DIR) + "/recordings/sessions/synth/animation_circle.sqlite";
constexpr double kRadius = 0.2;
const Vec3 kA(0.1, 0.1, 0.1);


struct TimedRun {
  double t0 = 0, speed = 0, stop = 0;
  std::string token;
  std::vector<journal::CommandRecord> sets;
};

/// The session's first (back-and-forth) run, from its journal.
TimedRun first_run(const journal::JournalReader& reader) {
  TimedRun r;
  reader.for_each(0, [&](std::size_t, const journal::Record& rec) {
    if (const auto* e = std::get_if<journal::EventRecord>(&rec); e && e->key == "animation") {
      if (e->data["phase"] == "start" && r.token.empty()) {
        r.t0 = e->t;
        r.speed = e->data["speed"];
        r.token = e->data["token"];
      } else if (e->data["phase"] == "stop" && e->data["token"] == r.token) {
        r.stop = e->t;
      }
    }
    // A run's first set comes before its start event: keep every set, pick the run's after.
    if (const auto* c = std::get_if<journal::CommandRecord>(&rec); c && c->command.contains("drag"))
      r.sets.push_back(*c);
    return true;
  });
  std::erase_if(r.sets, [&](const journal::CommandRecord& c) { return c.command.value("drag", std::string()) != r.token; });
  return r;
}

struct Frame {
  Image image;
  Vec3 p, m;  // predicted: the glued point and the midpoint
};

/// Frames at `times` from a fresh player, with the predicted places of P and M.
std::vector<Frame> frames_at(const std::vector<double>& times, const TimedRun& run, const Camera& cam,
                             const DisplayOptions& o) {
  auto reader = journal::open_journal_reader(kSession);
  SessionPlayer player(*reader);
  auto r = make_osmesa_renderer({.msaa_samples = 1});
  ConstructionSceneBuilder b;
  const double s0 = run.sets.front().command["t"];
  std::vector<Frame> out;
  for (double t : times) {
    player.advance_to(t);
    // The last set at or before t: its value is the run's closed form at its sample time.
    const journal::CommandRecord* last = nullptr;
    for (const auto& s : run.sets)
      if (s.t <= t) last = &s;
    EXPECT_TRUE(last);
    const double v = last->command["t"];
    EXPECT_NEAR(v, anim_test::folded(0, 2 * std::numbers::pi, s0, run.speed, last->t - run.t0), 1e-12) << "t " << t;
    Frame f;
    f.p = kRadius * Vec3(std::cos(v), std::sin(v), 0);
    f.m = (kA + f.p) / 2;
    // The player's point is there.
    const auto ids = player.construction().objects();
    for (const auto& obj : ids)
      if (obj.definition.op->name == "point_on")
        EXPECT_LT((std::get<PointValue>(*obj.evaluation.value).point - f.p).norm(), 1e-15) << "t " << t;
    f.image = r->render(b.build(player.construction(), player.display_state(std::nullopt, o)), cam);
    out.push_back(std::move(f));
  }
  return out;
}

TEST(RenderAnimation, TheMovingPointIsWhereTheRunPutsItAndTheFramesReplayByteExact) {
  auto reader = journal::open_journal_reader(kSession);
  const TimedRun run = first_run(*reader);
  ASSERT_FALSE(run.token.empty());
  ASSERT_GT(run.sets.size(), 300u);
  EXPECT_NEAR(run.speed, std::numbers::pi, 1e-12);  // the whole circle in 2 s
  ASSERT_GT(run.stop, run.t0 + 3);
  Construction final_c;
  journal::replay(*reader, final_c);
  DisplayOptions o = display_options_for(construction_bounds(final_c));
  o.labels = false;
  o.pens = o.pips = o.hmds = false;
  o.grid = false;
  const Camera cam = observer_camera(construction_bounds(final_c), Intrinsics::from_vertical_fov(50, 320, 240));
  // Going out (0.4 s, 1.1 s: t = 0.65 pi, 1.35 pi) and back after the turn at 2 pi (2.0 s, 3.0 s: 1.75 pi, 0.75 pi).
  std::vector<double> times;
  for (double dt : {0.4, 1.1, 2.0, 3.0}) times.push_back(run.t0 + dt);
  const auto frames = frames_at(times, run, cam, o);
  const auto again = frames_at(times, run, cam, o);
  for (std::size_t i = 0; i < frames.size(); ++i)
    EXPECT_EQ(frames[i].image.pixels, again[i].image.pixels) << "frame " << i << " differs on replay";
  auto pixel = [&](const Vec3& w) {
    Vec2 q;
    EXPECT_TRUE(cam.project(w, q));
    return q;
  };
  for (std::size_t i = 0; i < frames.size(); ++i)
    for (std::size_t j = i + 1; j < frames.size(); ++j) {
      const Frame &a = frames[i], &b = frames[j];
      const Vec2 places[4] = {pixel(a.p), pixel(a.m), pixel(b.p), pixel(b.m)};
      std::size_t changed = 0, near_places = 0, near_pa = 0, near_pb = 0;
      for (int y = 0; y < a.image.height; ++y)
        for (int x = 0; x < a.image.width; ++x) {
          const uint8_t *p = a.image.at(x, y), *q = b.image.at(x, y);
          if (std::abs(p[0] - q[0]) + std::abs(p[1] - q[1]) + std::abs(p[2] - q[2]) <= 30) continue;
          ++changed;
          const Vec2 px(x, y);
          double best = 1e9;
          for (const Vec2& c : places) best = std::min(best, (c - px).norm());
          near_places += best < 12;
          near_pa += (places[0] - px).norm() < 6;
          near_pb += (places[2] - px).norm() < 6;
        }
      EXPECT_GT(changed, 20u) << "frames " << i << " and " << j << " do not differ";
      EXPECT_EQ(near_places, changed) << "frames " << i << ", " << j << ": a change away from the moving points";
      EXPECT_GT(near_pa, 5u) << "frames " << i << ", " << j;
      EXPECT_GT(near_pb, 5u) << "frames " << i << ", " << j;
    }
}

}  // namespace
}  // namespace c3d::sim::render
