// The animation's speed from the PIP: Slower and Faster halve and double it
// (a run covers its range in 4 / 2^k s, k from -3 to 3), also of the run going
// on, which keeps its place and direction; the values stay a closed form of
// the sample times and the speeds, reversing at the ends at every speed, and
// the samples replay to the same commands to the bit.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "animation_closed_form.h"
#include "c3d/core/interaction/animation.h"
#include "interaction_test_support.h"

namespace {

using namespace c3d;
using namespace c3d::itest;

const double kTwoPi = 2 * std::numbers::pi;

/// P on the circle near [0.0999,0.001,0].
Construction& with_circle(Construction& c) { return with_circle_and_point(c, "[0.0999,0.001,0]"); }


std::vector<journal::CommandRecord> run_sets(const LayerOutput& o, const std::string& token) {
  std::vector<journal::CommandRecord> out;
  for (const auto& r : o.commands)
    if (r.command.value("drag", std::string()) == token) out.push_back(r);
  return out;
}

int reversals(const std::vector<journal::CommandRecord>& sets) {
  int n = 0;
  for (std::size_t i = 2; i < sets.size(); ++i) {
    const double a = sets[i - 2].command["t"], b = sets[i - 1].command["t"], v = sets[i].command["t"];
    n += (b - a) * (v - b) < 0;
  }
  return n;
}

TEST(AnimationSpeed, RebasedRunKeepsValueAndDirection) {
  const auto r = interaction::make_animation_run(1, 3, 0.5, interaction::AnimationMode::Bounce, 10, 2);
  // At t = 13 the run has gone 1.5: to 3 (after 1) and back to 2.5.
  ASSERT_DOUBLE_EQ(r.value_at(13), 2.5);
  const auto faster = r.rebased(13, 2.0);
  EXPECT_EQ(faster.value_at(13), r.value_at(13));  // to the bit
  EXPECT_DOUBLE_EQ(faster.value_at(13.25), 2.0);   // still running back, 4 times as fast
  EXPECT_DOUBLE_EQ(faster.value_at(13.75), 1.0);   // the lower end
  EXPECT_DOUBLE_EQ(faster.value_at(14), 1.5);      // reversed there
  EXPECT_DOUBLE_EQ(faster.speed, 2.0);
  const auto once = interaction::make_animation_run(1, 3, 0.5, interaction::AnimationMode::Once, 0, 0);
  const auto slower = once.rebased(2, 0.25);  // at 2 after 2 s
  EXPECT_EQ(slower.value_at(2), 2.0);
  EXPECT_DOUBLE_EQ(slower.value_at(4), 2.5);
  EXPECT_FALSE(slower.finished_at(5.99));
  EXPECT_TRUE(slower.finished_at(6));
  EXPECT_DOUBLE_EQ(slower.value_at(9), 3.0);
  EXPECT_THROW(once.rebased(1, 0), Error);
  EXPECT_THROW(once.rebased(1, std::nan("")), Error);
}

/// P runs back and forth at the speed of k Faster (k > 0) or -k Slower presses, for `seconds`.
struct TimedRun {
  Construction c;
  InteractionLayer layer;
  Rig rig;
  double t0 = 0, speed = 0, s0 = 0;
  std::vector<journal::CommandRecord> sets;
  TimedRun(int k, double seconds) : layer(with_circle(c)), rig(layer) {
    rig.start();
    for (int i = 0; i < std::abs(k); ++i) rig.press(k > 0 ? "sys:faster" : "sys:slower");
    rig.select("P");
    rig.press("sys:animate");
    const auto start = events_of(rig.last, "animation");
    if (start.size() != 1) throw std::runtime_error("no start: " + last_status(rig.last));
    t0 = start[0].t;
    speed = start[0].data["speed"];
    rig.rest();
    for (double waited = 0; waited < seconds; waited += Rig::kDt) rig.pen(rig.away(), false);
    sets = run_sets(rig.log, "anim0:1");
    if (!sets.empty()) s0 = sets.front().command["t"];
  }
};

TEST(AnimationSpeed, PositionsFollowTheClosedFormAtTwoSpeedsAndReverseAtTheEnds) {
  // Twice as fast: the range in 2 s, reversals at 2 pi (t0 + 2 s), 0 (+4 s), 2 pi (+6 s) in 7 s.
  TimedRun fast(1, 7);
  EXPECT_NEAR(fast.speed, kTwoPi / 2, 1e-12);
  EXPECT_EQ(fast.layer.view(0).animation_seconds, 2.0);
  // Half as fast: the range in 8 s, one reversal (at 2 pi, t0 + 8 s) in 11 s.
  TimedRun slow(-1, 11);
  EXPECT_NEAR(slow.speed, kTwoPi / 8, 1e-12);
  EXPECT_EQ(slow.layer.view(0).animation_seconds, 8.0);
  for (TimedRun* r : {&fast, &slow}) {
    ASSERT_GT(r->sets.size(), 800u);
    double highest = -1, lowest = 10;
    for (const auto& s : r->sets) {
      const double v = s.command["t"];
      EXPECT_NEAR(v, anim_test::folded(0, kTwoPi, r->s0, r->speed, s.t - r->t0), 1e-12) << "at t = " << s.t;
      highest = std::max(highest, v);
      lowest = std::min(lowest, v);
    }
    // The ends are reached to within one sample's run.
    EXPECT_NEAR(highest, kTwoPi, r->speed / 120 + 1e-12);
    if (r == &fast) EXPECT_NEAR(lowest, 0, r->speed / 120 + 1e-12);
    EXPECT_NEAR(r->s0, std::atan2(0.001, 0.0999), 1e-9);
  }
  EXPECT_EQ(reversals(fast.sets), 3);
  EXPECT_EQ(reversals(slow.sets), 1);
  // The same time after the start, the fast run is 4 times as far (before any end).
  auto at = [](const TimedRun& r, double dt) {
    for (const auto& s : r.sets)
      if (s.t - r.t0 >= dt) return s.command["t"].get<double>();
    return -1.0;
  };
  EXPECT_NEAR((at(fast, 1.0) - fast.s0) / (at(slow, 1.0) - slow.s0), 4.0, 0.05);
}

TEST(AnimationSpeed, FasterDuringARunKeepsItsPlaceAndDirectionAndReplaysBitExact) {
  Construction c;
  InteractionLayer layer(with_circle(c));
  Rig rig(layer);
  rig.start();
  rig.select("P");
  rig.press("sys:animate");
  const double t0 = events_of(rig.last, "animation")[0].t, v0 = kTwoPi / 4;
  const double s0 = run_sets(rig.last, "anim0:1").at(0).command["t"];
  rig.rest();
  for (int i = 0; i < 540; ++i) rig.pen(rig.away(), false);  // 4.5 s: past 2 pi (at 4 s), running back
  rig.press("sys:faster");
  const auto change = events_of(rig.last, "animation");
  ASSERT_EQ(change.size(), 1u) << last_status(rig.last);
  EXPECT_EQ(change[0].data["phase"], "speed");
  EXPECT_EQ(change[0].data["token"], "anim0:1");
  EXPECT_NEAR(change[0].data["speed"].get<double>(), 2 * v0, 1e-12);
  EXPECT_EQ(change[0].data["seconds"].get<double>(), 2.0);
  const double t1 = change[0].t;
  rig.rest();
  for (int i = 0; i < 600; ++i) rig.pen(rig.away(), false);
  const auto sets = run_sets(rig.log, "anim0:1");
  const double at_change = anim_test::folded(0, kTwoPi, s0, v0, t1 - t0);
  for (const auto& s : sets) {
    const double want = s.t <= t1 ? anim_test::folded(0, kTwoPi, s0, v0, s.t - t0)
                                  // on at twice the speed from where it was, going back: unfolded 2 L - value
                                  : anim_test::folded(0, kTwoPi, 0, 2 * v0, s.t - t1 + (2 * kTwoPi - at_change) / (2 * v0));
    EXPECT_NEAR(s.command["t"].get<double>(), want, 1e-9) << "at t = " << s.t;
  }
  EXPECT_LT(sets.front().t, t1);
  EXPECT_GT(sets.back().t, t1 + 4);
  EXPECT_EQ(reversals(sets), 3);  // at 2 pi before the change, then 0 and 2 pi at the new speed
  // The whole run, speed change included, is one undo step, and the samples give the same commands to the bit.
  Construction c2;
  InteractionLayer layer2(with_circle(c2));
  LayerOutput again;
  for (const auto& s : rig.samples) again.append(layer2.feed(s));
  EXPECT_EQ(dump(again), dump(rig.log));
  EXPECT_EQ(state_hash(c2), state_hash(c));
}

TEST(AnimationSpeed, TheSpeedStopsAtItsLimitsWithAReason) {
  Construction c;
  InteractionLayer layer(with_circle(c));
  Rig rig(layer);
  rig.start();
  for (int i = 0; i < 3; ++i) rig.press("sys:faster");
  EXPECT_EQ(layer.view(0).animation_seconds, 0.5);
  rig.press("sys:faster");
  EXPECT_EQ(layer.view(0).animation_seconds, 0.5);
  EXPECT_NE(last_status(rig.last).find("fastest"), std::string::npos) << last_status(rig.last);
  EXPECT_TRUE(events_of(rig.last, "animation").empty());
  for (int i = 0; i < 6; ++i) rig.press("sys:slower");
  EXPECT_EQ(layer.view(0).animation_seconds, 32.0);
  rig.press("sys:slower");
  EXPECT_NE(last_status(rig.last).find("slowest"), std::string::npos) << last_status(rig.last);
  EXPECT_TRUE(rig.log.commands.empty());  // the speed is no command
}

}  // namespace
