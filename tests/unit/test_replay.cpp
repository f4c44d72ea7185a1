// Replay of recorded sessions : every recorded hash
// reproduced through undo and redo, the first divergence named (altered hash,
// altered command, rejected command), --until / --until-seq stopping at the
// right record, samples and events handed to their sinks in order, time
// driven by an injected clock.
#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <vector>

#include "c3d/core/journal/replay.h"
#include "replay_test_support.h"
#include "test_helpers.h"

namespace c3d {
namespace {

using journal::Divergence;
using journal::ReplayOptions;
using journal::ReplayResult;
using test::MemoryJournal;
using test::SessionRecorder;
using test::record_session;

class ReplayTest : public ::testing::Test {
 protected:
  void SetUp() override { record_session(rec, 60, 20260613); }
  MemoryJournal journal;
  SessionRecorder rec{journal};
};

TEST_F(ReplayTest, ReproducesEveryRecordedHashThroughUndoAndRedo) {
  ASSERT_GT(journal.command_count(), 50u);
  int undos = 0, redos = 0;
  for (const auto& r : journal.records)
    if (const auto* c = std::get_if<journal::CommandRecord>(&r)) {
      undos += c->command["op"] == "undo";
      redos += c->command["op"] == "redo";
    }
  EXPECT_GT(undos, 3);
  EXPECT_GT(redos, 0);

  Construction c;
  std::vector<std::string> seen;
  journal::Replayer replayer(journal, c, ReplayOptions{.verify = true});
  replayer.set_command_sink([&](const journal::CommandRecord& r, const CommandOutcome&) {
    seen.push_back(state_hash(c));
    EXPECT_EQ(r.seq, static_cast<int64_t>(seen.size()));
  });
  const ReplayResult& r = replayer.advance();
  EXPECT_EQ(r.status, ReplayResult::Status::Finished);
  EXPECT_FALSE(r.divergence) << r.divergence->describe();
  EXPECT_EQ(r.commands, journal.command_count());
  EXPECT_EQ(r.verified, journal.command_count());
  EXPECT_EQ(r.records, journal.records.size());
  EXPECT_EQ(r.next_index, journal.records.size());
  EXPECT_EQ(seen, rec.hashes);
  EXPECT_EQ(state_hash(c), state_hash(rec.construction()));
  EXPECT_EQ(construction_to_text(c), construction_to_text(rec.construction()));
}

TEST_F(ReplayTest, NamesTheFirstRecordWhoseHashDiffers) {
  const int64_t seq = 27;
  const std::string real = journal.command(seq).hash.value();
  journal.command(seq).hash = std::string(64, '0');
  journal.command(seq + 5).hash = std::string(64, '1');  // a later one is not reported
  Construction c;
  const ReplayResult r = journal::replay(journal, c, ReplayOptions{.verify = true});
  ASSERT_EQ(r.status, ReplayResult::Status::Diverged);
  ASSERT_TRUE(r.divergence);
  const Divergence& d = *r.divergence;
  EXPECT_EQ(d.reason, Divergence::Reason::HashMismatch);
  EXPECT_EQ(d.seq, seq);
  EXPECT_EQ(d.record_index, *journal.index_of_command(seq));
  EXPECT_EQ(d.t, journal.command(seq).t);
  EXPECT_EQ(d.expected, std::string(64, '0'));
  EXPECT_EQ(d.actual, real);
  EXPECT_EQ(d.command, journal.command(seq).command);
  EXPECT_EQ(r.verified, static_cast<std::size_t>(seq - 1));
  const std::string text = d.describe();
  EXPECT_EQ(text.rfind("replay diverged at record " + std::to_string(d.record_index) + " (seq 27, t ", 0), 0u)
      << text;
  EXPECT_NE(text.find("expected hash " + std::string(64, '0') + ", got " + real), std::string::npos) << text;
  EXPECT_NE(text.find("; command: " + d.command.dump()), std::string::npos) << text;
}

TEST_F(ReplayTest, AlteredCommandValueDivergesAtThatRecord) {
  // The first move after the scene: change where it went.
  int64_t seq = 0;
  for (int64_t s = 1; s <= static_cast<int64_t>(journal.command_count()); ++s)
    if (s > 20 && journal.command(s).command["op"] == "move") {
      seq = s;
      break;
    }
  ASSERT_GT(seq, 0);
  journal.command(seq).command["to"][0] = journal.command(seq).command["to"][0].get<double>() + 1e-9;
  Construction c;
  const ReplayResult r = journal::replay(journal, c, ReplayOptions{.verify = true});
  ASSERT_TRUE(r.divergence);
  EXPECT_EQ(r.divergence->reason, Divergence::Reason::HashMismatch);
  EXPECT_EQ(r.divergence->seq, seq);
  EXPECT_EQ(r.divergence->record_index, *journal.index_of_command(seq));
  EXPECT_EQ(r.divergence->expected, rec.hashes[seq - 1]);
  EXPECT_NE(r.divergence->actual, rec.hashes[seq - 1]);
  EXPECT_EQ(r.divergence->command["to"], journal.command(seq).command["to"]);
}

TEST_F(ReplayTest, RejectedCommandIsADivergenceWithTheKernelsMessage) {
  const int64_t seq = 30;
  journal.command(seq).command = {{"op", "move"}, {"id", "Nobody"}, {"to", {0, 0, 0}}};
  for (bool verify : {true, false}) {
    Construction c;
    const ReplayResult r = journal::replay(journal, c, ReplayOptions{.verify = verify});
    ASSERT_TRUE(r.divergence) << verify;
    EXPECT_EQ(r.status, ReplayResult::Status::Diverged);
    EXPECT_EQ(r.divergence->reason, Divergence::Reason::CommandRejected);
    EXPECT_EQ(r.divergence->seq, seq);
    EXPECT_EQ(r.divergence->message, "no object has the id 'Nobody'");
    EXPECT_EQ(r.commands, static_cast<std::size_t>(seq - 1));
    EXPECT_EQ(state_hash(c), rec.hashes[seq - 2]);  // the construction before it
    EXPECT_NE(r.divergence->describe().find("the kernel rejected the command: no object has the id 'Nobody'"),
              std::string::npos);
  }
}

TEST_F(ReplayTest, WithoutVerifyHashesAreNotCompared) {
  journal.command(10).hash = std::string(64, 'f');
  Construction c;
  const ReplayResult r = journal::replay(journal, c);
  EXPECT_EQ(r.status, ReplayResult::Status::Finished);
  EXPECT_EQ(r.verified, 0u);
  EXPECT_EQ(state_hash(c), rec.hashes.back());
}

TEST_F(ReplayTest, UntilSeqStopsRightAfterThatCommand) {
  for (int64_t n : {int64_t{1}, int64_t{20}, int64_t{33}, static_cast<int64_t>(rec.hashes.size())}) {
    Construction c;
    const ReplayResult r = journal::replay(journal, c, ReplayOptions{.verify = true, .until_seq = n});
    EXPECT_EQ(r.status, ReplayResult::Status::Stopped) << n;
    EXPECT_EQ(r.last_seq, n);
    EXPECT_EQ(r.commands, static_cast<std::size_t>(n));
    EXPECT_EQ(r.next_index, *journal.index_of_command(n) + 1);
    EXPECT_EQ(state_hash(c), rec.hashes[n - 1]) << n;
  }
  Construction c;  // beyond the end: everything, and not "stopped"
  const ReplayResult r = journal::replay(journal, c, ReplayOptions{.until_seq = 100000});
  EXPECT_EQ(r.status, ReplayResult::Status::Finished);
  EXPECT_EQ(state_hash(c), rec.hashes.back());
}

TEST_F(ReplayTest, UntilTimeStopsAfterTheLastRecordAtOrBeforeIt) {
  for (double until : {0.0, 0.3, 2.5, 2.625, 7.0, 1e9}) {
    std::size_t records = 0;
    const Construction empty;
    std::string expected = state_hash(empty);
    for (const auto& r : journal.records) {
      if (journal::time_of(r) > until) break;
      ++records;
      if (const auto* cmd = std::get_if<journal::CommandRecord>(&r)) expected = *cmd->hash;
    }
    Construction c;
    const ReplayResult r = journal::replay(journal, c, ReplayOptions{.verify = true, .until_t = until});
    EXPECT_EQ(r.records, records) << until;
    EXPECT_EQ(r.next_index, records) << until;
    EXPECT_EQ(r.status, records == journal.records.size() ? ReplayResult::Status::Finished
                                                         : ReplayResult::Status::Stopped)
        << until;
    EXPECT_EQ(state_hash(c), expected) << until;
    EXPECT_LE(r.last_t, until);
  }
}

TEST_F(ReplayTest, UntilTimeAndSeqTogetherStopAtTheEarlier) {
  const double t = journal.command(40).t;
  Construction a, b;
  const auto ra = journal::replay(journal, a, ReplayOptions{.until_t = t, .until_seq = 30});
  EXPECT_EQ(ra.last_seq, 30);
  EXPECT_EQ(state_hash(a), rec.hashes[29]);
  const auto rb = journal::replay(journal, b, ReplayOptions{.until_t = t, .until_seq = 50});
  EXPECT_EQ(rb.last_seq, 40);
  EXPECT_EQ(state_hash(b), rec.hashes[39]);
}

TEST_F(ReplayTest, SampleSinkReceivesEverySampleInOrder) {
  std::vector<journal::Sample> expected;
  for (const auto& r : journal.records)
    if (const auto* s = std::get_if<journal::Sample>(&r)) expected.push_back(*s);
  ASSERT_EQ(expected.size(), 60u);
  std::vector<journal::Sample> got;
  std::vector<std::string> order;  // what reached which sink, in order
  Construction c;
  journal::Replayer replayer(journal, c, {}, journal::as_fast_as_possible(), [&](const journal::Sample& s) {
    got.push_back(s);
    order.push_back("s");
  });
  replayer.set_command_sink([&](const journal::CommandRecord&, const CommandOutcome&) { order.push_back("c"); });
  replayer.set_event_sink([&](const journal::EventRecord& e) {
    EXPECT_EQ(e.key, "selection");
    order.push_back("e");
  });
  const ReplayResult& r = replayer.advance();
  EXPECT_EQ(r.samples, expected.size());
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].t, expected[i].t) << i;
    EXPECT_EQ(got[i].device, expected[i].device);
    EXPECT_EQ(got[i].pos, expected[i].pos);
    EXPECT_EQ(got[i].buttons, expected[i].buttons);
  }
  std::vector<std::string> journal_order;
  for (const auto& rec : journal.records)
    journal_order.push_back(std::holds_alternative<journal::Sample>(rec)          ? "s"
                            : std::holds_alternative<journal::CommandRecord>(rec) ? "c"
                                                                                  : "e");
  EXPECT_EQ(order, journal_order);
  EXPECT_EQ(r.events, static_cast<std::size_t>(std::count(order.begin(), order.end(), "e")));
}

