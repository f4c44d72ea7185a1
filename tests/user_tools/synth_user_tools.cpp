// c3d-sim synth performs user tools with pen and PIP: a script that saves a
// tool by its inputs and outputs and applies it is performed through the
// Tools menu, and replaying the samples gives the recorded commands and the
// script's construction exactly.
#include <gtest/gtest.h>

#include "../sim/synth_support.h"

namespace c3d::synth_test {
namespace {

const char* kScript = R"(
{"op": "point", "id": "A", "at": [0, 0, 0]}
{"op": "point", "id": "B", "at": [0.2, 0, 0.05]}
{"op": "midpoint", "id": "M", "of": ["A", "B"]}
{"op": "line", "id": "l", "through": ["A", "B"]}
{"op": "plane_normal_to_line", "id": "s", "line": "l", "point": "M"}
{"op": "define_tool", "name": "bisector", "inputs": ["A", "B"], "outputs": ["s"]}
{"op": "point", "id": "C", "at": [0, 0.2, 0.1]}
{"op": "point", "id": "D", "at": [0.15, 0.25, 0.2]}
{"op": "bisector", "id": "t", "A": "C", "B": "D"}
{"op": "move", "id": "D", "to": [0.1, 0.3, 0.25]}
)";

TEST(UserToolsSynth, AToolSavedAndAppliedWithPenAndPipReplaysToTheScriptsConstruction) {
  const Script script = script_of(kScript);
  MemoryJournal journal;
  SynthResult r;
  try {
    r = synthesize(script, {}, journal);
  } catch (const ScriptError& e) {
    FAIL() << "line " << e.line() << ": " << e.what();
  }
  EXPECT_TRUE(r.exact);
  EXPECT_TRUE(r.notes.empty()) << r.notes.front();
  const auto commands = commands_of(journal.records);
  bool defined = false, applied = false;
  for (const auto& c : commands) {
    defined |= c.command["op"] == "define_tool" && c.command["name"] == "tool1";
    applied |= c.command["op"] == "tool1";
  }
  EXPECT_TRUE(defined);
  EXPECT_TRUE(applied);
  const LayerReplay replay = replay_samples(journal.records);
  ASSERT_EQ(command_text(replay.commands), command_text(commands));
  EXPECT_EQ(state_hash(*replay.construction), r.final_hash);
  const auto expected = evaluate(script);
  const auto difference = compare_constructions(*expected, *replay.construction, r.ids);
  EXPECT_FALSE(difference) << *difference;
}

TEST(UserToolsSynth, AToolGivenByItsStepsIsRefused) {
  const Script script = script_of(R"(
{"op": "point", "id": "A", "at": [0, 0, 0]}
{"op": "define_tool", "name": "half", "inputs": [{"id": "P", "kind": "point"}, {"id": "Q", "kind": "point"}], "steps": [{"op": "midpoint", "id": "m", "of": ["P", "Q"]}], "outputs": ["m"]}
)");
  MemoryJournal journal;
  try {
    synthesize(script, {}, journal);
    ADD_FAILURE() << "performed";
  } catch (const ScriptError& e) {
    EXPECT_EQ(e.line(), 3u);
    EXPECT_NE(std::string(e.what()).find("cannot be made with pen and PIP"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace c3d::synth_test
