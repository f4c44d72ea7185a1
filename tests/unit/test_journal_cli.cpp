// `c3d journal export|import|info|verify`, as a user runs them.
#include <gtest/gtest.h>

#include "c3d/core/journal/sqlite_journal.h"
#include "journal_test_support.h"
#include "test_helpers.h"

namespace c3d::journal_test {
namespace {

using c3d::test::run_c3d;
using c3d::test::shell_quote;

const std::string kFixture = std::string(C3D_SOURCE_DIR) + "/recordings/fixtures/session_v1";

TEST(JournalCli, ExportImportExportIsByteIdentical) {
  c3d::test::TempDir dir;
  const std::string a = (dir.path() / "a.jsonl").string(), b = (dir.path() / "b.sqlite").string();
  const auto exp = run_c3d("journal export " + shell_quote(kFixture + ".sqlite"), dir);
  ASSERT_EQ(exp.exit_code, 0) << exp.err;
  EXPECT_EQ(exp.out, read_file(kFixture + ".jsonl"));
  write_file(a, exp.out);
  const auto imp = run_c3d("journal import " + shell_quote(a) + " " + shell_quote(b), dir);
  ASSERT_EQ(imp.exit_code, 0) << imp.err;
  const auto again = run_c3d("journal export " + shell_quote(b), dir);
  EXPECT_EQ(again.out, exp.out);
  // Never over an existing journal.
  const auto twice = run_c3d("journal import " + shell_quote(a) + " " + shell_quote(b), dir);
  EXPECT_EQ(twice.exit_code, 1);
  EXPECT_NE(twice.err.find("already exists"), std::string::npos) << twice.err;
}

TEST(JournalCli, InfoDescribesTheSession) {
  c3d::test::TempDir dir;
  const auto r = run_c3d("journal info " + shell_quote(kFixture + ".sqlite"), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* line : {"records: 227 (samples 216, commands 9, other 2; checkpoints 1)",
                           "users: 2 (0, 1)", "devices: 6", "120.0 Hz", "commands: 9 (undo 2, redo 1)",
                           "duration: 0.299 s", "integrity: SQLite ok; chain sha-256: intact"})
    EXPECT_NE(r.out.find(line), std::string::npos) << line << "\n" << r.out;
  const auto j = run_c3d("journal info " + shell_quote(kFixture + ".jsonl"), dir);
  EXPECT_EQ(j.exit_code, 0) << j.err;
  EXPECT_NE(j.out.find("no digest chain"), std::string::npos) << j.out;
}

TEST(JournalCli, VerifyNamesTheFirstBadRecord) {
  c3d::test::TempDir dir;
  const std::string copy = (dir.path() / "copy.sqlite").string();
  fs::copy_file(kFixture + ".sqlite", copy);
  EXPECT_EQ(run_c3d("journal verify " + shell_quote(copy), dir).exit_code, 0);
  RawDb(copy).exec("UPDATE commands SET command = '{\"op\":\"redo\"}' WHERE seq = 6");
  const auto r = run_c3d("journal verify " + shell_quote(copy), dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("record 150 (command 6"), std::string::npos) << r.err;
  const auto j = run_c3d("journal verify " + shell_quote(kFixture + ".jsonl"), dir);
  EXPECT_EQ(j.exit_code, 3);
}

TEST(JournalCli, KeyedJournals) {
  c3d::test::TempDir dir;
  const std::string j = (dir.path() / "k.sqlite").string();
  const std::string key_file = dir.write("key", "s3cret\n");
  ASSERT_EQ(run_c3d("journal import " + shell_quote(kFixture + ".jsonl") + " " + shell_quote(j) +
                        " --key-file " + shell_quote(key_file),
                    dir)
                .exit_code,
            0);
  EXPECT_EQ(run_c3d("journal verify " + shell_quote(j) + " --key s3cret", dir).exit_code, 0);
  EXPECT_EQ(run_c3d("journal verify " + shell_quote(j), dir).exit_code, 3);
  const auto wrong = run_c3d("journal verify " + shell_quote(j) + " --key guess", dir);
  EXPECT_EQ(wrong.exit_code, 1);
  EXPECT_NE(wrong.err.find("header"), std::string::npos) << wrong.err;
}

TEST(JournalCli, ImportMakesCheckpointsThatReplaySeeksThrough) {
  c3d::test::TempDir dir;
  // 130 commands typed by hand: no checkpoints, no hashes.
  std::string text = "{\"format\":\"c3d-session\",\"version\":1}\n";
  for (int i = 1; i <= 130; ++i) {
    std::string line = "{\"t\":" + std::to_string(i) + ",\"command\":";
    line += i <= 3 ? "{\"op\":\"point\",\"id\":\"P" + std::to_string(i) + "\",\"at\":[" + std::to_string(i) + ",0,0]}"
                   : "{\"op\":\"move\",\"id\":\"P" + std::to_string(i % 3 + 1) + "\",\"to\":[" +
                         std::to_string(i) + ",1,0]}";
    text += line + "}\n";
  }
  const std::string jsonl = dir.write("typed.jsonl", text);
  const std::string j = (dir.path() / "typed.sqlite").string();
  const auto imp = run_c3d("journal import " + shell_quote(jsonl) + " " + shell_quote(j), dir);
  ASSERT_EQ(imp.exit_code, 0) << imp.err;
  EXPECT_NE(imp.err.find("130 records, 2 checkpoints (2 made)"), std::string::npos) << imp.err;
  EXPECT_EQ(journal::SqliteJournalReader(j).checkpoint_seqs(), (std::vector<int64_t>{64, 128}));
  EXPECT_EQ(run_c3d("journal verify " + shell_quote(j), dir).exit_code, 0);
  // Seeking through them gives what a full replay of the typed file gives.
  for (const char* until : {"--until-seq 100", "--until 129.5", ""}) {
    const auto seek = run_c3d("replay " + shell_quote(j) + " --hash " + until, dir);
    const auto full = run_c3d("replay " + shell_quote(jsonl) + " --hash " + until, dir);
    ASSERT_EQ(seek.exit_code, 0) << seek.err;
    EXPECT_EQ(seek.err, "");
    EXPECT_EQ(seek.out, full.out) << until;
  }
  const std::string none = (dir.path() / "none.sqlite").string();
  const auto imp0 = run_c3d("journal import " + shell_quote(jsonl) + " " + shell_quote(none) +
                                " --checkpoint-every 0", dir);
  ASSERT_EQ(imp0.exit_code, 0) << imp0.err;
  EXPECT_TRUE(journal::SqliteJournalReader(none).checkpoint_seqs().empty());
}

TEST(JournalCli, BadFilesGiveALineAndExitOne) {
  c3d::test::TempDir dir;
  const std::string bad = dir.write("bad.jsonl", "{\"format\":\"c3d-session\",\"version\":1}\n{\"t\":1,\"sample\":{}}\n");
  const auto r = run_c3d("journal import " + shell_quote(bad) + " " +
                             shell_quote((dir.path() / "out.sqlite").string()),
                         dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("bad.jsonl:2: the sample has no \"device\" name"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir.path() / "out.sqlite"));
  const std::string garbage = dir.write("garbage.sqlite", std::string("SQLite format 3\0garbage", 23));
  const auto g = run_c3d("journal info " + shell_quote(garbage), dir);
  EXPECT_EQ(g.exit_code, 1);
  EXPECT_NE(g.err.find("garbage.sqlite: "), std::string::npos) << g.err;
}

}  // namespace
}  // namespace c3d::journal_test
