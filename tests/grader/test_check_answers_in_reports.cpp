// A student's self-checks (the journal's "check" events: the n-th check, and
// how many tasks it found done) in the process metrics, the JSON result, the
// report page and the gradebook: the count and each check's result.
#include <gtest/gtest.h>

#include <fstream>

#include "c3d/core/journal/session_jsonl.h"
#include "c3d/grader/gradebook.h"
#include "c3d/grader/html_report.h"
#include "c3d/grader/result_output.h"
#include "grader_test_support.h"

namespace c3d::grader {
namespace {

journal::EventRecord check_event(double t, int64_t n, int64_t done, int64_t total) {
  journal::EventRecord e;
  e.t = t;
  e.key = "check";
  e.data = {{"user", 0}, {"n", n}, {"graded", true}, {"done", done}, {"total", total}, {"tasks", nlohmann::ordered_json::array()}};
  return e;
}

class CheckAnswersTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // Given commands at 1 ... 6 s, the tangent at 7 s; then two checks: 1 of 3 done, then (after the circle) 2 of 3.
    session = test::make_session(dir, prep.exercise, "ann", {R"({"op": "tangent", "id": "t", "curve": "h", "point": "P"})"});
    journal::CommandRecord circle;
    circle.t = 8;
    circle.seq = 8;
    circle.command = nlohmann::ordered_json::parse(R"({"op":"curvature_circle","id":"k","curve":"h","point":"P"})");
    std::ofstream out(session, std::ios::app | std::ios::binary);
    out << journal::session_record_line(journal::Record(check_event(7.5, 1, 1, 3))) << "\n"
        << journal::session_record_line(journal::Record(circle)) << "\n"
        << journal::session_record_line(journal::Record(check_event(8.5, 2, 2, 3))) << "\n";
    out.close();
    result = grade_session(prep, session);
    ASSERT_TRUE(result.graded) << result.error;
  }
  test::TempDir dir;
  PreparedExercise prep = prepare_exercise(parse_exercise(test::helix_exercise_json()));
  std::string session;
  SessionResult result;
};

TEST_F(CheckAnswersTest, CountAndEachResultInTheMetricsAndTheJson) {
  ASSERT_EQ(result.process.users.size(), 1u);
  const auto& u = result.process.users[0];
  EXPECT_EQ(u.checks, 2u);
  ASSERT_EQ(u.check_answers.size(), 2u);
  EXPECT_EQ(u.check_answers[0].n, 1);
  EXPECT_EQ(u.check_answers[0].t, 7.5);
  EXPECT_TRUE(u.check_answers[0].graded);
  EXPECT_EQ(u.check_answers[0].done, 1);
  EXPECT_EQ(u.check_answers[0].total, 3);
  EXPECT_EQ(u.check_answers[1].n, 2);
  EXPECT_EQ(u.check_answers[1].done, 2);
  const auto j = session_to_json(result)["process"]["users"][0];
  EXPECT_EQ(j["checks"], 2);
  EXPECT_EQ(j["check_answers"].dump(),
            R"([{"n":1,"t":7.5,"graded":true,"done":1,"total":3},{"n":2,"t":8.5,"graded":true,"done":2,"total":3}])");
}

TEST_F(CheckAnswersTest, InTheReportPage) {
  ReportOptions options;
  options.pictures = false;
  write_html_report(dir.file("report"), prep, {result}, {}, options);
  const std::string page = test::read_text(dir.path() / "report" / (page_name("ann", 0) + ".html"));
  EXPECT_NE(page.find("<th>checks</th>"), std::string::npos);
  EXPECT_NE(page.find("<td class=\"checks\">2 (1: 1/3 done, 2: 2/3 done)</td>"), std::string::npos) << page;
}

TEST_F(CheckAnswersTest, InTheGradebookAndItsPage) {
  const std::string db = dir.file("book.sqlite");
  {
    Gradebook book(db);
    book.record(prep.exercise, {result});
    const auto overview = book.overview();
    ASSERT_EQ(overview.size(), 1u);
    ASSERT_TRUE(overview[0].process);
    const auto& checks = overview[0].process->checks;
    ASSERT_EQ(checks.size(), 2u);
    EXPECT_EQ(checks[0].n, 1);
    EXPECT_EQ(checks[0].t, 7.5);
    EXPECT_EQ(checks[0].done, 1);
    EXPECT_EQ(checks[0].total, 3);
    EXPECT_EQ(checks[1].n, 2);
    EXPECT_EQ(checks[1].done, 2);
    EXPECT_TRUE(checks[1].graded);
  }
  write_gradebook_report(db, dir.file("book"));
  const std::string page = test::read_text(dir.path() / "book" / "index.html");
  EXPECT_NE(page.find("0 PIP errors, 2 checks (1: 1/3 done, 2: 2/3 done)"), std::string::npos) << page;
}

TEST_F(CheckAnswersTest, ASessionWithoutChecksKeepsItsJson) {
  const std::string plain = test::make_session(dir, prep.exercise, "bob", {R"({"op": "tangent", "id": "t", "curve": "h", "point": "P"})"});
  const auto r = grade_session(prep, plain);
  ASSERT_TRUE(r.graded) << r.error;
  const auto j = session_to_json(r)["process"]["users"][0];
  EXPECT_EQ(j["checks"], 0);
  EXPECT_FALSE(j.contains("check_answers"));
}

}  // namespace
}  // namespace c3d::grader
