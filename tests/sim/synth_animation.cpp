// A script's animation (a `set` with a drag token to the end of a range) is
// performed with Run once: the closed loop gives the script's construction,
// the session's samples replay to its commands, one undo takes the run back.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "animation_closed_form.h"
#include "synth_support.h"

namespace {

using namespace c3d;
using namespace c3d::synth_test;

/// A circle of radius 0.1 about O in the xy plane and P glued to it.
const std::string kCircle = R"(
{"op":"point","id":"O","at":[0,0,0]}
{"op":"point","id":"X","at":[0.1,0,0]}
{"op":"point","id":"Y","at":[0,0.1,0]}
{"op":"circle","id":"k","center":"O","point":"X","plane_point":"Y"}
{"op":"point_on","id":"P","object":"k","near":[0.0707,0.0707,0]}
)";

TEST(SynthAnimation, RunOnceOfAGluedPointAndOfTheAngleSliderReplayExactly) {
  const Script script = script_of(kCircle + R"(
{"op":"set","id":"P","t":6.283185307179586,"drag":"run1"}
{"op":"point","id":"B","at":[0,0,0.3]}
{"op":"line","id":"ax","through":["O","B"]}
{"op":"helix","id":"h","axis":"ax","point":"X","parameter":0.02,"angle":360}
{"op":"set","id":"h","angle":1440,"drag":"run2"}
{"op":"undo"}
)");
  MemoryJournal journal;
  const SynthResult r = synthesize(script, {}, journal);
  EXPECT_TRUE(r.exact) << (r.notes.empty() ? "" : r.notes.front());
  const auto commands = commands_of(journal.records);
  std::size_t runs = 0;
  for (const auto& c : commands) runs += c.command.value("drag", std::string()).starts_with("anim");
  EXPECT_GT(runs, 2 * 400u);  // two runs of 4 s at 120 Hz
  ASSERT_NO_FATAL_FAILURE(expect_samples_replay_to_the_script(script, journal.records, r));
}

TEST(SynthAnimation, AnEndThePipCannotRunToIsRefused) {
  const Script script = script_of(kCircle + R"(
{"op":"set","id":"P","t":3,"drag":"run1"}
)");
  MemoryJournal journal;
  try {
    synthesize(script, {}, journal);
    FAIL() << "a run to t = 3 was performed";
  } catch (const ScriptError& e) {
    EXPECT_NE(std::string(e.what()).find("once to the end of its range"), std::string::npos) << e.what();
  }
}

}  // namespace

