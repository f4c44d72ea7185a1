// Benchmarks of the interaction layer (c3d::interaction::InteractionLayer) in
// a 200-object scene (goal: <= 20 us per sample, docs/benchmarks.md
// "Interaction"):
//   * BM_PenSampleScene: the pen moving through the scene, point mode off:
//     every sample syncs the pick index (nothing changed), looks up the
//     tip's grid cell, measures the candidates and updates the highlight;
//   * BM_PenSampleSceneTail: the same path timed sample by sample (median,
//     99th percentile, slowest; wall clock);
//   * BM_PickBruteForce: the same tips measured against every object's proxy
//     (what the grid saves);
//   * BM_PenSamplePip: the pen moving over the PIP with the Diffgeo menu open
//     (widget hit test, help notes; previews fail fast: nothing is selected);
//   * BM_HmdSample: the viewpoint and throttled gaze events;
//   * BM_DragSample[NoHash]: one sample of a drag of a free point with ten
//     dependents: a move command (one undo step) with or without the state
//     hash of the 200-object construction in its record;
//   * BM_AnimationSample[NoHash]: one sample of an animation of a glued
//     point whose Frenet frame follows (a `set` of its t, one undo step);
//   * BM_StateHashScene: the state hash of the 200-object scene;
//   * BM_IndexSyncUnchanged, BM_IndexBuild: the index's per-sample check and
//     building all 200 proxies.
// The scene and the paths are deterministic (closed-form sequences).
//
// Run: build/bin/c3d_bench --benchmark_filter='BM_(PenSample|PickBruteForce|HmdSample|DragSample|StateHashScene|IndexSync|IndexBuild)'
//        --benchmark_min_time=0.5 --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "c3d/core/construction.h"
#include "c3d/core/interaction/interaction_layer.h"
#include "c3d/core/interaction/picking.h"
#include "c3d/core/state_hash.h"

