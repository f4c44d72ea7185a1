// Checkpoints written while recording and importing (docs/
// journal.md "Checkpoints"): the recorder and `c3d journal import` of a
// session without checkpoints write one after every Nth command, the same
// bytes a live capture gives, covered by the digest chain; a seek then
// re-applies only the commands after the checkpoint, however long the
// history before it, and reaches the hashes of a full replay.
#include <gtest/gtest.h>

#include <sstream>

#include "c3d/core/construction_snapshot.h"
#include "c3d/core/journal/checkpoint_maker.h"
#include "c3d/core/journal/journal_copy.h"
#include "c3d/core/journal/journal_recorder.h"
#include "c3d/core/journal/journal_verify.h"
#include "c3d/core/journal/replay.h"
#include "c3d/core/journal/session_jsonl.h"
#include "c3d/core/journal/sqlite_journal.h"
#include "journal_test_support.h"
#include "replay_test_support.h"

namespace c3d {
namespace {

using namespace c3d::journal;
using test::MemoryJournal;
using test::SessionRecorder;

constexpr int kEvery = 16;

/// A session of about 190 commands (scene, moves, drags, undo bursts past
/// checkpoints, redos) with samples and events, and the checkpoints a live
/// capture every kEvery commands gives.
struct RecordedSession {
  MemoryJournal journal;
  RecordedSession() {
    SessionRecorder rec(journal);
    test::record_session(rec, 160, 77, kEvery);
  }
};
const RecordedSession& session() {
  static const RecordedSession s;
  return s;
}

/// The session's records through the Recorder into a new SQLite journal.
RecorderStats record(const MemoryJournal& j, const std::string& path, std::size_t every) {
  RecorderOptions o;
  o.samples_when_full = FullPolicy::Block;
  o.checkpoint_every = every;
  Recorder rec(std::make_unique<SqliteJournalWriter>(path), j.session_header, o);
  for (const auto& r : j.records) rec.record(r);
  rec.close();
  return rec.stats();
}

std::string export_text(const JournalReader& r, bool checkpoints = true) {
  std::ostringstream out;
  JsonlWriteOptions w;
  w.checkpoints = checkpoints;
  write_session_jsonl(r, out, w);
  return out.str();
}

TEST(JournalCheckpointWriting, RecorderWritesTheLiveCapturesEveryNthCommand) {
  const auto& s = session();
  journal_test::TempDir dir;
  const RecorderStats stats = record(s.journal, dir.file("j.sqlite"), kEvery);
  EXPECT_TRUE(stats.checkpoint_error.empty()) << stats.checkpoint_error;
  SqliteJournalReader r(dir.file("j.sqlite"));
  std::vector<int64_t> expected;
  for (const auto& cp : s.journal.checkpoints) expected.push_back(cp.seq);
  ASSERT_GE(expected.size(), 10u);
  EXPECT_EQ(r.checkpoint_seqs(), expected);
  EXPECT_EQ(stats.checkpoints, expected.size());
  // Byte for byte what capturing the live construction gave.
  for (const auto& cp : s.journal.checkpoints) {
    const auto got = r.checkpoint_at_or_before(cp.seq);
    ASSERT_TRUE(got && got->seq == cp.seq);
    EXPECT_EQ(got->state, cp.state) << "seq " << cp.seq;
    EXPECT_EQ(got->hash, cp.hash) << "seq " << cp.seq;
  }
  // Part of the chain: verified, and an edit of one is named.
  const VerifyReport v = verify_journal(r);
  EXPECT_TRUE(v.intact && v.closed) << v.message;
}

TEST(JournalCheckpointWriting, ShadowRunsBesideTheLiveConstructionWithTheSameBytes) {
  // The live case: the caller's thread applies each command to its own
  // construction (cylinders, their intersection curve, a helix: the
  // geometry kernel busy on both threads at once) and records it; the
  // recorder's checkpoints are what capturing the live construction gives.
  const auto& s = session();
  journal_test::TempDir dir;
  RecorderOptions o;
  o.samples_when_full = FullPolicy::Block;
  o.checkpoint_every = 4;
  std::vector<Checkpoint> live;
  {
    Recorder rec(std::make_unique<SqliteJournalWriter>(dir.file("j.sqlite")), s.journal.session_header, o);
    Construction c;
    for (const auto& r : s.journal.records) {
      if (const auto* cmd = std::get_if<CommandRecord>(&r)) {
        c.apply(nlohmann::json(cmd->command));
        rec.record_command(*cmd);
        if (cmd->seq % 4 == 0) live.push_back({cmd->seq, ConstructionSnapshot::capture(c), state_hash(c)});
      } else {
        rec.record(r);
      }
    }
    rec.close();
    EXPECT_TRUE(rec.stats().checkpoint_error.empty()) << rec.stats().checkpoint_error;
  }
  SqliteJournalReader r(dir.file("j.sqlite"));
  ASSERT_EQ(r.checkpoint_seqs().size(), live.size());
  for (const auto& cp : live) {
    const auto got = r.checkpoint_at_or_before(cp.seq);
    ASSERT_TRUE(got && got->seq == cp.seq);
    EXPECT_EQ(got->state, cp.state) << "seq " << cp.seq;
    EXPECT_EQ(got->hash, cp.hash) << "seq " << cp.seq;
  }
}

TEST(JournalCheckpointWriting, RecordingTwiceGivesTheSameCheckpointBytes) {
  const auto& s = session();
  journal_test::TempDir dir;
  record(s.journal, dir.file("a.sqlite"), kEvery);
  record(s.journal, dir.file("b.sqlite"), kEvery);
  EXPECT_EQ(export_text(SqliteJournalReader(dir.file("a.sqlite"))),
            export_text(SqliteJournalReader(dir.file("b.sqlite"))));
}

TEST(JournalCheckpointWriting, ImportOfASessionWithoutCheckpointsWritesTheRecordersOnes) {
  const auto& s = session();
  journal_test::TempDir dir;
  record(s.journal, dir.file("rec.sqlite"), kEvery);
  const std::string bare = export_text(SqliteJournalReader(dir.file("rec.sqlite")), false);
  journal_test::write_file(dir.file("bare.jsonl"), bare);
  CopyStats stats;
  {
    JsonlSessionReader in(dir.file("bare.jsonl"));
    EXPECT_TRUE(in.checkpoint_seqs().empty());
    SqliteJournalWriter out(dir.file("imported.sqlite"));
    CopyOptions o;
    o.checkpoint_every = kEvery;
    stats = copy_journal(in, out, o);
  }
  EXPECT_TRUE(stats.checkpoint_error.empty()) << stats.checkpoint_error;
  EXPECT_EQ(stats.made_checkpoints, s.journal.checkpoints.size());
  SqliteJournalReader imported(dir.file("imported.sqlite"));
  EXPECT_EQ(export_text(imported), export_text(SqliteJournalReader(dir.file("rec.sqlite"))));
  EXPECT_TRUE(verify_journal(imported).intact);
  // A source with checkpoints keeps exactly its own (no more are made).
  {
    MemoryJournal few;
    few.session_header = s.journal.session_header;
    few.records = s.journal.records;
    few.checkpoints = {s.journal.checkpoints[1]};
    SqliteJournalWriter out(dir.file("few.sqlite"));
    const CopyStats kept = copy_journal(few, out);
    EXPECT_EQ(kept.checkpoints, 1u);
    EXPECT_EQ(kept.made_checkpoints, 0u);
  }
}

TEST(JournalCheckpointWriting, DefaultIntervalIs64) {
  EXPECT_EQ(kDefaultCheckpointInterval, 64u);
  EXPECT_EQ(RecorderOptions{}.checkpoint_every, 64u);
  EXPECT_EQ(CopyOptions{}.checkpoint_every, 64u);
}

TEST(JournalCheckpointWriting, RecorderRefusesAHandMadeCheckpointAtItsOwnSeqs) {
  journal_test::TempDir dir;
  RecorderOptions o;
  o.checkpoint_every = 2;
  Recorder rec(std::make_unique<SqliteJournalWriter>(dir.file("j.sqlite")), {}, o);
  for (int i = 1; i <= 3; ++i) {
    CommandRecord c;
    c.t = i;
    c.command = {{"op", "point"}, {"id", "P" + std::to_string(i)}, {"at", {i, 0, 0}}};
    rec.record_command(c);
  }
  EXPECT_THROW(rec.record_checkpoint({2, "state", std::string(64, 'a')}), JournalError);
  rec.close();
  EXPECT_EQ(rec.stats().checkpoints, 1u);
  SqliteJournalReader r(dir.file("j.sqlite"));
  EXPECT_EQ(r.checkpoint_seqs(), std::vector<int64_t>{2});
  // The checkpoint restores the state after command 2.
  Construction c;
  ConstructionSnapshot::restore(c, r.checkpoint_at_or_before(2)->state);
  EXPECT_TRUE(c.find("P2").has_value());
  EXPECT_FALSE(c.find("P3").has_value());
}

TEST(JournalCheckpointWriting, ACommandTheShadowRejectsStopsCheckpointsNotTheRecording) {
  journal_test::TempDir dir;
  RecorderOptions o;
  o.checkpoint_every = 1;
  Recorder rec(std::make_unique<SqliteJournalWriter>(dir.file("j.sqlite")), {}, o);
  CommandRecord ok{1, 0, 0, {{"op", "point"}, {"id", "A"}, {"at", {0, 0, 0}}}, std::nullopt};
  CommandRecord bad{2, 0, 0, {{"op", "move"}, {"id", "nothing"}, {"to", {0, 0, 0}}}, std::nullopt};
  CommandRecord later{3, 0, 0, {{"op", "point"}, {"id", "B"}, {"at", {1, 0, 0}}}, std::nullopt};
  rec.record_command(ok);
  rec.record_command(bad);
  rec.record_command(later);
  rec.close();
  EXPECT_EQ(rec.stats().checkpoints, 1u);
  EXPECT_NE(rec.stats().checkpoint_error.find("command 2"), std::string::npos)
      << rec.stats().checkpoint_error;
  SqliteJournalReader r(dir.file("j.sqlite"));
  EXPECT_EQ(r.record_count(), 3u);
  EXPECT_EQ(r.checkpoint_seqs(), std::vector<int64_t>{1});
}

TEST(JournalCheckpointWriting, MakerRefusesACheckpointOfAnotherStateThanRecorded) {
  CheckpointMaker maker(1);
  CommandRecord c{1, 1, 0, {{"op", "point"}, {"id", "A"}, {"at", {0, 0, 0}}}, std::string(64, 'f')};
  EXPECT_FALSE(maker.after(c).has_value());
  EXPECT_NE(maker.error().find("recording has"), std::string::npos) << maker.error();
}

/// A long session of moves only (cheap commands): checkpoints every 64 by
/// the recorder, so that seeks far into the history can be counted.
struct LongSession {
  MemoryJournal journal;
  journal_test::TempDir dir;
  std::string path;
  LongSession() : path(dir.file("long.sqlite")) {
    SessionRecorder rec(journal, 0.01);
    for (const char* c : test::kSceneCommands) EXPECT_TRUE(rec.command(std::string(c)));
    test::Lcg rng(5);
    for (int k = 0; k < 640; ++k) {
      rec.sample("pen0", Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(0, 2)));
      const char* const ids[] = {"A", "B", "Q"};
      const Vec3 home[] = {{0, 0, 0}, {0, 0.5, 1}, {2, 0, 0}};
      const std::size_t p = rng.below(3);
      const Vec3 to = home[p] + Vec3(rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2));
      if (k % 9 == 8) rec.command(std::string(R"({"op":"undo"})"));
      else rec.command(nlohmann::ordered_json{{"op", "move"}, {"id", ids[p]}, {"to", {to.x(), to.y(), to.z()}}});
    }
    record(journal, path, kDefaultCheckpointInterval);
  }
};

