// Tamper evidence: any change, removal or insertion of a record, done with
// SQL on the file (and with the sample codec for samples, the way someone who
// read docs/journal.md would), is found by verify, which names the first
// record that differs.
#include <gtest/gtest.h>

#include "c3d/core/journal/journal_verify.h"
#include "c3d/core/journal/sqlite_journal.h"
#include "journal_test_support.h"

namespace c3d::journal_test {
namespace {

using namespace c3d::journal;
using sqlite::ChunkSample;
using Chunk = StoredChunk;

/// Adds `delta` to the index of every record from `from` on.
void shift(RawDb& db, int64_t from, int64_t delta) {
  for (const char* table : {"commands", "events"}) {
    db.exec(std::string("UPDATE ") + table + " SET idx = idx + 1000000000 WHERE idx >= " +
            std::to_string(from));
    db.exec(std::string("UPDATE ") + table + " SET idx = idx - 1000000000 + (" +
            std::to_string(delta) + ") WHERE idx >= 1000000000");
  }
  auto chunks = load_chunks(db);
  for (auto& c : chunks)
    for (auto& s : c.samples)
      if (static_cast<int64_t>(s.idx) >= from) s.idx = static_cast<uint64_t>(static_cast<int64_t>(s.idx) + delta);
  store_chunks(db, chunks);
}

class JournalTamper : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    session_ = new SessionData(make_session(2.0, 2));
    session_->checkpoints.push_back({3, "the state after command 3", std::string(64, 'a')});
    write_sqlite(base(), *session_, 250);
  }
  static void TearDownTestSuite() {
    delete session_;
    delete dir_;
  }
  static std::string base() { return dir_->file("base.sqlite"); }

  /// A fresh copy of the base journal.
  std::string copy() {
    const std::string path = dir_->file("copy" + std::to_string(n_++) + ".sqlite");
    fs::copy_file(base(), path);
    return path;
  }
  static VerifyReport verify(const std::string& path) {
    return verify_journal(SqliteJournalReader(path));
  }
  /// Index of the k-th record of a kind (0: samples, 1: commands, 2: events).
  static std::vector<int64_t> indices(std::size_t kind) {
    std::vector<int64_t> out;
    for (std::size_t i = 0; i < session_->records.size(); ++i)
      if (session_->records[i].index() == kind) out.push_back(static_cast<int64_t>(i));
    return out;
  }

  static TempDir* dir_;
  static SessionData* session_;
  static inline int n_ = 0;
};
TempDir* JournalTamper::dir_ = nullptr;
SessionData* JournalTamper::session_ = nullptr;

#define EXPECT_BAD_AT(path, index)                                                   \
  do {                                                                               \
    const VerifyReport r_ = verify(path);                                            \
    EXPECT_FALSE(r_.intact) << r_.message;                                           \
    EXPECT_EQ(r_.first_bad_record, std::optional<std::size_t>(index)) << r_.message; \
  } while (0)

TEST_F(JournalTamper, TheUntouchedJournalIsIntact) {
  const VerifyReport r = verify(copy());
  EXPECT_TRUE(r.intact) << r.message;
  EXPECT_TRUE(r.closed);
  EXPECT_EQ(r.verified, session_->records.size());
}

TEST_F(JournalTamper, FindsChangedSamples) {
  Rng rng(1);
  const auto samples = indices(0);
  for (int trial = 0; trial < 12; ++trial) {
    const std::string path = copy();
    const int64_t target = samples[rng.below(samples.size())];
    {
      RawDb db(path);
      auto chunks = load_chunks(db);
      for (auto& c : chunks)
        for (auto& s : c.samples)
          if (static_cast<int64_t>(s.idx) == target) {
            switch (trial % 4) {
              case 0: s.pose[rng.below(3)] += 1e-3; break;         // moved a millimetre
              case 1: s.t += 1e-9; break;                          // a nanosecond later
              case 2: s.buttons ^= 1; break;                       // pressed
              case 3: s.pose[3] = -s.pose[3], s.pose[4] = -s.pose[4],
                      s.pose[5] = -s.pose[5], s.pose[6] = -s.pose[6]; break;  // same rotation, other sign
            }
          }
      store_chunks(db, chunks);
    }
    EXPECT_BAD_AT(path, static_cast<std::size_t>(target));
  }
}

