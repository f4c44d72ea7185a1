// `c3d replay SESSION` : prints the final construction like
// `c3d eval`; --verify exits 1 naming the first differing record; --until and
// --until-seq stop there; two processes print the same; usage errors exit 2.
#include <gtest/gtest.h>

#include <filesystem>

#include "c3d/core/journal/journal_open.h"
#include "c3d/core/journal/replay.h"
#include "replay_test_support.h"
#include "test_helpers.h"

namespace c3d {
namespace {

using test::MemoryJournal;
using test::ProcessResult;
using test::SessionRecorder;
using test::TempDir;
using test::run_c3d;
using test::shell_quote;

class ReplayCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    journal.session_header.fields["users"] = {{{"user", 0}, {"name", "test"}}};
    test::record_session(rec, 30, 99);
    path = dir.write("session.jsonl", test::to_jsonl(journal));
  }
  /// The construction after replaying in process (to the stop).
  std::string text_until(journal::ReplayOptions options) {
    Construction c;
    const auto r = journal::replay(journal, c, options);
    EXPECT_FALSE(r.divergence);
    return construction_to_text(c);
  }
  MemoryJournal journal;
  SessionRecorder rec{journal};
  TempDir dir;
  std::string path;
};

TEST_F(ReplayCliTest, PrintsTheFinalConstructionLikeEval) {
  const ProcessResult r = run_c3d("replay " + shell_quote(path), dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(r.out, construction_to_text(rec.construction()));
  // The same commands as a scene give the same output through `c3d eval`.
  std::string scene;
  for (const auto& record : journal.records)
    if (const auto* c = std::get_if<journal::CommandRecord>(&record)) scene += c->command.dump() + "\n";
  const ProcessResult e = run_c3d("eval " + shell_quote(dir.write("scene.jsonl", scene)), dir);
  EXPECT_EQ(e.exit_code, 0) << e.err;
  EXPECT_EQ(r.out, e.out);
}

TEST_F(ReplayCliTest, VerifyPassesOnAFaithfulSession) {
  const ProcessResult r = run_c3d("replay --verify " + shell_quote(path), dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, construction_to_text(rec.construction()));
  const ProcessResult h = run_c3d("replay --verify --hash " + shell_quote(path), dir);
  EXPECT_EQ(h.out, rec.hashes.back() + "\n");
}

TEST_F(ReplayCliTest, VerifyNamesTheFirstDifferingRecord) {
  const int64_t seq = 25;
  const std::string real = rec.hashes[seq - 1];
  journal.command(seq).hash = std::string(64, 'b');
  journal.command(seq + 2).hash = std::string(64, 'c');
  const std::string bad = dir.write("bad.jsonl", test::to_jsonl(journal));
  const ProcessResult r = run_c3d("replay --verify " + shell_quote(bad), dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.out, "");
  const auto index = *journal.index_of_command(seq);
  char t[32];
  std::snprintf(t, sizeof t, "%g", journal.command(seq).t);
  const std::string expected = bad + ": replay diverged at record " + std::to_string(index) +
                               " (seq 25, t " + t + "): expected hash " + std::string(64, 'b') +
                               ", got " + real + "; command: " + journal.command(seq).command.dump() +
                               "\n";
  EXPECT_EQ(r.err, expected);
  // Without --verify the hashes are not looked at.
  const ProcessResult plain = run_c3d("replay " + shell_quote(bad), dir);
  EXPECT_EQ(plain.exit_code, 0) << plain.err;
  EXPECT_EQ(plain.out, construction_to_text(rec.construction()));
}

TEST_F(ReplayCliTest, ARejectedCommandFailsWithTheKernelsMessage) {
  journal.command(22).command = {{"op", "line"}, {"id", "bad"}, {"through", {"A", "Nowhere"}}};
  const std::string bad = dir.write("rejected.jsonl", test::to_jsonl(journal));
  const ProcessResult r = run_c3d("replay " + shell_quote(bad), dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find(bad + ": replay diverged at record " +
                       std::to_string(*journal.index_of_command(22)) + " (seq 22, t "),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("the kernel rejected the command: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("Nowhere"), std::string::npos) << r.err;
}

TEST_F(ReplayCliTest, UntilAndUntilSeqStopThere) {
  for (int64_t n : {int64_t{3}, int64_t{21}, int64_t{28}}) {
    const ProcessResult r = run_c3d("replay --verify --until-seq " + std::to_string(n) + " " + shell_quote(path), dir);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out, text_until({.until_seq = n})) << n;
    const ProcessResult h = run_c3d("replay --hash --until-seq " + std::to_string(n) + " " + shell_quote(path), dir);
    EXPECT_EQ(h.out, rec.hashes[n - 1] + "\n") << n;
  }
  const double t = journal.command(24).t;
  const ProcessResult r = run_c3d("replay --hash --until " + std::to_string(t + 0.01) + " " + shell_quote(path), dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, rec.hashes[23] + "\n");
  const ProcessResult none = run_c3d("replay --until-seq 100000 " + shell_quote(path), dir);
  EXPECT_EQ(none.exit_code, 1);
  EXPECT_NE(none.err.find("there is no command with seq 100000"), std::string::npos) << none.err;
}

TEST_F(ReplayCliTest, TwoProcessesPrintTheSame) {
  const ProcessResult a = run_c3d("replay --verify " + shell_quote(path), dir);
  const ProcessResult b = run_c3d("replay --verify " + shell_quote(path), dir);
  EXPECT_EQ(a.exit_code, 0) << a.err;
  EXPECT_EQ(b.exit_code, 0) << b.err;
  EXPECT_EQ(a.out, b.out);
  EXPECT_FALSE(a.out.empty());
  const ProcessResult ha = run_c3d("replay --hash " + shell_quote(path), dir);
  const ProcessResult hb = run_c3d("replay --hash --until 1e9 " + shell_quote(path), dir);
  EXPECT_EQ(ha.out, hb.out);
  EXPECT_EQ(ha.out, state_hash(rec.construction()) + "\n");
}

TEST_F(ReplayCliTest, UsageErrorsExit2AndBadFilesExit1) {
  EXPECT_EQ(run_c3d("replay", dir).exit_code, 2);
  EXPECT_EQ(run_c3d("replay --bogus " + shell_quote(path), dir).exit_code, 2);
  EXPECT_EQ(run_c3d("replay --until abc " + shell_quote(path), dir).exit_code, 2);
  EXPECT_EQ(run_c3d("replay --until-seq 0 " + shell_quote(path), dir).exit_code, 2);
  EXPECT_EQ(run_c3d("replay --until nan " + shell_quote(path), dir).exit_code, 2);

  const ProcessResult missing = run_c3d("replay " + shell_quote((dir.path() / "nope.jsonl").string()), dir);
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("nope.jsonl: "), std::string::npos) << missing.err;
  const ProcessResult unknown = run_c3d("replay " + shell_quote(dir.write("x.txt", "hello\n")), dir);
  EXPECT_EQ(unknown.exit_code, 1);
  const ProcessResult not_session = run_c3d("replay " + shell_quote(dir.write("x.jsonl", "{\"op\":\"undo\"}\n")), dir);
  EXPECT_EQ(not_session.exit_code, 1);
  EXPECT_NE(not_session.err.find("x.jsonl: "), std::string::npos);
  const ProcessResult garbage = run_c3d("replay " + shell_quote(dir.write("g.jsonl", std::string("\x00\xff\xfe", 3))), dir);
  EXPECT_EQ(garbage.exit_code, 1);
  EXPECT_EQ(garbage.out, "");
}

TEST(ReplayCli, JsonlAndSqliteSessionsWithCheckpointsReplayAlike) {
  MemoryJournal journal;
  SessionRecorder rec{journal};
  test::record_session(rec, 40, 5, /*checkpoint_every=*/7);
  ASSERT_GE(journal.checkpoints.size(), 5u);
  TempDir dir;
  const std::string jsonl = dir.write("cp.jsonl", test::to_jsonl(journal));
  const std::string sqlite = (dir.path() / "cp.sqlite").string();
  test::write_sqlite(journal, sqlite);
  auto text_until = [&](std::optional<int64_t> seq) {
    Construction c;
    journal::replay(journal, c, journal::ReplayOptions{.until_seq = seq});
    return construction_to_text(c);
  };
  for (const std::string& path : {jsonl, sqlite}) {
    // In process, through the journal's own reader: the seek uses a checkpoint.
    const auto reader = journal::open_journal_reader(path);
    Construction c;
    const auto r = journal::replay(*reader, c, journal::ReplayOptions{.until_seq = 30, .seek = true});
    EXPECT_EQ(r.checkpoint_seq, journal.checkpoint_at_or_before(30)->seq) << path << r.checkpoint_error;
    EXPECT_EQ(state_hash(c), rec.hashes[29]) << path;

    const ProcessResult v = run_c3d("replay --verify " + shell_quote(path), dir);
    EXPECT_EQ(v.exit_code, 0) << path << ": " << v.err;
    EXPECT_EQ(v.out, construction_to_text(rec.construction())) << path;
    const ProcessResult plain = run_c3d("replay " + shell_quote(path), dir);
    EXPECT_EQ(plain.exit_code, 0) << plain.err;
    EXPECT_EQ(plain.err, "") << path;  // no checkpoint was refused
    EXPECT_EQ(plain.out, v.out) << path;
    for (int64_t n : {int64_t{10}, int64_t{30}, int64_t{36}}) {
      const ProcessResult u = run_c3d("replay --until-seq " + std::to_string(n) + " " + shell_quote(path), dir);
      EXPECT_EQ(u.exit_code, 0) << u.err;
      EXPECT_EQ(u.err, "");
      EXPECT_EQ(u.out, text_until(n)) << path << " until " << n;
    }
  }
}

TEST(ReplayCli, TheSampleSessionVerifies) {
  const auto sessions = std::filesystem::path(C3D_SOURCE_DIR) / "recordings" / "sessions";
  int found = 0;
  TempDir dir;
  for (const auto& entry : std::filesystem::directory_iterator(sessions)) {
    if (entry.path().extension() != ".jsonl") continue;
    ++found;
    const ProcessResult r = run_c3d("replay --verify " + shell_quote(entry.path().string()), dir);
    EXPECT_EQ(r.exit_code, 0) << entry.path() << ": " << r.err;
    EXPECT_FALSE(r.out.empty());
  }
  EXPECT_GE(found, 1);
}

}  // namespace
}  // namespace c3d