namespace {

using namespace c3d;
using namespace c3d::synth_test;

std::vector<journal::EventRecord> animation_events(const std::vector<journal::Record>& records) {
  std::vector<journal::EventRecord> out;
  for (const auto& r : records)
    if (const auto* e = std::get_if<journal::EventRecord>(&r); e && e->key == "animation") out.push_back(*e);
  return out;
}


TEST(SynthAnimation, BackAndForthAtTwiceTheSpeedStopsOnItsWayBackAndReplays) {
  const Script script = script_of(kCircle + R"(
{"op":"set","id":"P","t":1.0,"drag":"run1 bounce x2"}
{"op":"point","id":"B","at":[0,0,0.3]}
)");
  MemoryJournal journal;
  const SynthResult r = synthesize(script, {}, journal);
  ASSERT_EQ(r.notes.size(), 1u);
  EXPECT_NE(r.notes[0].find("the back-and-forth run stopped at t = "), std::string::npos) << r.notes[0];
  const auto events = animation_events(journal.records);
  // Faster (a speed event without a run), the start, the stop by Animate.
  ASSERT_EQ(events.size(), 3u);
  EXPECT_EQ(events[0].data["phase"], "speed");
  EXPECT_EQ(events[0].data["seconds"], 2.0);
  EXPECT_EQ(events[1].data["phase"], "start");
  EXPECT_EQ(events[1].data["mode"], "bounce");
  const double two_pi = 2 * std::numbers::pi, speed = events[1].data["speed"];
  EXPECT_NEAR(speed, two_pi / 2, 1e-12);
  EXPECT_EQ(events[2].data["phase"], "stop");
  EXPECT_EQ(events[2].data["reason"], "stopped");
  const double t0 = events[1].t;
  std::vector<journal::CommandRecord> sets;
  for (const auto& c : commands_of(journal.records))
    if (c.command.value("drag", std::string()) == events[1].data["token"]) sets.push_back(c);
  ASSERT_GT(sets.size(), 200u);
  const double s0 = sets.front().command["t"];
  EXPECT_NEAR(s0, std::numbers::pi / 4, 1e-3);
  int reversals = 0;
  for (std::size_t i = 0; i < sets.size(); ++i) {
    EXPECT_NEAR(sets[i].command["t"].get<double>(), anim_test::folded(0, two_pi, s0, speed, sets[i].t - t0), 1e-12);
    if (i > 1) {
      const double a = sets[i - 2].command["t"], b = sets[i - 1].command["t"], v = sets[i].command["t"];
      reversals += (b - a) * (v - b) < 0;
    }
  }
  EXPECT_EQ(reversals, 1);  // at 2 pi
  // Stopped within one sample's run past the script's value, on the way back.
  const double last = sets.back().command["t"];
  EXPECT_LE(last, 1.0);
  EXPECT_GT(last, 1.0 - 2 * speed / 120);
  EXPECT_GT(sets.back().t - t0, (two_pi - s0 + two_pi - 1.0) / speed - 2.0 / 120);
  // The closed loop: the samples give the same commands, the session's construction is the reference's.
  const LayerReplay replay = replay_samples(journal.records);
  EXPECT_EQ(command_text(replay.commands), command_text(commands_of(journal.records)));
  const auto p = replay.construction->find(r.ids.at("P"));
  const Vec3 at = std::get<PointValue>(*p->evaluation.value).point;
  EXPECT_LT((at - 0.1 * Vec3(std::cos(last), std::sin(last), 0)).norm(), 1e-15);
}

TEST(SynthAnimation, OnceAtHalfTheSpeedTakesEightSecondsToItsEnd) {
  const Script script = script_of(kCircle + R"(
{"op":"set","id":"P","t":6.283185307179586,"drag":"run1 once x0.5"}
)");
  MemoryJournal journal;
  const SynthResult r = synthesize(script, {}, journal);
  EXPECT_TRUE(r.exact) << (r.notes.empty() ? "" : r.notes.front());
  const auto events = animation_events(journal.records);
  ASSERT_EQ(events.size(), 3u);
  EXPECT_EQ(events[0].data["seconds"], 8.0);
  EXPECT_EQ(events[1].data["mode"], "once");
  const double speed = events[1].data["speed"];
  EXPECT_NEAR(speed, 2 * std::numbers::pi / 8, 1e-12);
  EXPECT_EQ(events[2].data["reason"], "end");
  EXPECT_GE(events[2].t - events[1].t, 8.0);
  EXPECT_LT(events[2].t - events[1].t, 8.0 + 1.5 / 120);
  std::vector<journal::CommandRecord> sets;
  for (const auto& c : commands_of(journal.records))
    if (c.command.value("drag", std::string()) == events[1].data["token"]) sets.push_back(c);
  for (const auto& s : sets)
    EXPECT_NEAR(s.command["t"].get<double>(), std::min(speed * (s.t - events[1].t), 2 * std::numbers::pi), 1e-12);
  EXPECT_EQ(sets.back().command["t"].get<double>(), 2 * std::numbers::pi);
  const LayerReplay replay = replay_samples(journal.records);
  EXPECT_EQ(command_text(replay.commands), command_text(commands_of(journal.records)));
  const auto difference = compare_constructions(*evaluate(script), *replay.construction, r.ids);
  EXPECT_FALSE(difference) << *difference;
}

TEST(SynthAnimation, ABadSpeedOrABounceToTheEndIsRefused) {
  for (const char* line : {R"({"op":"set","id":"P","t":6.283185307179586,"drag":"run1 x3"})",
                           R"({"op":"set","id":"P","t":6.283185307179586,"drag":"run1 x16"})",
                           R"({"op":"set","id":"P","t":6.283185307179586,"drag":"run1 bounce"})"}) {
    MemoryJournal journal;
    try {
      synthesize(script_of(kCircle + line + "\n"), {}, journal);
      ADD_FAILURE() << line << " was performed";
    } catch (const ScriptError& e) {
      const std::string what = e.what();
      EXPECT_TRUE(what.find("powers of two") != std::string::npos || what.find("on its way back") != std::string::npos)
          << what;
    }
  }
}

}  // namespace
