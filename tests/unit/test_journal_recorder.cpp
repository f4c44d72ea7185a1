// The recorder: everything reaches the journal in order and deterministically;
// a full queue drops samples (counted and journaled) but never a command; a
// failing writer is reported, not ignored; a SIGKILLed recording keeps every
// committed batch.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <limits>
#include <memory>
#include <mutex>
#include <sstream>
#include <thread>

#include "c3d/core/journal/journal_recorder.h"
#include "c3d/core/journal/journal_verify.h"
#include "c3d/core/journal/session_jsonl.h"
#include "c3d/core/journal/sqlite_journal.h"
#include "journal_crash_support.h"
#include "journal_test_support.h"

namespace c3d::journal_test {
namespace {

using namespace c3d::journal;
using namespace std::chrono_literals;

/// A writer into memory that can be slow or fail, for the queue's policies.
class MemoryWriter : public JournalWriter {
 public:
  struct State {
    std::mutex mu;
    std::vector<Record> records;
    std::vector<Checkpoint> checkpoints;
    int flushes = 0;
    bool closed = false;
  };
  MemoryWriter(std::shared_ptr<State> s, std::chrono::milliseconds delay = 0ms, int fail_at = -1)
      : s_(std::move(s)), delay_(delay), fail_at_(fail_at) {}
  void write_header(const SessionHeader&) override {}
  void append(const Record& r) override {
    std::lock_guard l(s_->mu);
    s_->records.push_back(r);
  }
  void append_checkpoint(const Checkpoint& c) override {
    std::lock_guard l(s_->mu);
    s_->checkpoints.push_back(c);
  }
  void flush() override {
    std::this_thread::sleep_for(delay_);
    std::lock_guard l(s_->mu);
    if (++s_->flushes == fail_at_) throw JournalError("disk full", 13);
  }
  void close() override {
    flush();
    s_->closed = true;
  }

