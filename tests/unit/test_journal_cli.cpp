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
