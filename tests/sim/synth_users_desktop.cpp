// Several users (each with pen, PIP and HMD, objects in their colours) and
// the desktop mode (keys driving a virtual pen) synthesized, replayed through
// the layer, compared with the script.
#include <set>

#include "synth_support.h"

namespace {

using namespace c3d;
using namespace c3d::synth_test;

const char* const kScript = R"(
{"op":"point","id":"A","at":[0,0,0]}
{"op":"point","id":"B","at":[0.3,0.05,0.1]}
{"op":"point","id":"C","at":[0.25,0.3,0]}
{"op":"circle","id":"k","through":["A","B","C"]}
{"op":"line","id":"l","through":["A","C"]}
{"op":"move","id":"B","to":[0.32,0.08,0.12]}
{"op":"undo"}
)";

TEST(SynthUsers, CommandsAreSharedRoundRobinAndReplayExactly) {
  const Script s = script_of(kScript);
  SynthOptions o;
  o.users = 2;
  MemoryJournal j;
  const SynthResult r = synthesize(s, o, j);
  EXPECT_TRUE(r.exact);
  std::set<std::string> devices;
  for (const auto& rec : j.records)
    if (const auto* x = std::get_if<journal::Sample>(&rec)) devices.insert(x->device);
  EXPECT_EQ(devices, (std::set<std::string>{"hmd0", "hmd1", "pen0", "pen1", "pip0", "pip1"}));
  const auto commands = commands_of(j.records);
  // Creating commands alternate users by script line: A 0, B 1, C 0, k 1, l 0.
  std::vector<int64_t> creators;
  for (const auto& c : commands)
    if (c.command.contains("user")) creators.push_back(c.command["user"].get<int64_t>());
  EXPECT_EQ(creators, (std::vector<int64_t>{0, 1, 0, 1, 0}));
  const LayerReplay replay = replay_samples(j.records);
  ASSERT_EQ(command_text(replay.commands), command_text(commands));
  const auto expected = evaluate(s);
  const auto difference = compare_constructions(*expected, *replay.construction, r.ids);
  EXPECT_FALSE(difference) << *difference;
  EXPECT_EQ(replay.construction->find(r.ids.at("k"))->definition.attributes.user, 1);
}

TEST(SynthUsers, TheUserFieldChoosesWhoPerforms) {
  const Script s = script_of(R"(
{"op":"point","id":"A","at":[0,0,0],"user":1}
{"op":"point","id":"B","at":[0.2,0,0]}
{"op":"line","id":"l","through":["A","B"],"user":1}
)");
  SynthOptions o;
  o.users = 2;
  MemoryJournal j;
  const SynthResult r = synthesize(s, o, j);
  const auto commands = commands_of(j.records);
  ASSERT_EQ(commands.size(), 3u);
  EXPECT_EQ(commands[0].user, 1);
  EXPECT_EQ(commands[1].user, 1);  // B: second line, round-robin gives user 1
  EXPECT_EQ(commands[2].user, 1);
  EXPECT_EQ(commands[2].command["op"], "line");
}

TEST(SynthDesktop, KeysDriveTheVirtualPenAndReplayGivesTheCommands) {
  const Script s = script_of(kScript);
  SynthOptions o;
  o.desktop = true;
  MemoryJournal j;
  const SynthResult r = synthesize(s, o, j);
  EXPECT_FALSE(r.exact);
  EXPECT_EQ(j.header.fields["mode"], "desktop");
  std::size_t keys = 0;
  for (const auto& rec : j.records)
    if (const auto* e = std::get_if<journal::EventRecord>(&rec); e && e->key == "key") ++keys;
  EXPECT_GT(keys, 100u);
  const LayerReplay replay = replay_samples(j.records);
  ASSERT_EQ(command_text(replay.commands), command_text(commands_of(j.records)));
  // Points sit on the virtual pen's 1 cm grid: within half a diagonal of a cell.
  const auto expected = evaluate(s);
  const auto difference = compare_constructions(*expected, *replay.construction, r.ids,
                                                {.absolute = 0.009, .relative = 0.05});
  EXPECT_FALSE(difference) << *difference;
  // ... and not exactly where the script has them.
  EXPECT_TRUE(compare_constructions(*expected, *replay.construction, r.ids));
}

TEST(SynthDesktop, KeyReplayThroughFeedKeyGivesTheSamples) {
  const Script s = script_of(kScript);
  SynthOptions o;
  o.desktop = true;
  MemoryJournal j;
  synthesize(s, o, j);
  // Feeding the recorded keys to a fresh layer reproduces the recorded samples.
  Construction c;
  interaction::InteractionLayer layer(c);
  std::vector<journal::Sample> from_keys, recorded;
  for (const auto& rec : j.records) {
    if (const auto* e = std::get_if<journal::EventRecord>(&rec); e && e->key == "key") {
      interaction::KeyEvent k{e->t, e->data["user"].get<int64_t>(), e->data["key"].get<std::string>(),
                              e->data["down"].get<bool>()};
      for (auto& x : layer.feed_key(k).samples) from_keys.push_back(x);
    } else if (const auto* x = std::get_if<journal::Sample>(&rec)) {
      recorded.push_back(*x);
    }
  }
  ASSERT_EQ(from_keys.size(), recorded.size());
  for (std::size_t i = 0; i < recorded.size(); ++i) {
    EXPECT_EQ(from_keys[i].device, recorded[i].device);
    EXPECT_EQ(from_keys[i].pos, recorded[i].pos);
    EXPECT_EQ(from_keys[i].buttons, recorded[i].buttons);
  }
}

}  // namespace
