// c3d-ar run signs what it records: with --key-file the journal's chain is
// HMAC-SHA256 under the class key and its header names the recorder, the
// place, the student and the start time, all under the chain; c3d-grade
// --key-file grades it, and refuses the same session re-imported without the
// key (exit 3 with --require-signed) while showing the two as copies.
#include <filesystem>
#include <fstream>

#include "ar_tool_support.h"
#include "desktop_key_script.h"
#include "c3d/core/journal/recording_provenance.h"
#include "c3d/core/journal/sqlite_journal.h"

namespace c3d::ar {
namespace {

namespace fs = std::filesystem;

const std::string kExercise = std::string(C3D_SOURCE_DIR) + "/recordings/ar/desk_line_exercise.json";
const std::string kKey = "5d41402abc4b2a76b9719d911017c592aaf8d1e2b1a0c3d4e5f60718293a4b5c";

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

class ArSignedSessions : public ::testing::Test {
 protected:
  ArSignedSessions() : dir(fs::temp_directory_path() / ("c3d_ar_signed_" + std::to_string(getpid()))) {
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::ofstream(dir / "class.key") << kKey << "\n";
    // A walk that never comes back to a cell: enough moving samples for the
    // copy detection to compare (it keeps one window of 8 samples in 4).
    test::KeyScript s;
    for (int i = 0; i < 160; ++i) s.key(i % 4 < 2 ? "right" : i % 4 == 2 ? "up" : "page_up");
    s.click();
    std::ofstream(dir / "keys.jsonl") << s.jsonl();
  }
  ~ArSignedSessions() override { fs::remove_all(dir); }
  test::ToolRun record(const std::string& name, const std::string& extra) {
    return test::run_tool(test::kArTool + " run --desktop --keys " + (dir / "keys.jsonl").string() + " --exercise " +
                          kExercise + " --student alice --place room-7 --start-time 2026-12-18T10:00:00Z " + extra +
                          " --record " + (dir / name).string());
  }
  test::ToolRun grade(const std::string& sessions, const std::string& extra) {
    return test::run_tool(std::string(C3D_GRADE_BINARY) + " " + kExercise + " " + sessions + " --key-file " +
                          (dir / "class.key").string() + " " + extra);
  }
  fs::path dir;
};

TEST_F(ArSignedSessions, ARecordingWithTheClassKeyIsSignedNamesItsProvenanceAndGrades) {
  const auto r = record("s.sqlite", "--key-file " + (dir / "class.key").string());
  ASSERT_EQ(r.code, 0) << r.out;
  const journal::SqliteJournalReader reader((dir / "s.sqlite").string());
  EXPECT_EQ(reader.digest_algorithm(), "hmac-sha-256");
  const auto p = journal::RecordingProvenance::from_header(reader.header());
  ASSERT_TRUE(p);
  EXPECT_EQ(p->recorder, journal::recorder_name("c3d-ar run"));
  EXPECT_EQ(p->place, "room-7");
  EXPECT_EQ(p->student, "alice");
  EXPECT_EQ(p->start_time, "2026-12-18T10:00:00Z");

  const auto verify = test::run_tool(std::string(C3D_BINARY) + " journal verify " + (dir / "s.sqlite").string() +
                                     " --key-file " + (dir / "class.key").string());
  EXPECT_EQ(verify.code, 0) << verify.out;
  const auto g = grade((dir / "s.sqlite").string(), "--require-signed");
  EXPECT_EQ(g.code, 0) << g.out;
  EXPECT_NE(g.out.find("signed: verified: signed with the class key by " + p->recorder + " at room-7"),
            std::string::npos)
      << g.out;
  EXPECT_NE(g.out.find("signatures: 1 of 1 session verified under the class key"), std::string::npos) << g.out;

  // The same keys, place and start time: the same bytes.
  ASSERT_EQ(record("again.sqlite", "--key-file " + (dir / "class.key").string()).code, 0);
  EXPECT_EQ(read_bytes(dir / "s.sqlite"), read_bytes(dir / "again.sqlite"));
}

TEST_F(ArSignedSessions, TheSessionReimportedWithoutTheKeyIsRefusedAndShownAsACopy) {
  ASSERT_EQ(record("s.sqlite", "--key-file " + (dir / "class.key").string()).code, 0);
  const std::string c3d = C3D_BINARY;
  ASSERT_EQ(test::run_tool(c3d + " journal export " + (dir / "s.sqlite").string() + " > " + (dir / "s.jsonl").string())
                .code,
            0);
  const auto imp = test::run_tool(c3d + " journal import " + (dir / "s.jsonl").string() + " " +
                                  (dir / "forged.sqlite").string());
  ASSERT_EQ(imp.code, 0) << imp.out;
  const auto g = grade((dir / "s.sqlite").string() + " " + (dir / "forged.sqlite").string(), "--require-signed");
  EXPECT_EQ(g.code, 3) << g.out;
  EXPECT_NE(g.out.find("NOT VERIFIED: not signed"), std::string::npos) << g.out;
  EXPECT_NE(g.out.find("copies: 1 pair"), std::string::npos) << g.out;
}

TEST_F(ArSignedSessions, WithoutAKeyTheJournalIsUnsignedButNamesItsProvenanceAndAMissingKeyFileIsAnError) {
  ASSERT_EQ(record("plain.sqlite", "").code, 0);
  const journal::SqliteJournalReader reader((dir / "plain.sqlite").string());
  EXPECT_EQ(reader.digest_algorithm(), "sha-256");
  EXPECT_TRUE(journal::RecordingProvenance::from_header(reader.header()));
  const auto g = grade((dir / "plain.sqlite").string(), "");
  EXPECT_EQ(g.code, 0) << g.out;
  EXPECT_NE(g.out.find("NOT VERIFIED: not signed"), std::string::npos) << g.out;

  // A key file's run without --start-time names no provenance: its journal
  // is the same bytes on every run, and no clock is read.
  ASSERT_EQ(test::run_tool(test::kArTool + " run --desktop --keys " + (dir / "keys.jsonl").string() + " --record " +
                           (dir / "untimed.sqlite").string())
                .code,
            0);
  EXPECT_FALSE(journal::RecordingProvenance::from_header(
      journal::SqliteJournalReader((dir / "untimed.sqlite").string()).header()));

  const auto missing = record("never.sqlite", "--key-file " + (dir / "no.key").string());
  EXPECT_NE(missing.code, 0);
  EXPECT_NE(missing.out.find("no.key"), std::string::npos) << missing.out;
  EXPECT_FALSE(fs::exists(dir / "never.sqlite"));
  EXPECT_FALSE(fs::exists(dir / "no.key"));  // never made: a new key would sign what no grader accepts
  const auto bad_time = test::run_tool(test::kArTool + " run --desktop --keys " + (dir / "keys.jsonl").string() +
                                       " --start-time yesterday --record " + (dir / "never.sqlite").string());
  EXPECT_NE(bad_time.code, 0);
  EXPECT_NE(bad_time.out.find("--start-time 'yesterday'"), std::string::npos) << bad_time.out;
}

}  // namespace
}  // namespace c3d::ar
