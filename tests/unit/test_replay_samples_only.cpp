// Sessions whose commands come from their samples: a session of tracker
// samples only replays (the interaction layer derives the commands) to the
// construction of the full recording it was cut from, in process and through
// `c3d replay`; `c3d replay --verify` of a full recording replays its samples
// and names the first record whose command they do not give.
#include <gtest/gtest.h>

#include <filesystem>
#include <variant>

#include "c3d/core/interaction/sample_replay.h"
#include "c3d/core/journal/journal_open.h"
#include "c3d/core/journal/replay.h"
#include "c3d/core/journal/session_jsonl.h"
#include "c3d/core/scene_writer.h"
#include "c3d/core/state_hash.h"
#include "test_helpers.h"

namespace c3d {
namespace {

using test::ProcessResult;
using test::TempDir;
using test::run_c3d;
using test::shell_quote;

const std::filesystem::path kSynth = std::filesystem::path(C3D_SOURCE_DIR) / "recordings" / "sessions" / "synth";

struct Loaded {
  journal::SessionHeader header;
  std::vector<journal::Record> records;
};

Loaded load(const std::filesystem::path& path) {
  auto reader = journal::open_journal_reader(path.string());
  Loaded l;
  l.header = reader->header();
  reader->for_each(0, [&](std::size_t, const journal::Record& r) {
    l.records.push_back(r);
    return true;
  });
  return l;
}

std::string to_jsonl(const journal::SessionHeader& header, const std::vector<journal::Record>& records) {
  std::string out = journal::session_header_line(header) + "\n";
  for (const auto& r : records) out += journal::session_record_line(r) + "\n";
  return out;
}

std::vector<journal::Record> samples_of(const std::vector<journal::Record>& records) {
  std::vector<journal::Record> out;
  for (const auto& r : records)
    if (std::holds_alternative<journal::Sample>(r)) out.push_back(r);
  return out;
}

std::vector<std::filesystem::path> synth_sessions() {
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::directory_iterator(kSynth))
    if (e.path().extension() == ".sqlite") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(SamplesOnlySession, ReplaysToTheConstructionOfItsRecording) {
  const auto sessions = synth_sessions();
  ASSERT_GE(sessions.size(), 5u);
  TempDir dir;
  for (const auto& path : sessions) {
    const Loaded full = load(path);
    auto reader = journal::open_journal_reader(path.string());
    Construction recorded;
    ASSERT_FALSE(journal::replay(*reader, recorded).divergence) << path;

    const std::string cut = dir.write(path.stem().string() + ".samples.jsonl", to_jsonl(full.header, samples_of(full.records)));
    auto samples_only = journal::open_journal_reader(cut);
    Construction derived;
    interaction::SampleReplayOptions options;
    options.interaction = interaction::recorded_interaction_options(samples_only->header());
    const auto result = interaction::replay_samples(*samples_only, derived, options);
    EXPECT_FALSE(result.divergence);
    EXPECT_TRUE(result.warnings.empty()) << path;
    EXPECT_GT(result.derived, 0u) << path;
    EXPECT_EQ(state_hash(derived), state_hash(recorded)) << path;

    const ProcessResult r = run_c3d("replay " + shell_quote(cut), dir);
    EXPECT_EQ(r.exit_code, 0) << path << ": " << r.err;
    EXPECT_EQ(r.out, construction_to_text(recorded)) << path;
    EXPECT_NE(r.err.find("tracker samples only"), std::string::npos) << r.err;
    const ProcessResult h = run_c3d("replay --hash " + shell_quote(cut), dir);
    EXPECT_EQ(h.out, state_hash(recorded) + "\n") << path;
  }
}

TEST(SamplesOnlySession, UntilStopsAtTheDerivedCommand) {
  const auto path = synth_sessions().front();
  const Loaded full = load(path);
  TempDir dir;
  const std::string cut = dir.write("cut.jsonl", to_jsonl(full.header, samples_of(full.records)));
  // The recording to its third command is what the samples give to seq 3.
  auto reader = journal::open_journal_reader(path.string());
  Construction to_three;
  journal::ReplayOptions stop;
  stop.until_seq = 3;
  journal::replay(*reader, to_three, stop);
  const ProcessResult r = run_c3d("replay --until-seq 3 " + shell_quote(cut), dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, construction_to_text(to_three));
  const ProcessResult beyond = run_c3d("replay --until-seq 100000 " + shell_quote(cut), dir);
  EXPECT_EQ(beyond.exit_code, 1);
  EXPECT_NE(beyond.err.find("no command with seq 100000"), std::string::npos) << beyond.err;
}

TEST(SamplesOnlySession, VerifyOfAFullRecordingComparesTheDerivedCommands) {
  TempDir dir;
  for (const auto& path : synth_sessions()) {
    const ProcessResult ok = run_c3d("replay --verify " + shell_quote(path.string()), dir);
    EXPECT_EQ(ok.exit_code, 0) << path << ": " << ok.err;
    EXPECT_EQ(ok.err, "") << path;
  }
}

TEST(SamplesOnlySession, VerifyNamesTheFirstRecordTheSamplesDoNotGive) {
  // Dropping the pen sample that gave a command leaves every recorded hash
  // true (the commands are untouched) but the samples no longer give it
  // there. (A later command than the first: the first one reproduced is what
  // tells a recording from typed commands beside free samples.)
  const auto path = synth_sessions().front();
  Loaded full = load(path);
  std::size_t dropped = 0;
  for (std::size_t i = 0; i + 1 < full.records.size(); ++i) {
    const auto* s = std::get_if<journal::Sample>(&full.records[i]);
    const auto* c = std::get_if<journal::CommandRecord>(&full.records[i + 1]);
    if (s && s->device.starts_with("pen") && c && c->seq >= 3) {
      dropped = i;
      break;
    }
  }
  ASSERT_GT(dropped, 0u);
  const auto command = std::get<journal::CommandRecord>(full.records[dropped + 1]);
  full.records.erase(full.records.begin() + static_cast<std::ptrdiff_t>(dropped));
  TempDir dir;
  const std::string edited = dir.write("edited.jsonl", to_jsonl(full.header, full.records));
  const ProcessResult plain = run_c3d("replay " + shell_quote(edited), dir);
  EXPECT_EQ(plain.exit_code, 0) << plain.err;
  const ProcessResult r = run_c3d("replay --verify " + shell_quote(edited), dir);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const std::string where = "the samples do not reproduce record " + std::to_string(dropped) + " (seq " +
                            std::to_string(command.seq) + ",";
  EXPECT_NE(r.err.find(where), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
}

TEST(SamplesOnlySession, ABadInteractionOptionInTheHeaderIsNamed) {
  journal::SessionHeader header;
  header.fields["interaction"] = {{"pick_radius", "wide"}};
  try {
    interaction::recorded_interaction_options(header);
    FAIL() << "a text pick radius was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'pick_radius'"), std::string::npos) << e.what();
  }
  header.fields["interaction"] = {{"pick_radius", 0.05}, {"first_seq", 7}};
  const auto o = interaction::recorded_interaction_options(header);
  EXPECT_EQ(o.pick_radius, 0.05);
  EXPECT_EQ(o.first_seq, 7);
  EXPECT_EQ(o.drag_threshold, interaction::InteractionOptions().drag_threshold);
}

}  // namespace
}  // namespace c3d
