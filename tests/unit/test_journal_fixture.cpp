// The version-1 fixtures (recordings/fixtures/): this and every later build
// reads them, with the same records, digests and export.
#include <gtest/gtest.h>

#include <sstream>

#include "c3d/core/journal/journal_copy.h"
#include "c3d/core/journal/journal_verify.h"
#include "c3d/core/journal/session_jsonl.h"
#include "c3d/core/journal/session_summary.h"
#include "c3d/core/journal/sqlite_journal.h"
#include "journal_test_support.h"

namespace c3d::journal_test {
namespace {

using namespace c3d::journal;

const std::string kDir = std::string(C3D_SOURCE_DIR) + "/recordings/fixtures/";

std::string export_text(const JournalReader& r) {
  std::ostringstream out;
  write_session_jsonl(r, out);
  return out.str();
}

TEST(JournalFixtureV1, SqliteReadsWithTheRecordedContent) {
  SqliteJournalReader r(kDir + "session_v1.sqlite");
  EXPECT_EQ(r.header().version, 1);
  EXPECT_EQ(r.header().fields["student"], "fixture");
  EXPECT_EQ(r.header().fields["exercise"], "journal-v1");
  EXPECT_EQ(r.record_count(), 227u);
  const SessionSummary s = summarize_session(r);
  EXPECT_EQ(s.samples, 216u);
  EXPECT_EQ(s.commands, 9u);
  EXPECT_EQ(s.undos, 2u);
  EXPECT_EQ(s.redos, 1u);
  EXPECT_EQ(s.events_by_key.at("selection"), 1u);
  EXPECT_EQ(s.events_by_key.at("menu"), 1u);
  EXPECT_EQ(s.devices.size(), 6u);
  EXPECT_EQ(s.users, (std::vector<int64_t>{0, 1}));
  EXPECT_EQ(r.checkpoint_seqs(), std::vector<int64_t>{4});
  EXPECT_EQ(r.checkpoint_at_or_before(9)->hash,
            "cbafcb5ab6c24c5347420acaf10567aee4280ce45246d4d87942843e052ccd81");
  // A float pose and a double pose, bit for bit.
  const SessionData d = read_all(r);
  const auto& pen0 = std::get<Sample>(d.records[184]);
  EXPECT_EQ(pen0.device, "pen0");
  EXPECT_EQ(pen0.t, 0.241916657);
  EXPECT_EQ(pen0.pos.z(), 0.20000000298023224);
  const auto& pen1 = std::get<Sample>(d.records[187]);
  EXPECT_EQ(pen1.pos.x(), 0.498909322712489);
  const auto& last = std::get<CommandRecord>(d.records.back());
  EXPECT_EQ(last.seq, 9);
  EXPECT_EQ(last.command.dump(), R"({"op":"undo"})");
  EXPECT_EQ(last.hash, "0a1e2d746cddf40ad62cf58c206208b691bfef3d5a605050ecda3e06d35af232");
  const VerifyReport v = verify_journal(r);
  EXPECT_TRUE(v.intact && v.closed) << v.message;
  EXPECT_EQ(r.integrity_check(), "ok");
}

TEST(JournalFixtureV1, SqliteExportsTheJsonLinesFixtureByteForByte) {
  EXPECT_EQ(export_text(SqliteJournalReader(kDir + "session_v1.sqlite")),
            read_file(kDir + "session_v1.jsonl"));
}

TEST(JournalFixtureV1, JsonLinesReadsTheSameRecords) {
  const SessionData a = read_all(SqliteJournalReader(kDir + "session_v1.sqlite"));
  const SessionData b = read_all(JsonlSessionReader(kDir + "session_v1.jsonl"));
  EXPECT_EQ(a.header.fields.dump(), b.header.fields.dump());
  ASSERT_EQ(a.records.size(), b.records.size());
  for (std::size_t i = 0; i < a.records.size(); ++i)
    EXPECT_TRUE(same_record(a.records[i], b.records[i])) << "record " << i;
  ASSERT_EQ(b.checkpoints.size(), 1u);
  EXPECT_EQ(a.checkpoints[0].state, b.checkpoints[0].state);
}

TEST(JournalFixtureV1, ImportGivesTheSameChain) {
  TempDir dir;
  {
    JsonlSessionReader in(kDir + "session_v1.jsonl");
    SqliteJournalWriter out(dir.file("again.sqlite"));
    copy_journal(in, out);
  }
  SqliteJournalReader a(kDir + "session_v1.sqlite"), b(dir.file("again.sqlite"));
  EXPECT_EQ(a.header_digest(), b.header_digest());
  EXPECT_EQ(a.chain_marks().back().digest, b.chain_marks().back().digest);
  EXPECT_EQ(export_text(b), read_file(kDir + "session_v1.jsonl"));
}

}  // namespace
}  // namespace c3d::journal_test