TEST_F(ReplayTest, InjectedClockDeliversOnlyWhatTimeHasReached) {
  double now = 0;
  Construction c;
  std::vector<double> sample_times;
  journal::Replayer replayer(journal, c, ReplayOptions{.verify = true}, [&] { return now; },
                             [&](const journal::Sample& s) {
                               EXPECT_LE(s.t, now);
                               sample_times.push_back(s.t);
                             });
  EXPECT_EQ(replayer.advance().status, ReplayResult::Status::Waiting);
  EXPECT_EQ(replayer.result().records, 0u);
  const double end = journal::time_of(journal.records.back());
  std::size_t last_records = 0;
  for (now = 0.5; now < end + 1; now += 0.75) {  // frames of a simulator
    const ReplayResult& r = replayer.advance();
    std::size_t due = 0;
    for (const auto& rec : journal.records) due += journal::time_of(rec) <= now;
    EXPECT_EQ(r.records, due) << now;
    EXPECT_GE(r.records, last_records);
    last_records = r.records;
    if (r.done()) break;
    EXPECT_EQ(r.status, ReplayResult::Status::Waiting);
  }
  EXPECT_EQ(replayer.result().status, ReplayResult::Status::Finished);
  EXPECT_EQ(replayer.result().verified, journal.command_count());
  EXPECT_TRUE(std::is_sorted(sample_times.begin(), sample_times.end()));
  EXPECT_EQ(state_hash(c), rec.hashes.back());
  // Done: later calls change nothing.
  now = std::numeric_limits<double>::infinity();
  EXPECT_EQ(replayer.advance().records, journal.records.size());
}

