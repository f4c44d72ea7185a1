// Resuming a journal (SqliteJournalWriter::resume, Recorder's resume
// constructor): a server restarted after a clean stop or a SIGKILL appends to
// the same file, the chain continues and verifies, nothing is lost, and a
// journal that was changed, or is of another key, is refused.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <sqlite3.h>

#include "c3d/core/journal/journal_recorder.h"
#include "c3d/core/journal/journal_verify.h"
#include "c3d/core/journal/sqlite_journal.h"
#include "test_helpers.h"

namespace c3d::journal {
namespace {

Sample pen_at(double t, double x) {
  Sample s;
  s.t = t;
  s.device = "pen0";
  s.pos = Vec3(x, 0.1, 0.2);
  return s;
}

CommandRecord point_command(int64_t seq, double t, const std::string& id, double x) {
  CommandRecord c;
  c.t = t;
  c.seq = seq;
  c.command = {{"op", "point"}, {"id", id}, {"at", {x, 0.0, 0.0}}};
  return c;
}

std::vector<Record> all_records(const std::string& path) {
  SqliteJournalReader r(path);
  std::vector<Record> out;
  r.for_each(0, [&](std::size_t, const Record& rec) {
    out.push_back(rec);
    return true;
  });
  return out;
}

SqliteJournalOptions keyed(const std::string& key) {
  SqliteJournalOptions o;
  o.key = key;
  return o;
}

/// 302 records (300 samples, a command, a sample) in a new journal, flushed;
/// closed if `close`, else the writer is returned open.
std::unique_ptr<SqliteJournalWriter> write_first_part(const std::string& path, const std::string& key, bool close) {
  auto w = std::make_unique<SqliteJournalWriter>(path, keyed(key));
  SessionHeader h;
  h.fields["recorder"] = "test";
  w->write_header(h);
  for (int i = 0; i < 300; ++i) w->append(pen_at(0.01 * i, 0.001 * i));
  w->append(point_command(1, 3.0, "A", 1.0));
  w->append(pen_at(3.01, 0.5));
  w->flush();
  if (close) w->close();
  return w;
}

TEST(JournalResume, ClosedJournalContinuesAndVerifiesUnderItsKey) {
  test::TempDir dir;
  const std::string path = (dir.path() / "room.sqlite").string();
  write_first_part(path, "k1", true);
  {
    auto w = SqliteJournalWriter::resume(path, keyed("k1"));
    EXPECT_EQ(w->resumed_from().records, 302u);
    EXPECT_EQ(w->resumed_from().commands, 1);
    EXPECT_DOUBLE_EQ(w->resumed_from().last_t, 3.01);
    EXPECT_TRUE(w->resumed_from().was_closed);
    EXPECT_EQ(w->record_count(), 303u);  // the resume record
    w->append(point_command(2, 4.0, "B", 2.0));
    w->append(pen_at(4.01, 0.6));
    w->close();
  }
  const auto records = all_records(path);
  ASSERT_EQ(records.size(), 305u);
  const auto& seam = std::get<EventRecord>(records[302]);
  EXPECT_EQ(seam.key, kResumedEventKey);
  EXPECT_EQ(seam.data["records"], 302);
  EXPECT_EQ(seam.data["closed"], true);
  EXPECT_EQ(std::get<CommandRecord>(records[303]).seq, 2);
  SqliteJournalReader r(path);
  const auto rep = verify_journal(r, VerifyOptions{"k1"});
  EXPECT_TRUE(rep.intact) << rep.message;
  EXPECT_TRUE(rep.closed) << rep.message;
  EXPECT_EQ(rep.verified, 305u);
}

TEST(JournalResume, KilledWriterIsRecoveredFromItsWal) {
  test::TempDir dir;
  const std::string path = (dir.path() / "room.sqlite").string();
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    write_first_part(path, "k1", false).release();  // flushed, never closed
    _exit(0);                                       // no destructor runs: as if killed
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(std::filesystem::exists(path + "-wal"));
  {
    auto w = SqliteJournalWriter::resume(path, keyed("k1"));
    EXPECT_EQ(w->resumed_from().records, 302u);
    EXPECT_FALSE(w->resumed_from().was_closed);
    w->append(point_command(2, 4.0, "B", 2.0));
    w->close();
  }
  SqliteJournalReader r(path);
  const auto rep = verify_journal(r, VerifyOptions{"k1"});
  EXPECT_TRUE(rep.intact) << rep.message;
  EXPECT_TRUE(rep.closed);
  EXPECT_EQ(rep.records, 304u);
}

TEST(JournalResume, ResumedTwiceAndRecorderNumbersCommandsOn) {
  test::TempDir dir;
  const std::string path = (dir.path() / "room.sqlite").string();
  write_first_part(path, "k1", true);
  for (int round = 0; round < 2; ++round) {
    auto w = SqliteJournalWriter::resume(path, keyed("k1"));
    const ResumePoint from = w->resumed_from();
    std::vector<CommandRecord> prior;
    for (const auto& rec : all_records(path))
      if (const auto* c = std::get_if<CommandRecord>(&rec)) prior.push_back(*c);
    RecorderOptions o;
    o.checkpoint_every = 2;  // the shadow must have followed the prior commands
    Recorder rec(std::move(w), from, prior, o);
    CommandRecord c = point_command(0, from.last_t + 1, round ? "D" : "C", 3.0 + round);
    rec.record_command(c);
    rec.record_sample(pen_at(from.last_t + 1.5, 0.7));
    rec.close();
    EXPECT_EQ(rec.stats().checkpoint_error, "");
  }
  const auto records = all_records(path);
  std::vector<int64_t> seqs;
  for (const auto& rec : records)
    if (const auto* c = std::get_if<CommandRecord>(&rec)) seqs.push_back(c->seq);
  EXPECT_EQ(seqs, (std::vector<int64_t>{1, 2, 3}));
  SqliteJournalReader r(path);
  const auto rep = verify_journal(r, VerifyOptions{"k1"});
  EXPECT_TRUE(rep.intact) << rep.message;
  EXPECT_TRUE(rep.closed);
  // Command 2 was the shadow's second: its checkpoint was made after resuming.
  EXPECT_EQ(r.checkpoint_seqs(), (std::vector<int64_t>{2}));
}

TEST(JournalResume, RefusesAnotherKeyAChangedJournalAndNoJournal) {
  test::TempDir dir;
  const std::string path = (dir.path() / "room.sqlite").string();
  EXPECT_THROW(SqliteJournalWriter::resume(path, keyed("k1")), JournalError);
  write_first_part(path, "k1", true);
  try {
    SqliteJournalWriter::resume(path, keyed("k2"));
    FAIL() << "resumed under another key";
  } catch (const JournalError& e) {
    EXPECT_NE(std::string(e.what()).find("does not verify"), std::string::npos) << e.what();
  }
  EXPECT_THROW(SqliteJournalWriter::resume(path, {}), JournalError);  // keyed, no key given
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db, "UPDATE commands SET command = '{\"op\":\"point\",\"id\":\"Z\",\"at\":[9,9,9]}'",
                         nullptr, nullptr, nullptr),
            SQLITE_OK);
  sqlite3_close(db);
  EXPECT_THROW(SqliteJournalWriter::resume(path, keyed("k1")), JournalError);
}

}  // namespace
}  // namespace c3d::journal
