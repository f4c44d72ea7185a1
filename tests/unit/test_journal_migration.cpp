// Old schema versions are migrated at open (rosbag2's backward-compatibility
// tests): the version-1 fixture and a version-1 journal made here (samples in
// version 1's self-contained chunks, of live commit sizes, floats and
// doubles) read with the same records and digests as the current version, a
// reader never changes the file, and an import writes the current version.
#include <gtest/gtest.h>

#include <sstream>

#include "c3d/core/journal/journal_copy.h"
#include "c3d/core/journal/journal_verify.h"
#include "c3d/core/journal/session_jsonl.h"
#include "c3d/core/journal/sqlite_journal.h"
#include "journal/sqlite_sample_codec.h"
#include "journal/sqlite_schema.h"
#include "journal_test_support.h"

namespace c3d::journal_test {
namespace {

using namespace c3d::journal;

const std::string kFixture = std::string(C3D_SOURCE_DIR) + "/recordings/fixtures/session_v1.sqlite";

std::string export_text(const JournalReader& r) {
  std::ostringstream out;
  write_session_jsonl(r, out);
  return out.str();
}

int64_t schema_version_of(const std::string& path) {
  RawDb db(path);
  return std::stoll(db.query("SELECT version FROM schema_version")[0][0]);
}

/// Rewrites a current journal into the layout of schema version 1: the
/// sample chunks as version 1 coded them (self-contained, one per row of
/// the same records), the version table saying 1.
void downgrade_to_v1(const std::string& path) {
  RawDb db(path);
  const auto chunks = load_chunks(db);
  db.exec("BEGIN");
  db.exec("DROP TABLE sample_chunks");
  db.exec("CREATE TABLE sample_chunks (first_idx INTEGER PRIMARY KEY, last_idx INTEGER NOT NULL, "
          "count INTEGER NOT NULL, data BLOB NOT NULL)");
  for (const auto& c : chunks) {
    sqlite::ChunkEncoder e;
    for (const auto& s : c.samples) {
      Sample x;
      x.t = s.t;
      x.pos = Vec3(s.pose[0], s.pose[1], s.pose[2]);
      x.rot = {s.pose[3], s.pose[4], s.pose[5], s.pose[6]};
      x.buttons = s.buttons;
      e.add(s.idx, s.device, x, s.tag.data());
    }
    db.exec_blob("INSERT INTO sample_chunks VALUES (" + std::to_string(e.first_idx()) + ", " +
                     std::to_string(e.last_idx()) + ", " + std::to_string(e.count()) + ", ?1)",
                 e.data());
  }
  db.exec("UPDATE schema_version SET version = 1");
  db.exec("COMMIT");
}

TEST(JournalMigration, CurrentSchemaIsVersion2AndTheInterchangeStaysVersion1) {
  EXPECT_EQ(sqlite::kSchemaVersion, 2);
  EXPECT_EQ(kFormatVersion, 1);
  TempDir dir;
  write_sqlite(dir.file("j.sqlite"), make_session(0.5));
  EXPECT_EQ(schema_version_of(dir.file("j.sqlite")), 2);
  EXPECT_EQ(SqliteJournalReader(dir.file("j.sqlite")).header().version, 1);
}

TEST(JournalMigration, TheVersion1FixtureIsMigratedAtOpenWithoutChangingTheFile) {
  ASSERT_EQ(schema_version_of(kFixture), 1);
  const std::string before = read_file(kFixture);
  {
    SqliteJournalReader r(kFixture);
    EXPECT_EQ(r.record_count(), 227u);
    const VerifyReport v = verify_journal(r);
    EXPECT_TRUE(v.intact && v.closed) << v.message;
    EXPECT_EQ(r.integrity_check(), "ok");
    // Reading from the middle (the chunk query of version 2 on migrated rows).
    std::size_t n = 0;
    r.for_each(150, [&](std::size_t i, const Record&) {
      EXPECT_EQ(i, 150 + n);
      ++n;
      return true;
    });
    EXPECT_EQ(n, 227u - 150u);
  }
  EXPECT_EQ(read_file(kFixture), before) << "a reader changed the file";
  EXPECT_EQ(schema_version_of(kFixture), 1);
}

TEST(JournalMigration, TheVersion2FixtureReadsAsTheVersion1OneDoes) {
  const std::string v2 = std::string(C3D_SOURCE_DIR) + "/recordings/fixtures/session_v2.sqlite";
  ASSERT_EQ(schema_version_of(v2), 2);
  SqliteJournalReader a(kFixture), b(v2);
  EXPECT_EQ(export_text(b), read_file(std::string(C3D_SOURCE_DIR) + "/recordings/fixtures/session_v1.jsonl"));
  EXPECT_EQ(a.header_digest(), b.header_digest());
  EXPECT_EQ(a.chain_marks().back().digest, b.chain_marks().back().digest);
  const VerifyReport v = verify_journal(b);
  EXPECT_TRUE(v.intact && v.closed) << v.message;
}

TEST(JournalMigration, ImportOfTheVersion1FixtureWritesVersion2WithTheSameChainAndExport) {
  TempDir dir;
  {
    SqliteJournalReader in(kFixture);
    SqliteJournalWriter out(dir.file("v2.sqlite"));
    copy_journal(in, out);
  }
  EXPECT_EQ(schema_version_of(dir.file("v2.sqlite")), 2);
  SqliteJournalReader a(kFixture), b(dir.file("v2.sqlite"));
  EXPECT_EQ(a.header_digest(), b.header_digest());
  EXPECT_EQ(a.chain_marks().back().digest, b.chain_marks().back().digest);
  EXPECT_EQ(export_text(b), export_text(a));
}

TEST(JournalMigration, AVersion1JournalOfLiveCommitsReadsTheSameAsVersion2) {
  TempDir dir;
  for (const bool floats : {true, false}) {
    const SessionData s = make_session(3, 3, floats);  // 3,240 samples, commands, events
    const std::string v2 = dir.file(floats ? "f2.sqlite" : "d2.sqlite");
    const std::string v1 = dir.file(floats ? "f1.sqlite" : "d1.sqlite");
    write_sqlite(v2, s, 22);  // live commits
    write_file(v1, read_file(v2));
    downgrade_to_v1(v1);
    ASSERT_EQ(schema_version_of(v1), 1);
    SqliteJournalReader old(v1), cur(v2);
    EXPECT_EQ(export_text(old), export_text(cur));
    const VerifyReport v = verify_journal(old);
    EXPECT_TRUE(v.intact && v.closed) << v.message;
    const SessionData back = read_all(old);
    ASSERT_EQ(back.records.size(), s.records.size());
    for (std::size_t i = 0; i < s.records.size(); ++i)
      ASSERT_TRUE(same_record(back.records[i], s.records[i])) << "record " << i;
    // Version 2's streams take less room than version 1's chunks.
    RawDb a(v1), b(v2);
    const auto bytes = [](RawDb& db) {
      return std::stoull(db.query("SELECT sum(length(data)) FROM sample_chunks")[0][0]);
    };
    EXPECT_LT(bytes(b), bytes(a)) << (floats ? "floats" : "doubles");
  }
}

TEST(JournalMigration, AFileOfANewerOrUnknownVersionIsRefusedWithASentence) {
  TempDir dir;
  write_sqlite(dir.file("j.sqlite"), make_session(0.2));
  RawDb(dir.file("j.sqlite")).exec("UPDATE schema_version SET version = 3");
  try {
    SqliteJournalReader r(dir.file("j.sqlite"));
    ADD_FAILURE() << "accepted";
  } catch (const JournalError& e) {
    EXPECT_NE(std::string(e.what()).find("schema version 3, newer than this build of c3d reads (2)"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace c3d::journal_test
