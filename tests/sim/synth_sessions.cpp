// The bundled synthetic sessions (recordings/sessions/synth/): each replays
// with `c3d replay --verify`, its samples through the interaction layer give
// its commands and the script's construction, and regenerating it from its
// script (scripts/make_synth_sessions.sh: c3d-sim synth's defaults) gives the
// same bytes.
#include <filesystem>

#include "c3d/core/journal/sqlite_journal.h"
#include "synth_support.h"

namespace {

using namespace c3d;
using namespace c3d::synth_test;
namespace fs = std::filesystem;

const fs::path kDir = fs::path(C3D_SOURCE_DIR) / "recordings" / "sessions" / "synth";

std::vector<std::string> session_names() {
  std::vector<std::string> out;
  if (fs::exists(kDir))
    for (const auto& e : fs::directory_iterator(kDir)) {
      const std::string f = e.path().filename().string();
      const std::string suffix = ".script.jsonl";
      if (f.size() > suffix.size() && f.ends_with(suffix))
        out.push_back(f.substr(0, f.size() - suffix.size()));
    }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(SynthSessions, SixAreBundled) {
  const auto names = session_names();
  EXPECT_GE(names.size(), 6u);
  for (const auto& n : names) EXPECT_TRUE(fs::exists(kDir / (n + ".sqlite"))) << n;
}

class SynthSession : public ::testing::TestWithParam<std::string> {};

TEST_P(SynthSession, ReplaysWithVerify) {
  const std::string session = (kDir / (GetParam() + ".sqlite")).string();
  std::string out;
  EXPECT_EQ(run(std::string(C3D_BINARY) + " replay --verify " + session, &out), 0) << out;
}

TEST_P(SynthSession, SamplesGiveItsCommandsAndTheScriptsConstruction) {
  const Script script = read_script_file((kDir / (GetParam() + ".script.jsonl")).string());
  journal::SqliteJournalReader reader((kDir / (GetParam() + ".sqlite")).string());
  std::vector<journal::Record> records;
  reader.for_each(0, [&](std::size_t, const journal::Record& r) {
    records.push_back(r);
    return true;
  });
  const LayerReplay replay = replay_samples(records);
  ASSERT_EQ(command_text(replay.commands), command_text(commands_of(records)));
  // Every drag moved a point: the construction followed it.
  bool dragged = false;
  for (const auto& c : replay.commands) dragged |= c.command.contains("drag");
  EXPECT_TRUE(dragged);
  MemoryJournal fresh;
  const SynthResult r = synthesize(script, {}, fresh);
  const auto expected = evaluate(script);
  const auto difference = compare_constructions(*expected, *replay.construction, r.ids);
  EXPECT_FALSE(difference) << *difference;
}

TEST_P(SynthSession, RegeneratingGivesIdenticalBytes) {
  const Script script = read_script_file((kDir / (GetParam() + ".script.jsonl")).string());
  const std::string path = temp_path(GetParam() + ".sqlite");
  synthesize_to_file(script, {}, path);
  EXPECT_TRUE(read_bytes(path) == read_bytes((kDir / (GetParam() + ".sqlite")).string()))
      << "regenerate with scripts/make_synth_sessions.sh";
  fs::remove(path);
}

TEST_P(SynthSession, DesktopAndNoisyPerformancesBuildTheSameObjects) {
  // Off the script's exact positions (the keyboard's 1 cm grid, tracker
  // noise) the same objects are built: same ops, kinds, defined or not, and
  // intersections on the script's part.
  const Script script = read_script_file((kDir / (GetParam() + ".script.jsonl")).string());
  const auto expected = evaluate(script);
  SynthOptions desk;
  desk.desktop = true;
  SynthOptions noisy;
  noisy.noise = {.position = 0.0005, .rotation = 0.2, .latency = 0.015, .drop = 0.01};
  // Desktop mode gives samples only at key presses, so no animation can run
  // there (the synthesizer refuses one): an animated script is performed with noise only.
  bool animates = false;
  for (const auto& c : script.commands) animates = animates || (c.command.value("op", "") == "set" && c.command.contains("drag"));
  for (const SynthOptions& o : {desk, noisy}) {
    if (o.desktop && animates) continue;
    MemoryJournal j;
    SynthResult r;
    ASSERT_NO_THROW(r = synthesize(script, o, j)) << (o.desktop ? "desktop" : "noise");
    const LayerReplay replay = replay_samples(j.records);
    ASSERT_EQ(command_text(replay.commands), command_text(commands_of(j.records)));
    const auto structure = compare_constructions(*expected, *replay.construction, r.ids,
                                                 {.absolute = 1e300, .relative = 0});
    EXPECT_FALSE(structure) << *structure;
    // Free points within the grid's half-diagonal (desktop) or a few sigma (noise).
    const double bound = o.desktop ? 0.009 : 0.003;
    for (const ObjectView& v : expected->objects())
      if (v.definition.op->name == "point") {
        const auto& a = std::get<PointValue>(*v.evaluation.value).point;
        const auto w = replay.construction->find(r.ids.at(v.definition.id));
        ASSERT_TRUE(w && w->evaluation.defined());
        EXPECT_LT((std::get<PointValue>(*w->evaluation.value).point - a).norm(), bound)
            << v.definition.id;
      }
  }
}

INSTANTIATE_TEST_SUITE_P(Bundled, SynthSession, ::testing::ValuesIn(session_names()),
                         [](const auto& info) { return info.param; });

}  // namespace