namespace {

using nlohmann::json;
using namespace c3d;
using namespace c3d::interaction;

json vec(double x, double y, double z) { return json::array({x, y, z}); }

std::string id(const char* prefix, int block) {
  std::string s(prefix);
  s += '_';
  s += std::to_string(block);
  return s;
}

/// 200 objects in ten blocks of twenty within about 1.6 x 1.2 x 0.6 m (arm's
/// reach): per block 6 points, 2 lines, a plane, 2 circles, a sphere, an
/// interpolated curve, a B-spline, a midpoint, a point on the curve, its
/// Frenet frame, a cuboid, a cylinder (odd blocks) or a surface of
/// revolution (even blocks), and a distance.
void build_scene(Construction& c) {
  for (int b = 0; b < 10; ++b) {
    const double x = 0.4 * (b % 4), y = 0.4 * ((b / 4) % 3), z = 0.2 * (b % 2);
    auto P = [&](int i) { return id(("p" + std::to_string(i)).c_str(), b); };
    const double off[6][3] = {{0, 0, 0},      {0.3, 0.05, 0}, {0.1, 0.3, 0.1},
                              {0.25, 0.25, 0.3}, {0.05, 0.15, 0.35}, {0.32, 0.33, 0.12}};
    for (int i = 0; i < 6; ++i)
      c.apply({{"op", "point"}, {"id", P(i)}, {"at", vec(x + off[i][0], y + off[i][1], z + off[i][2])}});
    c.apply({{"op", "line"}, {"id", id("l1", b)}, {"through", {P(0), P(1)}}});
    c.apply({{"op", "line"}, {"id", id("l2", b)}, {"through", {P(2), P(3)}}});
    c.apply({{"op", "plane"}, {"id", id("pl", b)}, {"through", {P(0), P(1), P(2)}}});
    c.apply({{"op", "circle"}, {"id", id("c1", b)}, {"through", {P(0), P(1), P(2)}}});
    c.apply({{"op", "circle"}, {"id", id("c2", b)}, {"center", P(3)}, {"point", P(4)}, {"plane_point", P(5)}});
    c.apply({{"op", "sphere"}, {"id", id("sp", b)}, {"center", P(3)}, {"radius", 0.08}});
    c.apply({{"op", "interpolate"}, {"id", id("cv", b)}, {"through", {P(0), P(2), P(4), P(5)}}});
    c.apply({{"op", "bspline"}, {"id", id("bs", b)}, {"control", {P(1), P(3), P(5), P(4)}}});
    c.apply({{"op", "midpoint"}, {"id", id("m", b)}, {"of", {P(0), P(5)}}});
    c.apply({{"op", "point_on"}, {"id", id("on", b)}, {"object", id("cv", b)}, {"t", 0.4}});
    c.apply({{"op", "frenet_frame"}, {"id", id("fr", b)}, {"curve", id("cv", b)}, {"point", id("on", b)}});
    c.apply({{"op", "cuboid"}, {"id", id("bx", b)}, {"corner", P(4)}, {"opposite", P(5)}});
    if (b % 2)
      c.apply({{"op", "cylinder"}, {"id", id("cy", b)}, {"axis", {P(0), P(3)}}, {"radius", 0.03}});
    else
      c.apply({{"op", "revolve"}, {"id", id("rv", b)}, {"profile", id("l2", b)}, {"axis", id("l1", b)}, {"angle", 90}});
    c.apply({{"op", "distance"}, {"id", id("d", b)}, {"of", {P(0), P(1)}}});
  }
  if (c.size() != 200) throw std::logic_error("the benchmark scene must hold 200 objects");
  for (const auto& o : c.objects())
    if (!o.evaluation.defined()) throw std::logic_error(o.definition.id + " is undefined");
}

/// The pen's tip at sample i: a Lissajous path through the scene's box,
/// about 1.5 mm per sample (0.18 m/s at 120 Hz).
Vec3 scene_tip(long i) {
  const double s = 0.004 * double(i);
  return {0.8 + 0.85 * std::sin(1.0 * s), 0.55 + 0.6 * std::sin(1.3 * s + 0.5),
          0.3 + 0.35 * std::sin(1.7 * s + 1.1)};
}

journal::Sample sample(const char* device, double t, const Vec3& p, int64_t buttons = 0,
                       std::array<double, 4> rot = {1, 0, 0, 0}) {
  journal::Sample s;
  s.t = t;
  s.device = device;
  s.pos = p;
  s.rot = rot;
  s.buttons = buttons;
  return s;
}

/// A layer on the scene with user 0's PIP in place far below the scene.
struct Setup {
  Construction c;
  InteractionLayer layer;
  double t = 0;
  explicit Setup(InteractionOptions o = {}) : layer(c, o) {
    build_scene(c);
    layer.feed(sample("pip0", t, Vec3(0, 0, -2)));
    layer.feed(sample("hmd0", t, Vec3(0.8, -1, 1.6)));
    layer.feed(sample("pen0", t, scene_tip(0)));  // builds the index
  }
};

void BM_PenSampleScene(benchmark::State& state) {
  Setup s;
  long i = 0, highlighted = 0, events = 0;
  for (auto _ : state) {
    ++i;
    LayerOutput out = s.layer.feed(sample("pen0", s.t += 1.0 / 120, scene_tip(i)));
    events += static_cast<long>(out.events.size());
    highlighted += s.layer.view(0).highlight ? 1 : 0;
    benchmark::DoNotOptimize(out);
  }
  state.counters["highlighted"] = double(highlighted) / double(i);
  state.counters["events_per_sample"] = double(events) / double(i);
}
BENCHMARK(BM_PenSampleScene)->Unit(benchmark::kMicrosecond);

void BM_PickBruteForce(benchmark::State& state) {
  Construction c;
  build_scene(c);
  PickIndex index;
  index.sync(c);
  std::vector<int> slots;
  for (const auto& o : c.objects()) slots.push_back(o.slot);
  long i = 0;
  for (auto _ : state) {
    const Vec3 q = scene_tip(++i);
    double best = 1e300;
    for (int s : slots)
      if (auto d = index.distance(s, q)) best = std::min(best, *d);
    benchmark::DoNotOptimize(best);
  }
  const auto st = index.stats();
  state.counters["objects"] = double(st.objects);
  state.counters["cells"] = double(st.cells);
  state.counters["large"] = double(st.large);
}
BENCHMARK(BM_PickBruteForce)->Unit(benchmark::kMicrosecond);

void BM_PenSamplePip(benchmark::State& state) {
  Setup s;
  // Open the Diffgeo menu: right arrow twice, then its tab.
  auto press = [&](const std::string& name) {
    for (const Widget& w : s.layer.widgets(0))
      if (w.name == name) {
        const Vec3 p = *s.layer.panel_to_world(0, Vec3(w.rect.center().x(), w.rect.center().y(), 0.005));
        s.layer.feed(sample("pen0", s.t += 1.0 / 120, p, 0));
        s.layer.feed(sample("pen0", s.t += 1.0 / 120, p, 1));
        s.layer.feed(sample("pen0", s.t += 1.0 / 120, p, 0));
        return;
      }
    throw std::logic_error("no widget " + name);
  };
  press("menu_right");
  press("menu_right");
  press("tab:Diffgeo");
  long i = 0, events = 0;
  for (auto _ : state) {
    const double u = 0.004 * double(++i);
    const Vec3 panel(0.16 * std::sin(u), 0.11 * std::sin(1.3 * u + 0.4), 0.01);
    LayerOutput out = s.layer.feed(sample("pen0", s.t += 1.0 / 120, *s.layer.panel_to_world(0, panel)));
    events += static_cast<long>(out.events.size());
    benchmark::DoNotOptimize(out);
  }
  state.counters["events_per_sample"] = double(events) / double(i);
}
BENCHMARK(BM_PenSamplePip)->Unit(benchmark::kMicrosecond);

void BM_HmdSample(benchmark::State& state) {
  Setup s;
  long i = 0;
  for (auto _ : state) {
    const double a = 0.001 * double(++i);
    LayerOutput out = s.layer.feed(sample("hmd0", s.t += 1.0 / 120, Vec3(0.8, -1, 1.6),
                                          0, {std::cos(a), 0, 0, std::sin(a)}));
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_HmdSample)->Unit(benchmark::kMicrosecond);

void drag(benchmark::State& state, bool hashes) {
  InteractionOptions o;
  o.record_hashes = hashes;
  Setup s(o);
  // Press on the free point p0_9 (dependents in block 9: two lines' worth of
  // objects - line, plane, circle, curve, the point on it and its frame,
  // midpoint, cylinder, distance) and keep moving it: one drag.
  const Vec3 start = std::get<PointValue>(*s.c.find("p0_9")->evaluation.value).point;
  s.layer.feed(sample("pen0", s.t += 1.0 / 120, start, 0));
  s.layer.feed(sample("pen0", s.t += 1.0 / 120, start, 1));
  long i = 0, commands = 0;
  for (auto _ : state) {
    const double u = 0.05 * double(++i);
    const Vec3 p = start + Vec3(0.02 + 0.01 * std::sin(u), 0.01 * std::cos(u), 0);
    LayerOutput out = s.layer.feed(sample("pen0", s.t += 1.0 / 120, p, 1));
    commands += static_cast<long>(out.commands.size());
    benchmark::DoNotOptimize(out);
  }
  state.counters["commands_per_sample"] = double(commands) / double(i);
  state.counters["undo_steps"] = double(s.c.undo_position());
}
/// One sample of an animation (Animate on the PIP) of the glued point on_9,
/// whose Frenet frame follows: a `set` of its t (one undo step), with or
/// without the state hash in its record. The samples are the HMD's: the pen
/// rests on the button.
void animation(benchmark::State& state, bool hashes) {
  InteractionOptions o;
  o.record_hashes = hashes;
  Setup s(o);
  const Vec3 at = std::get<PointValue>(*s.c.find("on_9")->evaluation.value).point;
  s.layer.feed(sample("pen0", s.t += 1.0 / 120, at, 0));
  s.layer.feed(sample("pen0", s.t += 1.0 / 120, at, 1));
  s.layer.feed(sample("pen0", s.t += 1.0 / 120, at, 0));  // on_9 selected
  for (const Widget& w : s.layer.widgets(0))
    if (w.name == "sys:animate") {
      const Vec2 m = w.rect.center();
      const Vec3 tip = *s.layer.panel_to_world(0, Vec3(m.x(), m.y(), 0.005));
      s.layer.feed(sample("pen0", s.t += 1.0 / 120, tip, 0));
      s.layer.feed(sample("pen0", s.t += 1.0 / 120, tip, 1));
      s.layer.feed(sample("pen0", s.t += 1.0 / 120, tip, 0));
    }
  if (!s.layer.view(0).animating) state.SkipWithError("the animation did not start");
  long i = 0, commands = 0;
  for (auto _ : state) {
    ++i;
    LayerOutput out = s.layer.feed(sample("hmd0", s.t += 1.0 / 120, Vec3(0.8, -1, 1.6)));
    commands += static_cast<long>(out.commands.size());
    benchmark::DoNotOptimize(out);
  }
  state.counters["commands_per_sample"] = double(commands) / double(i);
  state.counters["undo_steps"] = double(s.c.undo_position());
}
void BM_AnimationSample(benchmark::State& state) { animation(state, true); }
void BM_AnimationSampleNoHash(benchmark::State& state) { animation(state, false); }
BENCHMARK(BM_AnimationSample)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_AnimationSampleNoHash)->Unit(benchmark::kMicrosecond);

/// Per-sample times of the scene path, one by one: the median, the 99th
/// percentile and the slowest of 20,000 samples (per iteration).
void BM_PenSampleSceneTail(benchmark::State& state) {
  Setup s;
  long i = 0;
  std::vector<double> us;
  for (auto _ : state) {
    us.clear();
    for (int k = 0; k < 20000; ++k) {
      const journal::Sample smp = sample("pen0", s.t += 1.0 / 120, scene_tip(++i));
      const auto t0 = std::chrono::steady_clock::now();
      LayerOutput out = s.layer.feed(smp);
      const auto t1 = std::chrono::steady_clock::now();
      benchmark::DoNotOptimize(out);
      us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    }
  }
  std::sort(us.begin(), us.end());
  state.counters["p50_us"] = us[us.size() / 2];
  state.counters["p99_us"] = us[us.size() * 99 / 100];
  state.counters["max_us"] = us.back();
}
BENCHMARK(BM_PenSampleSceneTail)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_DragSample(benchmark::State& state) { drag(state, true); }
void BM_DragSampleNoHash(benchmark::State& state) { drag(state, false); }
BENCHMARK(BM_DragSample)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DragSampleNoHash)->Unit(benchmark::kMicrosecond);

/// The state hash of the scene alone (what a drag sample with hashes adds).
void BM_StateHashScene(benchmark::State& state) {
  Construction c;
  build_scene(c);
  for (auto _ : state) benchmark::DoNotOptimize(state_hash(c));
  state.counters["bytes"] = double(canonical_serialization(c).size());
}
BENCHMARK(BM_StateHashScene)->Unit(benchmark::kMicrosecond);

void BM_IndexSyncUnchanged(benchmark::State& state) {
  Construction c;
  build_scene(c);
  PickIndex index;
  index.sync(c);
  for (auto _ : state) benchmark::DoNotOptimize(index.sync(c));
}
BENCHMARK(BM_IndexSyncUnchanged)->Unit(benchmark::kMicrosecond);

void BM_IndexBuild(benchmark::State& state) {
  Construction c;
  build_scene(c);
  for (auto _ : state) {
    PickIndex index;
    benchmark::DoNotOptimize(index.sync(c));
  }
}
BENCHMARK(BM_IndexBuild)->Unit(benchmark::kMillisecond);

}  // namespace
