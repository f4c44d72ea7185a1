// A script's animation (a `set` with a drag token to the end of a range) is
// performed with Run once: the closed loop gives the script's construction,
// the session's samples replay to its commands, one undo takes the run back.
#include <gtest/gtest.h>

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