TEST_F(JournalTamper, FindsFlippedBytesInSampleChunks) {
  Rng rng(2);
  for (int trial = 0; trial < 25; ++trial) {
    const std::string path = copy();
    int64_t first = 0, last = 0;
    {
      RawDb db(path);
      const auto rows = db.query("SELECT first_idx, last_idx, data FROM sample_chunks ORDER BY first_idx");
      const auto& row = rows[rng.below(rows.size())];
      first = std::stoll(row[0]);
      last = std::stoll(row[1]);
      std::string data = row[2];
      data[rng.below(data.size())] ^= static_cast<char>(1 + rng.below(255));
      db.exec_blob("UPDATE sample_chunks SET data = ?1 WHERE first_idx = " + row[0], data);
    }
    const VerifyReport r = verify(path);
    EXPECT_FALSE(r.intact);
    ASSERT_TRUE(r.first_bad_record.has_value()) << r.message;
    EXPECT_GE(static_cast<int64_t>(*r.first_bad_record), first) << r.message;
    EXPECT_LE(static_cast<int64_t>(*r.first_bad_record), last) << r.message;
  }
}

TEST_F(JournalTamper, FindsChangedCommandsAndEvents) {
  const auto commands = indices(1);
  const auto events = indices(2);
  ASSERT_GE(commands.size(), 5u);
  ASSERT_GE(events.size(), 1u);
  const std::string k = std::to_string(commands[3]);
  const std::string edits[] = {
      "UPDATE commands SET command = '{\"op\":\"point\",\"id\":\"P4\",\"at\":[9.0,0.5,-0.25]}' WHERE idx = " + k,
      "UPDATE commands SET hash = '" + std::string(64, 'f') + "' WHERE idx = " + k,
      "UPDATE commands SET hash = NULL WHERE idx = " + k,
      "UPDATE commands SET t = t + 0.001 WHERE idx = " + k,
      "UPDATE commands SET user = user + 1 WHERE idx = " + k,
  };
  for (const auto& sql : edits) {
    const std::string path = copy();
    RawDb(path).exec(sql);
    EXPECT_BAD_AT(path, static_cast<std::size_t>(commands[3]));
  }
  const std::string path = copy();
  RawDb(path).exec("UPDATE events SET data = '{\"user\":1,\"ids\":[\"P1\"]}' WHERE idx = " +
                   std::to_string(events[0]));
  EXPECT_BAD_AT(path, static_cast<std::size_t>(events[0]));
}

TEST_F(JournalTamper, FindsRemovedRecords) {
  Rng rng(3);
  for (int trial = 0; trial < 12; ++trial) {
    const std::string path = copy();
    const std::size_t kind = static_cast<std::size_t>(trial % 3);
    const auto of_kind = indices(kind);
    const int64_t target = of_kind[rng.below(of_kind.size())];
    const bool renumber = trial % 2 == 1;
    {
      RawDb db(path);
      if (kind == 0) {
        auto chunks = load_chunks(db);
        for (auto& c : chunks)
          std::erase_if(c.samples, [&](const ChunkSample& s) { return static_cast<int64_t>(s.idx) == target; });
        store_chunks(db, chunks);
      } else {
        db.exec(std::string("DELETE FROM ") + (kind == 1 ? "commands" : "events") +
                " WHERE idx = " + std::to_string(target));
      }
      // Covering the tracks: close the gap (and renumber the later commands).
      if (renumber) {
        shift(db, target + 1, -1);
        if (kind == 1) {
          db.exec("UPDATE commands SET seq = seq + 1000000 WHERE idx >= " + std::to_string(target));
          db.exec("UPDATE commands SET seq = seq - 1000001 WHERE seq >= 1000000");
        }
      }
    }
    EXPECT_BAD_AT(path, static_cast<std::size_t>(target));
  }
}

TEST_F(JournalTamper, FindsInsertedRecords) {
  Rng rng(4);
  const std::string digest = "X'" + std::string(64, '0') + "'";
  for (int trial = 0; trial < 8; ++trial) {
    const std::string path = copy();
    const int64_t target = static_cast<int64_t>(1 + rng.below(session_->records.size() - 2));
    {
      RawDb db(path);
      shift(db, target, 1);
      if (trial % 2 == 0) {
        db.exec("INSERT INTO events VALUES (" + std::to_string(target) +
                ", 0.5, 'selection', '{\"user\":0,\"ids\":[\"P2\"]}', " + digest + ")");
      } else {
        // A sample copied from a neighbour, its digest tag and all.
        auto chunks = load_chunks(db);
        for (auto& c : chunks)
          for (std::size_t i = 0; i < c.samples.size(); ++i)
            if (static_cast<int64_t>(c.samples[i].idx) == target + 1 || static_cast<int64_t>(c.samples[i].idx) == target - 1) {
              ChunkSample s = c.samples[i];
              s.idx = static_cast<uint64_t>(target);
              c.samples.insert(c.samples.begin() + static_cast<std::ptrdiff_t>(i + (s.idx > c.samples[i].idx)), s);
              goto done;
            }
      done:
        store_chunks(db, chunks);
      }
    }
    const VerifyReport r = verify(path);
    EXPECT_FALSE(r.intact) << r.message;
    // A copied sample needs a sample neighbour; else nothing was inserted but
    // the shift still leaves a gap at `target`.
    EXPECT_EQ(r.first_bad_record, std::optional<std::size_t>(target)) << r.message;
  }
}

