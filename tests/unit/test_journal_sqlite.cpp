// The SQLite journal: what is written reads back bit for bit, in order, from
// any record; its API refuses what session.md does not allow; the file is
// one self-contained SQLite file once closed.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "c3d/core/journal/journal_verify.h"
#include "c3d/core/journal/sqlite_journal.h"
#include "journal_test_support.h"

namespace c3d::journal_test {
namespace {

using namespace c3d::journal;

TEST(JournalSqlite, WritesAndReadsBackEveryRecordBitForBit) {
  TempDir dir;
  SessionData s = make_session(3.0, 3, /*float_values=*/false);
  s.checkpoints.push_back({3, std::string("state\0with\xff bytes", 17), std::string(64, 'c')});
  s.checkpoints.push_back({7, "another", std::string(64, 'd')});
  write_sqlite(dir.file("j.sqlite"), s);

  SqliteJournalReader r(dir.file("j.sqlite"));
  EXPECT_EQ(r.header().fields.dump(), s.header.fields.dump());
  EXPECT_EQ(r.header().version, kFormatVersion);
  ASSERT_EQ(r.record_count(), s.records.size());
  const SessionData back = read_all(r);
  ASSERT_EQ(back.records.size(), s.records.size());
  for (std::size_t i = 0; i < s.records.size(); ++i)
    ASSERT_TRUE(same_record(back.records[i], s.records[i])) << "record " << i;
  ASSERT_EQ(back.checkpoints.size(), 2u);
  EXPECT_EQ(back.checkpoints[0].state, s.checkpoints[0].state);
  EXPECT_EQ(back.checkpoints[1].seq, 7);
  EXPECT_EQ(r.checkpoint_at_or_before(6)->seq, 3);
  EXPECT_FALSE(r.checkpoint_at_or_before(2).has_value());
  EXPECT_EQ(r.digest_algorithm(), "sha-256");
  EXPECT_EQ(r.integrity_check(), "ok");
  EXPECT_TRUE(verify_journal(r).intact);
  // Closed: a single file, no WAL left beside it.
  EXPECT_FALSE(fs::exists(dir.file("j.sqlite-wal")));
}

TEST(JournalSqlite, ForEachStartsAtAnyRecordAndStopsWhenAsked) {
  TempDir dir;
  const SessionData s = make_session(2.0);
  write_sqlite(dir.file("j.sqlite"), s, 97);  // chunks that end anywhere
  SqliteJournalReader r(dir.file("j.sqlite"));
  for (std::size_t first : {std::size_t{0}, std::size_t{1}, std::size_t{96}, std::size_t{97},
                            std::size_t{500}, s.records.size() - 1, s.records.size()}) {
    std::size_t expected = first, seen = 0;
    r.for_each(first, [&](std::size_t i, const Record& x) {
      EXPECT_EQ(i, expected++);
      EXPECT_TRUE(same_record(x, s.records[i])) << "record " << i;
      return ++seen < 50;
    });
    EXPECT_EQ(seen, std::min<std::size_t>(50, s.records.size() - first)) << "from " << first;
  }
}

TEST(JournalSqlite, FindsCommandsBySeq) {
  TempDir dir;
  const SessionData s = make_session(2.0);
  write_sqlite(dir.file("j.sqlite"), s);
  SqliteJournalReader r(dir.file("j.sqlite"));
  int64_t seq = 0;
  for (std::size_t i = 0; i < s.records.size(); ++i)
    if (std::holds_alternative<CommandRecord>(s.records[i])) {
      EXPECT_EQ(r.index_of_command(++seq), i);
    }
  EXPECT_GT(seq, 5);
  EXPECT_FALSE(r.index_of_command(seq + 1).has_value());
  EXPECT_FALSE(r.index_of_command(0).has_value());
}

TEST(JournalSqlite, KeepsFloatsDoublesNegativeZeroAndOddTimesExactly) {
  TempDir dir;
  SessionData s;
  const double odd[] = {0.1 + 0.2, 1e-300, 123456.789e3, std::nextafter(1.0, 2.0), 8.9e6,
                        1e7 + 0.5, -2.5};
  double t = 0;
  for (double v : odd) {
    Sample x = make_sample(t, "marker7", 1, false);
    x.pos = Vec3(v, -0.0, static_cast<double>(static_cast<float>(v)));
    x.rot = {-0.0, 1.0, 0.0, 0.0};
    x.buttons = int64_t{1} << 40;
    x.t = t;
    s.records.push_back(x);
    t = v > t ? v : t + 1;  // raw (non-nanosecond) times too
  }
  write_sqlite(dir.file("j.sqlite"), s, 3);
  const SessionData back = read_all(SqliteJournalReader(dir.file("j.sqlite")));
  ASSERT_EQ(back.records.size(), s.records.size());
  for (std::size_t i = 0; i < s.records.size(); ++i)
    EXPECT_TRUE(same_record(back.records[i], s.records[i])) << "record " << i;
}

// Regression: a float test by (double)(float)x round trip is not trusted
// (GCC 12.2 -O2 was seen to fold it away); the codec decides on the bits.
TEST(JournalSqlite, StoresExactlyTheFloatsAsFloats) {
  TempDir dir;
  const double floats[] = {0.1f, -3.5f, 1e-40f /* subnormal */, 1.4e-45f /* smallest */,
                           3.4028234663852886e38 /* FLT_MAX */, 0x1p-149, -0x1.8p-140, 0.0, -0.0};
  const double doubles[] = {0.1, 0x1p-150, 0x1.000001p-140, 3.4028235677973366e38, 1e-300,
                            0x1.0000001p0, 1e39};
  // One device each: no sample is stored as a difference from another.
  SessionData s;
  int device = 0;
  for (double v : floats) {
    Sample x = make_sample(0, numbered("marker", device++), 0, true);
    x.pos = Vec3(v, v, v);
    x.rot = {1, 0, 0, 0};
    x.buttons = 0;
    s.records.push_back(x);
  }
  for (double v : doubles) {
    Sample x = make_sample(0, numbered("marker", device++), 0, true);
    x.pos = Vec3(v, 0, 0);
    x.rot = {1, 0, 0, 0};
    x.buttons = 0;
    s.records.push_back(x);
  }
  write_sqlite(dir.file("j.sqlite"), s);
  const SessionData back = read_all(SqliteJournalReader(dir.file("j.sqlite")));
  for (std::size_t i = 0; i < s.records.size(); ++i)
    EXPECT_TRUE(same_record(back.records[i], s.records[i])) << "record " << i;
  // A value that is exactly a float is coded in 32 bits, one that is not in
  // 64: a sample of three such values takes at least 10 bytes more when each
  // is nudged off the float by one double ulp (3 x 29 more bits, less the
  // 8 bits that say which values are doubles).
  auto coded_bytes = [](double v) {
    sqlite::SampleStreamEncoder e;
    Sample x;
    x.device = "pen0";
    x.pos = Vec3(v, v, v);
    const unsigned char tag[4] = {};
    e.add(0, 1, x, tag);
    return e.finish().size();
  };
  for (double v : floats) {
    if (v == 0) continue;
    EXPECT_GE(coded_bytes(std::nextafter(v, 1e300)), coded_bytes(v) + 10) << v;
  }
}

TEST(JournalSqlite, StoresSuccessiveSamplesOfADeviceAsDifferences) {
  TempDir dir;
  SessionData s;
  for (int i = 0; i < 200; ++i) {
    Sample x = make_sample(i / 120.0, "pen0", 0, true);
    if (i % 50 == 7) x.pos.x() = 0.1 * i;  // a double among floats: a raw sample
    if (i % 50 == 9) x.rot = {-x.rot[0], -x.rot[1], -x.rot[2], -x.rot[3]};  // a jump in every sign
    s.records.push_back(x);
  }
  write_sqlite(dir.file("j.sqlite"), s, 1000);
  const SessionData back = read_all(SqliteJournalReader(dir.file("j.sqlite")));
  for (std::size_t i = 0; i < s.records.size(); ++i)
    ASSERT_TRUE(same_record(back.records[i], s.records[i])) << "record " << i;
  RawDb raw(dir.file("j.sqlite"));
  EXPECT_LT(std::stoul(raw.query("SELECT length(data) FROM sample_chunks")[0][0]), 200u * 30);
}

TEST(JournalSqlite, StoresMinusZeroTimeAsZero) {
  TempDir dir;
  SessionData s;
  s.records.push_back(make_sample(-0.0, "pen0", 0, true));
  s.records.push_back(CommandRecord{-0.0, 1, 0, {{"op", "undo"}}, std::nullopt});
  write_sqlite(dir.file("j.sqlite"), s);
  SqliteJournalReader r(dir.file("j.sqlite"));
  r.for_each(0, [](std::size_t, const Record& x) {
    EXPECT_FALSE(std::signbit(time_of(x)));
    return true;
  });
  EXPECT_TRUE(verify_journal(r).intact);
}

TEST(JournalSqlite, NumbersCommandsWhenSeqIsZeroAndRefusesWrongSeq) {
  TempDir dir;
  SqliteJournalWriter w(dir.file("j.sqlite"));
  w.write_header({});
  w.append(CommandRecord{0.1, 0, 0, {{"op", "undo"}}, std::nullopt});
  w.append(CommandRecord{0.2, 2, 1, {{"op", "redo"}}, std::string(64, 'a')});
  EXPECT_THROW(w.append(CommandRecord{0.3, 5, 0, {{"op", "undo"}}, std::nullopt}), JournalError);
  // A refused record leaves the writer usable.
  w.append(CommandRecord{0.3, 3, 0, {{"op", "undo"}}, std::nullopt});
  EXPECT_EQ(w.command_count(), 3);
  w.close();
  SqliteJournalReader r(dir.file("j.sqlite"));
  EXPECT_EQ(r.index_of_command(1), 0u);
  EXPECT_EQ(r.index_of_command(3), 2u);
}

TEST(JournalSqlite, RefusesInvalidRecords) {
  TempDir dir;
  SqliteJournalWriter w(dir.file("j.sqlite"));
  EXPECT_THROW(w.append(make_sample(0, "pen0", 0, true)), JournalError);  // before the header
  w.write_header({});
  EXPECT_THROW(w.write_header({}), JournalError);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  auto bad = [&](auto edit) {
    Sample s = make_sample(1.0, "pen0", 0, true);
    edit(s);
    EXPECT_THROW(w.append(s), JournalError);
  };
  bad([&](Sample& s) { s.t = nan; });
  bad([&](Sample& s) { s.t = inf; });
  bad([&](Sample& s) { s.pos.y() = nan; });
  bad([&](Sample& s) { s.rot[2] = inf; });
  bad([&](Sample& s) { s.rot = {0, 0, 0, 0}; });
  bad([&](Sample& s) { s.rot = {1, 1, 0, 0}; });
  bad([&](Sample& s) { s.buttons = -1; });
  bad([&](Sample& s) { s.device = ""; });
  bad([&](Sample& s) { s.device = "pen0'); DROP TABLE commands; --"; });
  bad([&](Sample& s) { s.device = std::string(65, 'p'); });
  EXPECT_THROW(w.append(CommandRecord{1, 0, 0, nlohmann::ordered_json::array(), std::nullopt}),
               JournalError);
  EXPECT_THROW(w.append(CommandRecord{1, 0, -1, {{"op", "undo"}}, std::nullopt}), JournalError);
  EXPECT_THROW(w.append(CommandRecord{1, 0, 0, {{"op", "undo"}}, std::string("not a hash!")}),
               JournalError);
  EXPECT_THROW(w.append(CommandRecord{1, 0, 0, {{"op", std::string("\xff\xfe")}}, std::nullopt}),
               JournalError);
  EXPECT_THROW(w.append(EventRecord{1, "sample", {}}), JournalError);
  EXPECT_THROW(w.append(EventRecord{1, "a b", {}}), JournalError);
  EXPECT_THROW(w.append_checkpoint({1, "x", std::string(64, 'a')}), JournalError);  // no command 1
  // Nothing of that reached the journal, and the writer still works.
  w.append(make_sample(1.0, "pen0", 0, true));
  w.close();
  SqliteJournalReader r(dir.file("j.sqlite"));
  EXPECT_EQ(r.record_count(), 1u);
  EXPECT_TRUE(verify_journal(r).intact);
}

TEST(JournalSqlite, AcceptsNearlyUnitQuaternionsVerbatim) {
  TempDir dir;
  SessionData s;
  Sample x = make_sample(0, "pen0", 0, true);
  x.rot = {0.7071, 0.0, 0.7071, 0.0};  // norm 0.99998
  s.records.push_back(x);
  write_sqlite(dir.file("j.sqlite"), s);
  const auto back = read_all(SqliteJournalReader(dir.file("j.sqlite")));
  EXPECT_EQ(std::get<Sample>(back.records[0]).rot[0], 0.7071);
}

TEST(JournalSqlite, NeverOverwritesAFile) {
  TempDir dir;
  write_file(dir.file("j.sqlite"), "precious");
  EXPECT_THROW(SqliteJournalWriter(dir.file("j.sqlite")), JournalError);
  EXPECT_EQ(read_file(dir.file("j.sqlite")), "precious");
  write_file(dir.file("k.sqlite-wal"), "stale");
  EXPECT_THROW(SqliteJournalWriter(dir.file("k.sqlite")), JournalError);
}

TEST(JournalSqlite, ChecksCheckpointsBelongToStoredCommands) {
  TempDir dir;
  SqliteJournalWriter w(dir.file("j.sqlite"));
  w.write_header({});
  w.append(CommandRecord{0.1, 1, 0, {{"op", "undo"}}, std::nullopt});
  w.append_checkpoint({1, "s", std::string(64, 'a')});
  EXPECT_THROW(w.append_checkpoint({1, "s", std::string(64, 'a')}), JournalError);  // twice
  EXPECT_THROW(w.append_checkpoint({2, "s", std::string(64, 'a')}), JournalError);  // no command 2
  w.close();
  SqliteJournalReader r(dir.file("j.sqlite"));
  EXPECT_EQ(r.checkpoint_seqs(), std::vector<int64_t>{1});
  EXPECT_TRUE(verify_journal(r).intact);
}

TEST(JournalSqlite, KeyedChainNeedsItsKey) {
  TempDir dir;
  SqliteJournalOptions keyed;
  keyed.key = "teacher's secret";
  write_sqlite(dir.file("j.sqlite"), make_session(0.5), 100, keyed);
  SqliteJournalReader r(dir.file("j.sqlite"));
  EXPECT_EQ(r.digest_algorithm(), "hmac-sha-256");
  EXPECT_TRUE(verify_journal(r, {keyed.key}).intact);
  const VerifyReport none = verify_journal(r);
  EXPECT_FALSE(none.intact);
  EXPECT_TRUE(none.key_missing);
  const VerifyReport wrong = verify_journal(r, {std::string("guess")});
  EXPECT_FALSE(wrong.intact);
  EXPECT_EQ(wrong.first_bad_record, std::nullopt);  // the header already fails
  // An unkeyed journal does not pass for a keyed one.
  write_sqlite(dir.file("plain.sqlite"), make_session(0.5));
  EXPECT_FALSE(verify_journal(SqliteJournalReader(dir.file("plain.sqlite")), {keyed.key}).intact);
}

TEST(JournalSqlite, ReadsWhileItIsBeingWritten) {
  TempDir dir;
  const SessionData s = make_session(1.0);
  SqliteJournalWriter w(dir.file("j.sqlite"));
  w.write_header(s.header);
  for (std::size_t i = 0; i < 200; ++i) w.append(s.records[i]);
  w.flush();
  for (std::size_t i = 200; i < 300; ++i) w.append(s.records[i]);  // not committed
  SqliteJournalReader r(dir.file("j.sqlite"));
  EXPECT_EQ(r.record_count(), 200u);
  const VerifyReport rep = verify_journal(r);
  EXPECT_TRUE(rep.intact) << rep.message;
  EXPECT_FALSE(rep.closed);
}

}  // namespace
}  // namespace c3d::journal_test