TEST(Replay, HandWrittenCommandsWithoutSeqOrHash) {
  MemoryJournal j;
  for (const char* text : {R"({"op":"point","id":"A","at":[0,0,0]})", R"({"op":"point","id":"B","at":[1,0,0]})",
                           R"({"op":"line","id":"l","through":["A","B"]})", R"({"op":"undo"})"}) {
    journal::CommandRecord r;
    r.t = static_cast<double>(j.records.size());
    r.command = nlohmann::ordered_json::parse(text);
    j.records.push_back(r);  // seq 0 and no hash, as a reader leaves them
  }
  Construction c;
  const ReplayResult r = journal::replay(j, c, ReplayOptions{.verify = true, .until_seq = 3});
  EXPECT_EQ(r.status, ReplayResult::Status::Stopped);
  EXPECT_EQ(r.last_seq, 3);
  EXPECT_EQ(r.verified, 0u);
  EXPECT_EQ(c.size(), 3u);
}

TEST(Replay, EmptyJournalFinishesWithAnEmptyConstruction) {
  MemoryJournal j;
  Construction c;
  const ReplayResult r = journal::replay(j, c, ReplayOptions{.verify = true, .until_t = 5.0});
  EXPECT_EQ(r.status, ReplayResult::Status::Finished);
  EXPECT_EQ(r.records, 0u);
  EXPECT_EQ(c.size(), 0u);
}

}  // namespace
}  // namespace c3d
