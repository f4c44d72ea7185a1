// The gradebook: students from the session header, exercises, attempts and
// task results; re-grading adds history; the report shows the latest.
#include <gtest/gtest.h>

#include <sqlite3.h>

#include <filesystem>
#include <fstream>

#include "c3d/grader/batch.h"
#include "c3d/grader/gradebook.h"
#include "grader_test_support.h"

namespace c3d::grader {
namespace {

int64_t count(const std::string& db, const std::string& sql) {
  sqlite3* h = nullptr;
  sqlite3_open_v2(db.c_str(), &h, SQLITE_OPEN_READONLY, nullptr);
  sqlite3_stmt* s = nullptr;
  sqlite3_prepare_v2(h, sql.c_str(), -1, &s, nullptr);
  int64_t n = -1;
  if (sqlite3_step(s) == SQLITE_ROW) n = sqlite3_column_int64(s, 0);
  sqlite3_finalize(s);
  sqlite3_close(h);
  return n;
}

TEST(Gradebook, KeepsEveryGradingAndTheOverviewShowsTheLatestAttempt) {
  test::TempDir dir;
  const auto prep = prepare_exercise(parse_exercise(test::helix_exercise_json()));
  const std::string db = dir.file("book.sqlite");
  const auto first = test::make_session(dir, prep.exercise, "ann", {R"({"op": "tangent", "id": "t", "curve": "h", "point": "P"})"});
  {
    Gradebook book(db);
    EXPECT_EQ(book.record(prep.exercise, grade_batch(prep, {first})), 1);
  }
  // Ann hands in again: now with the circle too.
  const auto second = test::make_session(dir, prep.exercise, "ann",
                                         {R"({"op": "tangent", "id": "t", "curve": "h", "point": "P"})",
                                          R"({"op": "curvature_circle", "id": "k", "curve": "h", "point": "P"})"});
  const auto other = test::make_session(dir, prep.exercise, "ben", {});
  {
    Gradebook book(db);
    EXPECT_EQ(book.record(prep.exercise, grade_batch(prep, {second, other})), 2);
    EXPECT_EQ(book.gradings(), 2);
    const auto o = book.overview();
    ASSERT_EQ(o.size(), 2u);
    EXPECT_EQ(o[0].student, "ann");
    EXPECT_EQ(o[0].attempts, 2);
    EXPECT_EQ(o[0].grading, 2);
    EXPECT_DOUBLE_EQ(o[0].score, 15);
    ASSERT_EQ(o[0].tasks.size(), 3u);
    EXPECT_EQ(o[0].tasks[0], (std::pair<std::string, std::string>{"circle", "correct"}));
    EXPECT_EQ(o[1].student, "ben");
    EXPECT_EQ(o[1].attempts, 1);
  }
  EXPECT_EQ(count(db, "SELECT count(*) FROM attempts"), 3);
  EXPECT_EQ(count(db, "SELECT count(*) FROM task_results"), 9);
  EXPECT_EQ(count(db, "SELECT count(*) FROM students"), 2);
  EXPECT_EQ(count(db, "SELECT count(*) FROM exercises"), 1);
  EXPECT_EQ(count(db, "SELECT count(*) FROM attempts a JOIN students s ON s.id = a.student_id WHERE s.name = 'ann'"), 2);

  write_gradebook_report(db, dir.file("report"));
  const std::string html = test::read_text(dir.file("report/index.html"));
  EXPECT_NE(html.find("<td>ann</td><td>15 / 20</td>"), std::string::npos) << html;
  EXPECT_NE(html.find("<td>2</td><td>2</td>"), std::string::npos);  // attempts, grading
}

TEST(Gradebook, RefusesAFileThatIsNotAGradebook) {
  test::TempDir dir;
  {
    sqlite3* h = nullptr;
    sqlite3_open(dir.file("other.sqlite").c_str(), &h);
    sqlite3_exec(h, "CREATE TABLE x (y)", nullptr, nullptr, nullptr);
    sqlite3_close(h);
  }
  EXPECT_THROW(Gradebook{dir.file("other.sqlite")}, GradebookError);
}

/// Runs `f`, expecting a GradebookError; returns it.
template <class F>
GradebookError gradebook_error_of(F&& f) {
  try {
    f();
  } catch (const GradebookError& e) {
    return e;
  }
  ADD_FAILURE() << "no GradebookError";
  return GradebookError("");
}

TEST(Gradebook, AFileThatIsNotADatabaseIsRefusedNamingTheFileAndSqlitesCode) {
  test::TempDir dir;
  const std::string path = dir.file("noise.sqlite");
  std::ofstream(path, std::ios::binary) << std::string(4096, 'x');
  const GradebookError e = gradebook_error_of([&] { Gradebook book(path); });
  EXPECT_EQ(e.code(), SQLITE_NOTADB);
  EXPECT_EQ(std::string(e.what()).rfind(path + ": cannot use it as a gradebook: ", 0), 0u) << e.what();
  EXPECT_NE(std::string(e.what()).find("file is not a database"), std::string::npos) << e.what();
}

TEST(Gradebook, ACorruptGradebookIsRefusedWithSqliteCorrupt) {
  test::TempDir dir;
  const auto prep = prepare_exercise(parse_exercise(test::helix_exercise_json()));
  const std::string path = dir.file("book.sqlite");
  {
    Gradebook book(path);
    book.record(prep.exercise, grade_batch(prep, {test::make_session(dir, prep.exercise, "ann", {})}));
  }
  // The first page (header and schema) stays; every table's pages become noise.
  const auto size = std::filesystem::file_size(path);
  ASSERT_GT(size, 4096u);
  std::string noise(size - 4096, '\0');
  for (std::size_t i = 0; i < noise.size(); ++i) noise[i] = static_cast<char>(i * 37 + 11);
  {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(4096);
    f.write(noise.data(), static_cast<std::streamsize>(noise.size()));
  }
  const GradebookError e = gradebook_error_of([&] { Gradebook book(path); });
  EXPECT_EQ(e.code() & 0xff, SQLITE_CORRUPT) << e.what();
  EXPECT_EQ(std::string(e.what()).rfind(path + ": cannot use it as a gradebook: ", 0), 0u) << e.what();
  EXPECT_NE(std::string(e.what()).find("malformed"), std::string::npos) << e.what();
}

TEST(Gradebook, ReportCommandWritesTheClassOverview) {
  test::TempDir dir;
  const auto ex = test::exercises_dir() / "frenet-frame";
  auto r = test::run(test::c3d_grade() + " '" + (ex / "exercise.json").string() + "' '" + (ex / "sessions").string() +
                     "' --quiet --db " + dir.file("g.sqlite"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = test::run(test::c3d_grade() + " report " + dir.file("g.sqlite") + " -o " + dir.file("out"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string html = test::read_text(dir.file("out/index.html"));
  EXPECT_NE(html.find("frenet-frame-wrong"), std::string::npos);
  EXPECT_NE(html.find("this is the curvature axis at P, not the tangent"), std::string::npos);
  EXPECT_EQ(test::run(test::c3d_grade() + " report " + dir.file("none.sqlite") + " -o " + dir.file("x")).exit_code, 2);
}

}  // namespace
}  // namespace c3d::grader
