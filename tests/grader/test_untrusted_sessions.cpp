// Hostile and broken sessions: each is reported for its student with the
// reason, within the bounds (records, commands, objects, work units), and the
// batch grades the others.
#include <gtest/gtest.h>

#include "c3d/grader/batch.h"
#include "grader_test_support.h"

namespace c3d::grader {
namespace {

class Untrusted : public ::testing::Test {
 protected:
  Untrusted() : prep(prepare_exercise(parse_exercise(test::helix_exercise_json()))) {}
  std::string good() {
    return test::make_session(dir, prep.exercise, "good", {R"({"op": "curvature_circle", "id": "k", "curve": "h", "point": "P"})"});
  }
  test::TempDir dir;
  PreparedExercise prep;
};

TEST_F(Untrusted, GarbageTruncatedAndEmptyFilesAreReportedAndTheBatchGoesOn) {
  test::write_text(dir.file("garbage.jsonl"), "this is not json\n");
  test::write_text(dir.file("empty.jsonl"), "");
  const std::string g = good();
  const std::string text = test::read_text(g);
  test::write_text(dir.file("truncated.jsonl"), text.substr(0, text.size() / 2));
  test::write_text(dir.file("fake.sqlite"), "SQLite format 3\0garbage garbage");
  const auto results = grade_batch(prep, {dir.file("garbage.jsonl"), dir.file("empty.jsonl"), dir.file("truncated.jsonl"),
                                          dir.file("fake.sqlite"), g});
  ASSERT_EQ(results.size(), 5u);
  for (int i = 0; i < 4; ++i) {
    EXPECT_FALSE(results[i].graded) << results[i].path;
    EXPECT_FALSE(results[i].error.empty());
    EXPECT_DOUBLE_EQ(results[i].score, 0);
    ASSERT_EQ(results[i].tasks.size(), 3u);
    EXPECT_NE(results[i].tasks[0].note.find("could not be graded"), std::string::npos);
  }
  EXPECT_NE(results[0].error.find("line 1"), std::string::npos) << results[0].error;
  EXPECT_TRUE(results[4].graded);
  EXPECT_EQ(results[4].tasks[0].status, TaskStatus::Correct);
}

TEST_F(Untrusted, ATamperedFinalHashIsReported) {
  std::string text = test::read_text(good());
  const auto pos = text.rfind("\"hash\":\"");
  ASSERT_NE(pos, std::string::npos);
  text[pos + 8] = text[pos + 8] == 'a' ? 'b' : 'a';
  test::write_text(dir.file("tampered.jsonl"), text);
  const auto r = grade_session(prep, dir.file("tampered.jsonl"));
  EXPECT_FALSE(r.graded);
  EXPECT_NE(r.error.find("the state after the last command (seq 7) does not have the hash recorded with it"),
            std::string::npos) << r.error;
}

TEST_F(Untrusted, AnEditedCommandIsCaughtByTheFinalHash) {
  std::string text = test::read_text(good());
  const auto pos = text.find("[1,0,0]");  // Q's position in the given commands
  ASSERT_NE(pos, std::string::npos);
  text.replace(pos, 7, "[2,0,0]");
  test::write_text(dir.file("edited.jsonl"), text);
  const auto r = grade_session(prep, dir.file("edited.jsonl"));
  EXPECT_FALSE(r.graded);
  EXPECT_NE(r.error.find("does not have the hash recorded with it"), std::string::npos) << r.error;
}

TEST_F(Untrusted, ARejectedCommandIsReported) {
  const std::string g = good();
  std::string text = test::read_text(g);
  text += R"({"t":99,"command":{"op":"line","through":["A","Nope"]}})" "\n";
  test::write_text(dir.file("rejected.jsonl"), text);
  const auto r = grade_session(prep, dir.file("rejected.jsonl"));
  EXPECT_FALSE(r.graded);
  EXPECT_NE(r.error.find("Nope"), std::string::npos) << r.error;
}

TEST_F(Untrusted, TooManyObjectsCommandsOrWorkStopAtTheSamePlaceEveryTime) {
  std::vector<std::string> answer;
  for (int i = 0; i < 200; ++i)
  {
    std::string id = "X";
    id += std::to_string(i);  // (GCC 12 warns falsely about "X" + std::to_string(i))
    answer.push_back(nlohmann::json({{"op", "point"}, {"id", id}, {"at", {i * 0.01, 0, 0}}}).dump());
  }
  const std::string path = test::make_session(dir, prep.exercise, "many", answer);
  GradeLimits limits;
  limits.max_objects = 100;
  auto r = grade_session(prep, path, limits);
  EXPECT_FALSE(r.graded);
  EXPECT_NE(r.error.find("more than 100 objects"), std::string::npos) << r.error;
  limits = {};
  limits.max_commands = 50;
  r = grade_session(prep, path, limits);
  EXPECT_FALSE(r.graded);
  EXPECT_NE(r.error.find("206 commands, more than the grader's bound of 50"), std::string::npos) << r.error;
  limits = {};
  limits.max_work = 300;
  r = grade_session(prep, path, limits);
  const auto again = grade_session(prep, path, limits);
  EXPECT_FALSE(r.graded);
  EXPECT_NE(r.error.find("300 work units"), std::string::npos) << r.error;
  EXPECT_EQ(r.work, again.work);  // counted, not timed: the same cut every run
  EXPECT_EQ(r.commands, again.commands);
  limits = {};
  limits.max_records = 10;
  r = grade_session(prep, path, limits);
  EXPECT_NE(r.error.find("206 records"), std::string::npos) << r.error;
}

TEST_F(Untrusted, AMissingFileIsAUsageErrorOfTheBatch) {
  EXPECT_THROW(collect_sessions({dir.file("nope.jsonl")}), SessionPathError);
  std::filesystem::create_directories(dir.path() / "emptydir");
  EXPECT_THROW(collect_sessions({(dir.path() / "emptydir").string()}), SessionPathError);
}

TEST_F(Untrusted, ParallelGradingGivesTheSameResultsInTheSameOrder) {
  std::vector<std::string> sessions;
  for (int i = 0; i < 6; ++i)
    sessions.push_back(test::make_session(dir, prep.exercise, std::string(1, static_cast<char>('a' + i)),
                                          {i % 2 ? R"({"op": "curvature_circle", "id": "k", "curve": "h", "point": "P"})"
                                                 : R"({"op": "tangent", "id": "t", "curve": "h", "point": "P"})"}));
  BatchOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const auto a = grade_batch(prep, sessions, one);
  const auto b = grade_batch(prep, sessions, two);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].path, sessions[i]);
    EXPECT_EQ(a[i].path, b[i].path);
    EXPECT_EQ(a[i].score, b[i].score);
    EXPECT_EQ(a[i].work, b[i].work);
  }
}

}  // namespace
}  // namespace c3d::grader