TEST(JournalCheckpointWriting, SeekCostDoesNotGrowWithTheHistoryBeforeTheCheckpoint) {
  LongSession s;
  SqliteJournalReader r(s.path);
  const int64_t last = s.journal.command_count();
  ASSERT_GE(last, 640);
  for (int64_t k = 1; 64 * k + 10 <= last; ++k) {
    const int64_t target = 64 * k + 10;
    Construction c;
    const ReplayResult res = replay(r, c, ReplayOptions{.until_seq = target, .seek = true});
    EXPECT_TRUE(res.checkpoint_error.empty()) << res.checkpoint_error;
    EXPECT_EQ(res.checkpoint_seq, std::optional<int64_t>(64 * k));
    // The same 10 commands re-applied and the records after the checkpoint
    // delivered, whether the checkpoint is the 1st or the 10th.
    EXPECT_EQ(res.commands, 10u) << target;
    const std::size_t after = *r.index_of_command(target) - *r.index_of_command(64 * k);
    EXPECT_EQ(res.records, after) << target;
    EXPECT_EQ(state_hash(c), s.journal.command(target).hash) << target;
  }
}

TEST(JournalCheckpointWriting, ReplayFromEveryCheckpointGivesTheFullReplaysHashes) {
  LongSession s;
  SqliteJournalReader r(s.path);
  ASSERT_GE(r.checkpoint_seqs().size(), 10u);
  // Full replay, hash after every command.
  std::vector<std::string> full;
  {
    Construction c;
    Replayer rep(r, c, ReplayOptions{.verify = true});
    rep.set_command_sink([&](const CommandRecord&, const CommandOutcome&) { full.push_back(state_hash(c)); });
    EXPECT_EQ(rep.advance().status, ReplayResult::Status::Finished);
  }
  for (const int64_t seq : r.checkpoint_seqs()) {
    // From the checkpoint to the end (seek to it, then on), every hash equal.
    Construction c;
    const ReplayResult to = replay(r, c, ReplayOptions{.until_seq = seq, .seek = true});
    ASSERT_EQ(to.checkpoint_seq, std::optional<int64_t>(seq));
    EXPECT_EQ(to.commands, 0u);
    EXPECT_EQ(state_hash(c), full[seq - 1]);
  }
  Construction c;
  Replayer rep(r, c, ReplayOptions{.seek = true});
  std::size_t n = 0;
  int64_t first = 0;
  rep.set_command_sink([&](const CommandRecord& cmd, const CommandOutcome&) {
    if (!first) first = cmd.seq;
    EXPECT_EQ(state_hash(c), full[cmd.seq - 1]) << cmd.seq;
    ++n;
  });
  const ReplayResult res = rep.advance();
  EXPECT_EQ(res.checkpoint_seq, std::optional<int64_t>(r.checkpoint_seqs().back()));
  EXPECT_EQ(static_cast<int64_t>(n), static_cast<int64_t>(full.size()) - *res.checkpoint_seq);
}

}  // namespace
}  // namespace c3d
