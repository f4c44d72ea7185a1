// Process metrics of a graded session: per user the activity (commands,
// undos, time on task), per task when the judged object was made and first
// right, the time on it and the commands in between; in the JSON results,
// the gradebook and the report; grade_journal on an open journal gives what
// grade_session gives for the file.
#include <gtest/gtest.h>

#include <sqlite3.h>

#include "c3d/core/journal/journal_open.h"
#include "c3d/grader/batch.h"
#include "c3d/grader/gradebook.h"
#include "c3d/grader/html_report.h"
#include "c3d/grader/result_output.h"
#include "grader_test_support.h"

namespace c3d::grader {
namespace {

double real(const std::string& db, const std::string& sql) {
  sqlite3* h = nullptr;
  sqlite3_open_v2(db.c_str(), &h, SQLITE_OPEN_READONLY, nullptr);
  sqlite3_stmt* s = nullptr;
  sqlite3_prepare_v2(h, sql.c_str(), -1, &s, nullptr);
  double v = -1;
  if (sqlite3_step(s) == SQLITE_ROW) v = sqlite3_column_type(s, 0) == SQLITE_NULL ? -2 : sqlite3_column_double(s, 0);
  sqlite3_finalize(s);
  sqlite3_close(h);
  return v;
}

class ProcessMetricsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // The six given commands at t = 1 ... 6 s, then one a second: the
    // tangent (7 s), undo (8 s), redo (9 s), the circle (10 s).
    session = test::make_session(dir, prep.exercise, "ann",
                                 {R"({"op": "tangent", "id": "t", "curve": "h", "point": "P"})", R"({"op": "undo"})",
                                  R"({"op": "redo"})",
                                  R"({"op": "curvature_circle", "id": "k", "curve": "h", "point": "P"})"});
    result = grade_session(prep, session);
    ASSERT_TRUE(result.graded) << result.error;
  }
  test::TempDir dir;
  PreparedExercise prep = prepare_exercise(parse_exercise(test::helix_exercise_json()));
  std::string session;
  SessionResult result;
};

TEST_F(ProcessMetricsTest, PerUserAndPerTaskFiguresOfACommandSession) {
  const ProcessMetrics& p = result.process;
  EXPECT_EQ(p.start, 7);
  ASSERT_EQ(p.users.size(), 1u);
  const auto& u = p.users[0];
  EXPECT_EQ(u.commands, 10u);
  EXPECT_EQ(u.creating, 8u);  // six given, the tangent and the circle
  EXPECT_EQ(u.undos, 1u);
  EXPECT_EQ(u.redos, 1u);
  EXPECT_EQ(u.time_on_task, 9);
  EXPECT_EQ(u.idle_time, 0);
  ASSERT_EQ(p.tasks.size(), 3u);
  // circle: made at 10 s, right from then, 3 s after the start; the undo, redo and itself since the tangent.
  EXPECT_EQ(p.tasks[0].task, "circle");
  EXPECT_EQ(p.tasks[0].made_t, 10);
  EXPECT_EQ(p.tasks[0].correct_t, 10);
  EXPECT_EQ(p.tasks[0].time_to_correct, 3);
  EXPECT_EQ(p.tasks[0].time_on_task, 3);
  EXPECT_EQ(p.tasks[0].commands, 3u);
  // tangent: the student's first command.
  EXPECT_EQ(p.tasks[1].made_t, 7);
  EXPECT_EQ(p.tasks[1].time_to_correct, 0);
  EXPECT_EQ(p.tasks[1].commands, 1u);
  // radius: not made.
  EXPECT_FALSE(p.tasks[2].made_t);
  EXPECT_FALSE(p.tasks[2].correct_t);
}

TEST_F(ProcessMetricsTest, InTheJsonTheGradebookAndTheReport) {
  const auto j = session_to_json(result);
  ASSERT_TRUE(j.contains("process"));
  EXPECT_EQ(j["process"]["users"][0]["undos"], 1);
  EXPECT_EQ(j["process"]["tasks"][0]["time_to_correct"], 3.0);
  EXPECT_TRUE(j["process"]["tasks"][2]["made_t"].is_null());

  const std::string db = dir.file("book.sqlite");
  {
    Gradebook book(db);
    book.record(prep.exercise, {result});
    const auto overview = book.overview();
    ASSERT_EQ(overview.size(), 1u);
    ASSERT_TRUE(overview[0].process);
    EXPECT_EQ(overview[0].process->undos, 1);
    EXPECT_EQ(overview[0].process->commands, 10);
    EXPECT_EQ(overview[0].process->time_on_task, 9);
  }
  EXPECT_EQ(real(db, "SELECT time_on_task FROM process WHERE user = 0"), 9);
  EXPECT_EQ(real(db, "SELECT time_to_correct FROM task_process WHERE task_index = 0"), 3);
  EXPECT_EQ(real(db, "SELECT time_to_correct FROM task_process WHERE task_index = 2"), -2);  // NULL

  ReportOptions options;
  options.pictures = false;
  write_html_report(dir.file("report"), prep, {result}, {}, options);
  const std::string page = test::read_text(dir.path() / "report" / (page_name("ann", 0) + ".html"));
  EXPECT_NE(page.find("<h2>How it went</h2>"), std::string::npos);
  EXPECT_NE(page.find("<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"timeline\""), std::string::npos);
  EXPECT_NE(page.find("<rect class=\"undo\""), std::string::npos);
  EXPECT_NE(page.find("<tr><td>circle</td><td>10 s</td><td>10 s</td><td>3 s</td><td>3 s</td><td>3</td></tr>"),
            std::string::npos)
      << page;
}

TEST_F(ProcessMetricsTest, GradingAnOpenJournalGivesTheSame) {
  auto reader = journal::open_journal_reader(session);
  const SessionResult live = grade_journal(prep, *reader, "someone");
  EXPECT_EQ(live.student, "ann");  // the header names the student
  EXPECT_EQ(live.score, result.score);
  EXPECT_EQ(process_to_json(live.process, true), process_to_json(result.process, true));
  // The activity of the records alone, without grading.
  std::vector<journal::Record> records;
  reader->for_each(0, [&](std::size_t, const journal::Record& r) {
    records.push_back(r);
    return true;
  });
  const auto activity = activity_of_records(records);
  ASSERT_EQ(activity.size(), 1u);
  EXPECT_EQ(journal::activity_to_json(activity[0], true), journal::activity_to_json(result.process.users[0], true));
}

}  // namespace
}  // namespace c3d::grader
