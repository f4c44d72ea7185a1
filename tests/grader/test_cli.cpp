// c3d-grade on the command line: the summary, --json, --junit, exit codes
// (0 ran, 1 with --require-correct, 2 bad exercise or usage), make-session,
// selftest, and no progress bar when stderr is not a terminal.
#include <gtest/gtest.h>

#include "grader_test_support.h"

namespace c3d::grader {
namespace {

namespace fs = std::filesystem;

std::string q(const fs::path& p) {
  std::string s = "'";  // (GCC 12 warns falsely about "'" + std::string)
  s += p.string();
  s += "'";
  return s;
}

fs::path curvature() { return test::exercises_dir() / "curvature"; }

TEST(GradeCli, GradesAFolderPrintsTheSummaryAndWritesJsonAndJunit) {
  test::TempDir dir;
  const auto r = test::run(test::c3d_grade() + " " + q(curvature() / "exercise.json") + " " + q(curvature() / "sessions") +
                           " --json " + dir.file("r.json") + " --junit " + dir.file("r.xml"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("curvature-wrong  0 / 15"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("this is the rectifying plane at P"), std::string::npos);
  EXPECT_EQ(r.err, "");  // no progress bar: stderr is not a terminal
  const auto j = nlohmann::json::parse(test::read_text(dir.file("r.json")));
  EXPECT_EQ(j["format"], "c3d-grade");
  ASSERT_EQ(j["sessions"].size(), 5u);
  EXPECT_EQ(j["sessions"][0]["student"], "curvature-correct");
  EXPECT_EQ(j["sessions"][0]["tasks"][0]["status"], "correct");
  EXPECT_EQ(j["sessions"][0]["tasks"][0]["trials"]["held"], 20);
  EXPECT_EQ(j["sessions"][0]["tasks"][0]["object"]["id"], "M");
  EXPECT_EQ(j["sessions"][0]["tasks"][0]["object"]["command"]["op"], "curvature_center");
  EXPECT_EQ(j["summary"]["correct"], 3);
  const std::string xml = test::read_text(dir.file("r.xml"));
  EXPECT_NE(xml.find("<testsuites name=\"curvature\" tests=\"15\" failures=\"12\" errors=\"0\">"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<failure type=\"static\""), std::string::npos);
}

TEST(GradeCli, TheSameInputGivesTheSameBytes) {
  test::TempDir dir;
  const std::string base = test::c3d_grade() + " " + q(curvature() / "exercise.json") + " " + q(curvature() / "sessions");
  ASSERT_EQ(test::run(base + " --threads 1 --quiet --json " + dir.file("a.json")).exit_code, 0);
  ASSERT_EQ(test::run(base + " --threads 2 --quiet --json " + dir.file("b.json")).exit_code, 0);
  EXPECT_EQ(test::read_text(dir.file("a.json")), test::read_text(dir.file("b.json")));
}

TEST(GradeCli, RequireCorrectExitsOneUnlessEveryTaskIsCorrect) {
  const std::string ex = q(curvature() / "exercise.json");
  EXPECT_EQ(test::run(test::c3d_grade() + " " + ex + " " + q(curvature() / "sessions" / "correct.jsonl") + " --require-correct").exit_code, 0);
  EXPECT_EQ(test::run(test::c3d_grade() + " " + ex + " " + q(curvature() / "sessions") + " --require-correct").exit_code, 1);
}

TEST(GradeCli, BadExerciseOrUsageExitsTwoWithTheProblem) {
  test::TempDir dir;
  test::write_text(dir.file("bad.json"), R"({"exercise": "x", "tasks": []})");
  auto r = test::run(test::c3d_grade() + " " + dir.file("bad.json") + " " + q(curvature() / "sessions"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("tasks: expected a non-empty list of tasks"), std::string::npos) << r.err;
  r = test::run(test::c3d_grade() + " " + q(curvature() / "exercise.json") + " " + dir.file("nope.jsonl"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no such file or folder"), std::string::npos) << r.err;
  EXPECT_EQ(test::run(test::c3d_grade() + " " + q(curvature() / "exercise.json")).exit_code, 2);
  EXPECT_EQ(test::run(test::c3d_grade() + " --frobnicate").exit_code, 2);
}

TEST(GradeCli, ABrokenSessionIsReportedAndTheOthersGraded) {
  test::TempDir dir;
  test::write_text(dir.file("broken.jsonl"), "{\"format\": \"c3d-session\", \"version\": 1}\n{\"t\": 1, \"command\": 5}\n");
  const auto r = test::run(test::c3d_grade() + " " + q(curvature() / "exercise.json") + " " + dir.file("broken.jsonl") + " " +
                           q(curvature() / "sessions" / "correct.jsonl"));
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("broken  0 / 15"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("NOT GRADED: line 2"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("curvature-correct  15 / 15"), std::string::npos) << r.out;
}

TEST(GradeCli, MakeSessionWritesACommandSessionThatReplaysWithItsHashes) {
  test::TempDir dir;
  test::write_text(dir.file("answer.jsonl"), "{\"op\": \"curvature_center\", \"id\": \"M\", \"curve\": \"c\", \"point\": \"P\"}\n");
  auto r = test::run(test::c3d_grade() + " make-session " + q(curvature() / "exercise.json") + " " + dir.file("answer.jsonl") +
                     " --student zoe -o " + dir.file("zoe.sqlite"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = test::run(std::string(C3D_BINARY) + " replay --verify --hash " + dir.file("zoe.sqlite"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  r = test::run(test::c3d_grade() + " " + q(curvature() / "exercise.json") + " " + dir.file("zoe.sqlite"));
  EXPECT_NE(r.out.find("zoe  5 / 15"), std::string::npos) << r.out;
  test::write_text(dir.file("bad.jsonl"), "{\"op\": \"curvature_center\", \"curve\": \"nope\", \"point\": \"P\"}\n");
  r = test::run(test::c3d_grade() + " make-session " + q(curvature() / "exercise.json") + " " + dir.file("bad.jsonl") +
                " --student x -o " + dir.file("x.jsonl"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("nope"), std::string::npos) << r.err;
}

TEST(GradeCli, SelftestPassesForAGoodExerciseAndFailsWhenNothingVaries) {
  test::TempDir dir;
  auto r = test::run(test::c3d_grade() + " selftest " + q(curvature() / "exercise.json") + " --dir " + dir.file("st"));
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("ok    performed: 'centre of curvature at P' is correct"), std::string::npos) << r.out;
  auto doc = nlohmann::json::parse(test::read_text(curvature() / "exercise.json"));
  doc["vary"] = nlohmann::json::array();
  test::write_text(dir.file("novary.json"), doc.dump());
  r = test::run(test::c3d_grade() + " selftest " + dir.file("novary.json") + " --dir " + dir.file("st2"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("FAIL  placed: 'centre of curvature at P' is correct, expected static"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace c3d::grader