 private:
  std::shared_ptr<State> s_;
  std::chrono::milliseconds delay_;
  int fail_at_;
};

std::string export_text(const std::string& path) {
  std::ostringstream out;
  write_session_jsonl(SqliteJournalReader(path), out);
  return out.str();
}

TEST(JournalRecorder, RecordsEverythingInOrderIntoSqlite) {
  TempDir dir;
  const SessionData s = make_session(2.0);
  {
    Recorder rec(std::make_unique<SqliteJournalWriter>(dir.file("j.sqlite")), s.header);
    for (const auto& r : s.records) rec.record(r);
    rec.record_checkpoint({2, "state", std::string(64, 'a')});
    rec.close();
    const RecorderStats st = rec.stats();
    EXPECT_EQ(st.accepted, s.records.size());
    EXPECT_EQ(st.committed, s.records.size());
    EXPECT_EQ(st.dropped_samples, 0u);
    EXPECT_GE(st.batches, 1u);
  }
  SqliteJournalReader r(dir.file("j.sqlite"));
  const SessionData back = read_all(r);
  ASSERT_EQ(back.records.size(), s.records.size());
  for (std::size_t i = 0; i < s.records.size(); ++i)
    ASSERT_TRUE(same_record(back.records[i], s.records[i])) << "record " << i;
  EXPECT_EQ(back.checkpoints.size(), 1u);
  const VerifyReport v = verify_journal(r);
  EXPECT_TRUE(v.intact && v.closed) << v.message;
}

TEST(JournalRecorder, SameInputSameJournalContent) {
  TempDir dir;
  const SessionData s = make_session(1.0);
  for (const char* name : {"a.sqlite", "b.sqlite"}) {
    RecorderOptions o;
    o.batch_records = name[0] == 'a' ? 7 : 1000;  // different batches, same content
    Recorder rec(std::make_unique<SqliteJournalWriter>(dir.file(name)), s.header, o);
    for (const auto& r : s.records) rec.record(r);
  }
  EXPECT_EQ(export_text(dir.file("a.sqlite")), export_text(dir.file("b.sqlite")));
}

TEST(JournalRecorder, CommitsWithinTheBatchInterval) {
  TempDir dir;
  std::atomic<std::size_t> committed{0};
  RecorderOptions o;
  o.on_commit = [&](std::size_t n) { committed = n; };
  Recorder rec(std::make_unique<SqliteJournalWriter>(dir.file("j.sqlite")), {}, o);
  rec.record_sample(make_sample(0.0, "pen0", 0, true));
  const auto t0 = std::chrono::steady_clock::now();
  while (committed == 0 && std::chrono::steady_clock::now() - t0 < 2s) std::this_thread::sleep_for(1ms);
  EXPECT_EQ(committed, 1u);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 500ms);  // 20 ms nominal; a busy machine is slower
  EXPECT_EQ(SqliteJournalReader(dir.file("j.sqlite")).record_count(), 1u);
  rec.record_sample(make_sample(0.1, "pen0", 0, true));
  rec.flush();
  EXPECT_EQ(SqliteJournalReader(dir.file("j.sqlite")).record_count(), 2u);
}

TEST(JournalRecorder, AFullQueueDropsAndCountsSamplesButNeverCommands) {
  auto state = std::make_shared<MemoryWriter::State>();
  RecorderOptions o;
  o.queue_capacity = 64;
  o.batch_records = 32;
  Recorder rec(std::make_unique<MemoryWriter>(state, 30ms), {}, o);
  std::size_t offered = 0, accepted = 0;
  int64_t seq = 0;
  for (int i = 0; i < 4000; ++i) {
    ++offered;
    accepted += rec.record_sample(make_sample(i * 1e-4, "pen0", 0, true));
    if (i % 500 == 0) rec.record_command({i * 1e-4, ++seq, 0, {{"op", "undo"}}, std::nullopt});
  }
  rec.close();
  const RecorderStats st = rec.stats();
  EXPECT_GT(st.dropped_samples, 0u);
  EXPECT_EQ(st.dropped_samples + accepted, offered);
  EXPECT_LE(st.max_queue_depth, o.queue_capacity);
  std::size_t samples = 0, commands = 0;
  int64_t journaled_drops = 0;
  double prev_t = -1;
  for (const auto& r : state->records) {
    EXPECT_GE(time_of(r), prev_t);  // the loss records keep time order
    prev_t = time_of(r);
    if (std::holds_alternative<Sample>(r)) ++samples;
    if (const auto* c = std::get_if<CommandRecord>(&r)) {
      EXPECT_EQ(c->seq, static_cast<int64_t>(++commands));
    }
    if (const auto* e = std::get_if<EventRecord>(&r)) {
      ASSERT_EQ(e->key, kLossEventKey);
      journaled_drops += e->data["dropped"].get<int64_t>();
    }
  }
  EXPECT_EQ(samples, accepted);
  EXPECT_EQ(commands, 8u);
  EXPECT_EQ(journaled_drops, static_cast<int64_t>(st.dropped_samples));
  EXPECT_TRUE(state->closed);
}

TEST(JournalRecorder, BlockPolicyLosesNothing) {
  auto state = std::make_shared<MemoryWriter::State>();
  RecorderOptions o;
  o.queue_capacity = 64;
  o.samples_when_full = FullPolicy::Block;
  Recorder rec(std::make_unique<MemoryWriter>(state, 2ms), {}, o);
  for (int i = 0; i < 3000; ++i) EXPECT_TRUE(rec.record_sample(make_sample(i * 1e-3, "hmd0", 0, true)));
  rec.close();
  EXPECT_EQ(state->records.size(), 3000u);
  EXPECT_EQ(rec.stats().dropped_samples, 0u);
}

TEST(JournalRecorder, RefusesAndJournalsInvalidSamples) {
  auto state = std::make_shared<MemoryWriter::State>();
  Recorder rec(std::make_unique<MemoryWriter>(state), {});
  EXPECT_TRUE(rec.record_sample(make_sample(1.0, "pen0", 0, true)));
  Sample nan = make_sample(1.1, "pen0", 0, true);
  nan.pos.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(rec.record_sample(nan));
  Sample skew = make_sample(1.2, "pen0", 0, true);
  skew.rot = {2, 0, 0, 0};
  EXPECT_FALSE(rec.record_sample(skew));
  EXPECT_TRUE(rec.record_sample(make_sample(1.3, "pen0", 0, true)));
  rec.close();
  ASSERT_EQ(state->records.size(), 3u);
  const auto& loss = std::get<EventRecord>(state->records[1]);
  EXPECT_EQ(loss.key, kLossEventKey);
  EXPECT_EQ(loss.t, 1.3);  // at the next record's time: the recorder reads no clock
  EXPECT_EQ(loss.data.dump(), R"({"dropped":0,"invalid":2})");
  EXPECT_EQ(rec.stats().invalid_samples, 2u);
}

TEST(JournalRecorder, JournalsALossAtCloseAtTheLastRecordsTime) {
  auto state = std::make_shared<MemoryWriter::State>();
  Recorder rec(std::make_unique<MemoryWriter>(state), {});
  rec.record_sample(make_sample(2.0, "pen0", 0, true));
  Sample bad = make_sample(2.5, "pen0", 0, true);
  bad.device = "not a name";
  rec.record_sample(bad);
  rec.close();
  ASSERT_EQ(state->records.size(), 2u);
  EXPECT_EQ(time_of(state->records[1]), 2.0);
}

TEST(JournalRecorder, RefusesCommandsOutOfSequence) {
  auto state = std::make_shared<MemoryWriter::State>();
  Recorder rec(std::make_unique<MemoryWriter>(state), {});
  rec.record_command({0.1, 0, 0, {{"op", "undo"}}, std::nullopt});
  EXPECT_THROW(rec.record_command({0.2, 3, 0, {{"op", "undo"}}, std::nullopt}), JournalError);
  EXPECT_THROW(rec.record_command({0.2, 0, 0, {{"op", std::string("\xc3")}}, std::nullopt}), JournalError);
  EXPECT_THROW(rec.record_checkpoint({2, "s", std::string(64, 'a')}), JournalError);
  rec.record_command({0.3, 2, 0, {{"op", "redo"}}, std::nullopt});
  rec.close();
  EXPECT_EQ(state->records.size(), 2u);
}

TEST(JournalRecorder, ReportsAFailingWriter) {
  auto state = std::make_shared<MemoryWriter::State>();
  RecorderOptions o;
  o.batch_records = 10;
  Recorder rec(std::make_unique<MemoryWriter>(state, 0ms, 2), {}, o);
  for (int i = 0; i < 10; ++i) rec.record_sample(make_sample(i, "pen0", 0, true));
  rec.flush();
  for (int i = 10; i < 20; ++i) rec.record_sample(make_sample(i, "pen0", 0, true));
  EXPECT_THROW(rec.flush(), JournalError);
  EXPECT_FALSE(rec.record_sample(make_sample(30, "pen0", 0, true)));
  EXPECT_THROW(rec.record_command({31, 0, 0, {{"op", "undo"}}, std::nullopt}), JournalError);
  try {
    rec.close();
    FAIL() << "close() did not report the failure";
  } catch (const JournalError& e) {
    EXPECT_NE(std::string(e.what()).find("disk full"), std::string::npos) << e.what();
  }
}

TEST(JournalRecorder, ManyProducerThreads) {
  TempDir dir;
  RecorderOptions o;
  o.samples_when_full = FullPolicy::Block;
  Recorder rec(std::make_unique<SqliteJournalWriter>(dir.file("j.sqlite")), {}, o);
  std::vector<std::thread> threads;
  for (int k = 0; k < 4; ++k)
    threads.emplace_back([&rec, k] {
      for (int i = 0; i < 2000; ++i) rec.record_sample(make_sample(1.0, "pen" + std::to_string(k), k, true));
    });
  for (auto& t : threads) t.join();
  rec.close();
  SqliteJournalReader r(dir.file("j.sqlite"));
  EXPECT_EQ(r.record_count(), 8000u);
  EXPECT_TRUE(verify_journal(r).intact);
}

// One SIGKILL; the loop over many moments is JournalCrashLong (ctest -L long).
TEST(JournalRecorder, SurvivesSigkill) {
  TempDir dir;
  const CrashOutcome c = record_and_kill(dir.file("crash.sqlite"), 300);
  ASSERT_TRUE(c.started);
  ASSERT_EQ(c.error, "");
  EXPECT_EQ(c.integrity, "ok");
  EXPECT_TRUE(c.verify.intact) << c.verify.message;
  EXPECT_FALSE(c.verify.closed);
  EXPECT_GE(c.stored, c.reported);  // every committed batch is there
  EXPECT_GT(c.stored, 0u);
  // Lost: the samples queued after the last stored one.
  EXPECT_LE(c.queued_t - c.last_t, 0.1) << "lost more than 100 ms of samples";
}

}  // namespace
}  // namespace c3d::journal_test