TEST_F(JournalTamper, FindsSwappedRecords) {
  const std::string path = copy();
  const auto samples = indices(0);
  {
    RawDb db(path);
    auto chunks = load_chunks(db);
    auto& s = chunks[1].samples;
    std::swap(s[4].pose, s[5].pose);
    std::swap(s[4].t, s[5].t);
    store_chunks(db, chunks);
  }
  const VerifyReport r = verify(path);
  EXPECT_FALSE(r.intact);
  EXPECT_TRUE(r.first_bad_record.has_value());
}

TEST_F(JournalTamper, FindsAChangedHeaderDeviceOrCheckpoint) {
  {
    const std::string path = copy();
    RawDb(path).exec("UPDATE header SET fields = '{\"users\":2,\"student\":\"mallory\",\"exercise\":\"journal\"}'");
    const VerifyReport r = verify(path);
    EXPECT_FALSE(r.intact);
    EXPECT_NE(r.message.find("header"), std::string::npos) << r.message;
  }
  {
    const std::string path = copy();
    RawDb(path).exec("UPDATE devices SET name = 'pen7' WHERE name = 'pen1'");
    EXPECT_BAD_AT(path, 4u);  // the first sample of pen1: hmd0 pen0 pip0 hmd1 pen1
  }
  {
    const std::string path = copy();
    RawDb(path).exec("UPDATE checkpoints SET state = X'00' WHERE seq = 3");
    const VerifyReport r = verify(path);
    EXPECT_FALSE(r.intact);
    EXPECT_EQ(r.bad_checkpoint, std::optional<int64_t>(3)) << r.message;
  }
}

TEST_F(JournalTamper, FindsRecordsCutFromTheEndButNotTheirChainLinks) {
  const std::string path = copy();
  const std::size_t n = session_->records.size();
  {
    RawDb db(path);
    shift(db, static_cast<int64_t>(n - 10), 0);  // (no-op: loads and stores the chunks)
    auto chunks = load_chunks(db);
    for (auto& c : chunks)
      std::erase_if(c.samples, [&](const ChunkSample& s) { return s.idx >= n - 10; });
    store_chunks(db, chunks);
    db.exec("DELETE FROM commands WHERE idx >= " + std::to_string(n - 10));
    db.exec("DELETE FROM events WHERE idx >= " + std::to_string(n - 10));
  }
  const VerifyReport r = verify(path);
  EXPECT_FALSE(r.intact);
  EXPECT_NE(r.message.find("removed from the end"), std::string::npos) << r.message;
}

TEST_F(JournalTamper, ACutAtACommitLooksLikeACrash) {
  // Documented limit (docs/journal.md): records and chain links removed
  // together from the end leave a journal that verifies, but not as closed.
  const std::string path = copy();
  {
    RawDb db(path);
    const auto marks = db.query("SELECT id, records FROM chain ORDER BY id");
    const std::string keep = marks[marks.size() / 2][1];
    auto chunks = load_chunks(db);
    for (auto& c : chunks)
      std::erase_if(c.samples, [&](const ChunkSample& s) { return s.idx >= std::stoull(keep); });
    store_chunks(db, chunks);
    db.exec("DELETE FROM commands WHERE idx >= " + keep);
    db.exec("DELETE FROM events WHERE idx >= " + keep);
    db.exec("DELETE FROM checkpoints WHERE seq > (SELECT count(*) FROM commands)");
    db.exec("DELETE FROM chain WHERE records > " + keep + " OR closed = 1");
  }
  const VerifyReport r = verify(path);
  EXPECT_TRUE(r.intact) << r.message;
  EXPECT_FALSE(r.closed);
}

}  // namespace
}  // namespace c3d::journal_test
