// Animation from the PIP: a glued point or a slider field runs along its
// range, one `set` per sample time, its values the closed form of the sample
// times; back and forth reverses at the ends, once stops at the end; the whole
// run is one undo step; the samples replay to the same commands and hashes.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "c3d/core/interaction/animation.h"
#include "c3d/core/journal/activity.h"
#include "interaction_test_support.h"

namespace {

using namespace c3d;
using namespace c3d::itest;

constexpr double kR = 0.1;

/// P on the circle near [0.0707,0.0707,0].
Construction& with_circle(Construction& c) { return with_circle_and_point(c, "[0.0707,0.0707,0]"); }

/// The circle scene with P selected and Animate pressed by user 0.
struct AnimatedCircle {
  Construction c;
  InteractionLayer layer;
  Rig rig;
  AnimatedCircle() : layer(with_circle(c)), rig(layer) {
    rig.start();
    rig.select("P");
    rig.press("sys:animate");
  }
};

Vec3 position(const Construction& c, const std::string& id) {
  return std::get<PointValue>(*c.find(id)->evaluation.value).point;
}

/// The sets the run issued, in order.
std::vector<journal::CommandRecord> run_sets(const LayerOutput& o, const std::string& token) {
  std::vector<journal::CommandRecord> out;
  for (const auto& r : o.commands)
    if (r.command.value("drag", std::string()) == token) out.push_back(r);
  return out;
}

/// Back and forth in closed form, written independently of AnimationRun:
/// the distance travelled folded into [a, b] by reflection.
double bounce(double a, double b, double start, double speed, double dt) {
  const double L = b - a;
  double d = start - a + speed * dt;
  d -= 2 * L * std::floor(d / (2 * L));
  return d <= L ? a + d : b - (d - L);
}

TEST(Animation, ClosedFormsOfBothModes) {
  const auto r = make_animation_run(1, 3, 0.5, AnimationMode::Bounce, 10, 2.5);
  EXPECT_DOUBLE_EQ(r.value_at(10), 2.5);
  EXPECT_DOUBLE_EQ(r.value_at(11), 3.0);   // reached the end after 1 s
  EXPECT_DOUBLE_EQ(r.value_at(12), 2.5);   // and comes back
  EXPECT_DOUBLE_EQ(r.value_at(15), 1.0);   // the other end after 5 s
  EXPECT_DOUBLE_EQ(r.value_at(16), 1.5);   // reversed again
  EXPECT_DOUBLE_EQ(r.value_at(19), 3.0);   // period 2 (b - a) / speed = 8 s
  EXPECT_FALSE(r.finished_at(1e6));
  const auto once = make_animation_run(1, 3, 0.5, AnimationMode::Once, 10, 2.5);
  EXPECT_DOUBLE_EQ(once.value_at(10), 1.0);  // once starts at the range's start
  EXPECT_DOUBLE_EQ(once.value_at(12), 2.0);
  EXPECT_FALSE(once.finished_at(13.99));
  EXPECT_TRUE(once.finished_at(14));
  EXPECT_DOUBLE_EQ(once.value_at(20), 3.0);
  EXPECT_DOUBLE_EQ(make_animation_run(1, 3, 1, AnimationMode::Bounce, 0, 7).start_value, 3.0);  // clamped
  EXPECT_THROW(make_animation_run(3, 1, 1, AnimationMode::Bounce, 0, 2), Error);
  EXPECT_THROW(make_animation_run(1, 3, 0, AnimationMode::Bounce, 0, 2), Error);
  EXPECT_THROW(make_animation_run(1, 3, std::nan(""), AnimationMode::Once, 0, 2), Error);
  EXPECT_EQ(parse_animation_mode("once"), AnimationMode::Once);
  EXPECT_EQ(parse_animation_mode("bounce"), AnimationMode::Bounce);
  EXPECT_FALSE(parse_animation_mode("loop"));
}

TEST(Animation, SetsWithOneDragTokenAreOneUndoStepInTheLanguage) {
  Construction c;
  with_circle(c);
  const std::size_t before = c.undo_position();
  const Vec3 p0 = position(c, "P");
  for (double t : {0.5, 1.0, 1.5}) c.apply(json{{"op", "set"}, {"id", "P"}, {"t", t}, {"drag", "run"}});
  EXPECT_EQ(c.undo_position(), before + 1);
  EXPECT_LT((position(c, "P") - kR * Vec3(std::cos(1.5), std::sin(1.5), 0)).norm(), 1e-15);
  c.apply(json{{"op", "set"}, {"id", "P"}, {"t", 2.0}, {"drag", "other"}});  // another run
  EXPECT_EQ(c.undo_position(), before + 2);
  c.apply(json{{"op", "undo"}});
  c.apply(json{{"op", "undo"}});
  EXPECT_EQ(position(c, "P"), p0);
  EXPECT_THROW(c.apply(json{{"op", "set"}, {"id", "P"}, {"t", 1.0}, {"drag", ""}}), CommandError);
  EXPECT_THROW(c.apply(json{{"op", "set"}, {"id", "P"}, {"drag", "run"}}), CommandError);  // nothing to set
}

TEST(Animation, GluedPointFollowsSpeedAndSampleTimesAndReversesAtTheEnds) {
  AnimatedCircle a;
  Construction& c = a.c;
  InteractionLayer& layer = a.layer;
  Rig& rig = a.rig;
  const auto starts = events_of(rig.last, "animation");
  ASSERT_EQ(starts.size(), 1u) << last_status(rig.last);
  const auto& start = starts[0].data;
  EXPECT_EQ(start["phase"], "start");
  EXPECT_EQ(start["id"], "P");
  EXPECT_EQ(start["field"], "t");
  EXPECT_EQ(start["mode"], "bounce");
  EXPECT_EQ(start["token"], "anim0:1");
  const double two_pi = 2 * std::numbers::pi;
  EXPECT_NEAR(start["from"].get<double>(), 0, 1e-15);
  EXPECT_NEAR(start["to"].get<double>(), two_pi, 1e-12);
  const double speed = start["speed"];
  EXPECT_NEAR(speed, two_pi / 4, 1e-12);  // the whole range in 4 s
  EXPECT_EQ(layer.view(0).animating, "P");
  const double t0 = starts[0].t;
  const double s0 = std::atan2(0.0707, 0.0707);  // where P stood
  // 10 s of samples: a run up to 2 pi, back to 0 and up again.
  rig.rest();
  for (int i = 0; i < 1200; ++i) rig.pen(rig.away(), false);
  const auto sets = run_sets(rig.log, "anim0:1");
  ASSERT_GT(sets.size(), 1100u);
  double highest = -1, lowest = 10;
  int reversals = 0;
  for (std::size_t i = 0; i < sets.size(); ++i) {
    const auto& r = sets[i];
    ASSERT_EQ(r.command["op"], "set");
    ASSERT_EQ(r.command["id"], "P");
    const double v = r.command["t"];
    EXPECT_NEAR(v, bounce(0, two_pi, s0, speed, r.t - t0), 1e-12) << "at t = " << r.t;
    if (i > 0) {
      EXPECT_GT(r.t, sets[i - 1].t);  // one set per sample time
    }
    if (i > 1) {
      const double a = sets[i - 2].command["t"], b = sets[i - 1].command["t"];
      if ((b - a) * (v - b) < 0) ++reversals;
    }
    highest = std::max(highest, v);
    lowest = std::min(lowest, v);
  }
  EXPECT_EQ(reversals, 2);  // at 2 pi (t0 + 3.5 s) and at 0 (t0 + 7.5 s)
  EXPECT_NEAR(highest, two_pi, speed / 120 + 1e-12);
  EXPECT_NEAR(lowest, 0, speed / 120 + 1e-12);
  // The point stands where the circle's closed form puts it at the last value.
  const double last = sets.back().command["t"];
  EXPECT_LT((position(c, "P") - kR * Vec3(std::cos(last), std::sin(last), 0)).norm(), 1e-15);
}

TEST(Animation, AWholeRunIsOneUndoStep) {
  Construction fresh;
  with_circle(fresh);
  const std::string before = state_hash(fresh);
  const Vec3 p_before = position(fresh, "P");
  const std::size_t undo_before = fresh.undo_position();
  AnimatedCircle a;
  Construction& c = a.c;
  InteractionLayer& layer = a.layer;
  Rig& rig = a.rig;
  for (int i = 0; i < 200; ++i) rig.pen(rig.away(), false);
  EXPECT_EQ(c.undo_position(), undo_before + 1);
  EXPECT_GT((position(c, "P") - p_before).norm(), 1e-3);
  // Undo stops the run first, then takes all of it back.
  rig.press("sys:undo");
  const auto stops = events_of(rig.last, "animation");
  ASSERT_EQ(stops.size(), 1u);
  EXPECT_EQ(stops[0].data["phase"], "stop");
  EXPECT_EQ(stops[0].data["reason"], "another command");
  EXPECT_FALSE(layer.view(0).animating);
  EXPECT_EQ(state_hash(c), before);
  EXPECT_EQ(position(c, "P"), p_before);
  EXPECT_EQ(c.undo_position(), undo_before);
  // No set after the stop, and redo brings the whole run back.
  const std::size_t n = rig.log.commands.size();
  for (int i = 0; i < 20; ++i) rig.pen(rig.away(), false);
  EXPECT_EQ(rig.log.commands.size(), n);
  const double last = run_sets(rig.log, "anim0:1").back().command["t"];
  rig.press("sys:redo");
  EXPECT_LT((position(c, "P") - kR * Vec3(std::cos(last), std::sin(last), 0)).norm(), 1e-15);
}

TEST(Animation, SamplesAndCommandsReplayBitExact) {
  AnimatedCircle a;
  Construction& c = a.c;
  InteractionLayer& layer = a.layer;
  Rig& rig = a.rig;
  for (int i = 0; i < 300; ++i) rig.pen(rig.away(), false);
  rig.press("sys:animate");  // stop
  ASSERT_FALSE(layer.view(0).animating);
  ASSERT_GT(run_sets(rig.log, "anim0:1").size(), 290u);
  // The samples through a fresh layer: the same commands, events and hashes.
  Construction c2;
  InteractionLayer layer2(with_circle(c2));
  LayerOutput again;
  for (const auto& s : rig.samples) again.append(layer2.feed(s));
  EXPECT_EQ(dump(again), dump(rig.log));
  // The commands alone (what `c3d replay` applies): the recorded hash after each.
  Construction c3;
  with_circle(c3);
  for (const auto& r : rig.log.commands) {
    c3.apply(json(r.command));
    ASSERT_TRUE(r.hash);
    ASSERT_EQ(state_hash(c3), *r.hash) << r.command.dump();
  }
  EXPECT_EQ(state_hash(c3), state_hash(c));
}

TEST(Animation, SliderRunsOnceThroughItsRangeAndStops) {
  Construction c;
  exec(c, R"({"op":"point","id":"A","at":[0,0,0]})");
  exec(c, R"({"op":"point","id":"B","at":[0,0,0.2]})");
  exec(c, R"({"op":"line","id":"ax","through":["A","B"]})");
  exec(c, R"({"op":"point","id":"Q","at":[0.1,0,0]})");
  exec(c, R"({"op":"helix","id":"H","axis":"ax","point":"Q","parameter":0.02,"angle":360})");
  InteractionLayer layer(c);
  Rig rig(layer);
  rig.start();
  rig.open(Menu::Transform);  // the angle slider is the last one used
  const auto angle = [&](double f) { return *rig.widget_tip("slider:angle", f); };
  rig.move_to(angle(0.5));
  rig.pen(angle(0.5), true);
  rig.pen(angle(0.5), false);
  rig.select("H");
  const std::size_t undo_before = c.undo_position();
  rig.press("sys:animate_once");
  const auto start = events_of(rig.last, "animation");
  ASSERT_EQ(start.size(), 1u) << last_status(rig.last);
  EXPECT_EQ(start[0].data["field"], "angle");
  EXPECT_EQ(start[0].data["mode"], "once");
  const double t0 = start[0].t, speed = start[0].data["speed"];
  EXPECT_DOUBLE_EQ(speed, (1440.0 - 15.0) / 4);
  for (int i = 0; i < 600; ++i) rig.pen(rig.away(), false);
  const auto sets = run_sets(rig.log, "anim0:1");
  ASSERT_GT(sets.size(), 470u);
  EXPECT_DOUBLE_EQ(sets.front().command["angle"].get<double>(), 15.0);
  for (const auto& r : sets)
    EXPECT_NEAR(r.command["angle"].get<double>(), std::min(15.0 + speed * (r.t - t0), 1440.0), 1e-9);
  EXPECT_DOUBLE_EQ(sets.back().command["angle"].get<double>(), 1440.0);
  EXPECT_GE(sets.back().t - t0, 4.0);
  EXPECT_LT(sets.back().t - t0, 4.0 + 1.5 / 120);  // stopped at the first sample past the end
  const auto events = events_of(rig.log, "animation");
  EXPECT_EQ(events.back().data["phase"], "stop");
  EXPECT_EQ(events.back().data["reason"], "end");
  EXPECT_FALSE(layer.view(0).animating);
  EXPECT_EQ(c.undo_position(), undo_before + 1);
  EXPECT_NEAR(std::get<double>(c.find("H")->definition.fields[c.find("H")->definition.op->field_index("angle")]),
              1440.0, 0);
}

TEST(Animation, ProcessMetricsCountARunAsOneEditAndOneAnimation) {
  AnimatedCircle a;
  Rig& rig = a.rig;
  for (int i = 0; i < 100; ++i) rig.pen(rig.away(), false);
  rig.press("sys:animate");
  rig.press("sys:animate");  // a second run
  for (int i = 0; i < 10; ++i) rig.pen(rig.away(), false);
  rig.press("sys:animate");
  journal::ActivityCounter counter;
  for (const auto& r : rig.log.commands) counter.add_command(r);
  for (const auto& e : rig.log.events) counter.add_event(e);
  const auto users = counter.users();
  ASSERT_EQ(users.size(), 1u);
  EXPECT_GT(users[0].commands, 110u);
  EXPECT_EQ(users[0].edits, 2u);
  EXPECT_EQ(users[0].animations, 2u);
  EXPECT_EQ(journal::activity_to_json(users[0], false)["animations"], 2);
}

TEST(Animation, WhatCannotRunSaysWhy) {
  Construction c;
  exec(c, R"({"op":"point","id":"A","at":[0,0,0]})");
  exec(c, R"({"op":"point","id":"B","at":[0.2,0,0]})");
  exec(c, R"({"op":"line","id":"l","through":["A","B"]})");
  exec(c, R"({"op":"point_on","id":"L","object":"l","near":[0.1,0,0]})");
  exec(c, R"({"op":"sphere","id":"s","center":"A","radius":0.1})");
  exec(c, R"({"op":"point_on","id":"S","object":"s","near":[0,0,0.1]})");
  InteractionLayer layer(c);
  Rig rig(layer);
  rig.start();
  rig.press("sys:animate");
  EXPECT_NE(last_status(rig.last).find("Animate: select a point glued to a curve"), std::string::npos);
  rig.select("L");
  rig.press("sys:animate");
  EXPECT_NE(last_status(rig.last).find("unbounded"), std::string::npos) << last_status(rig.last);
  rig.select("L");
  rig.select("S");
  rig.press("sys:animate");
  EXPECT_NE(last_status(rig.last).find("two parameters"), std::string::npos) << last_status(rig.last);
  EXPECT_TRUE(rig.log.commands.empty());
  EXPECT_TRUE(events_of(rig.log, "animation").empty());
}

}  // namespace
