// Exercise files: what is read, and bad files refused with the problem named.
#include <gtest/gtest.h>

#include "c3d/grader/exercise.h"
#include "grader_test_support.h"

namespace c3d::grader {
namespace {

std::string error_of(nlohmann::json doc) {
  try {
    parse_exercise(doc);
  } catch (const ExerciseError& e) {
    return e.what();
  }
  return "";
}

TEST(ExerciseFile, ReadsTasksReferencesKindsAndVary) {
  const Exercise ex = parse_exercise(test::helix_exercise_json());
  EXPECT_EQ(ex.id, "helix-test");
  ASSERT_EQ(ex.tasks.size(), 3u);
  EXPECT_EQ(ex.tasks[0].kind, Kind::Circle);
  EXPECT_EQ(ex.tasks[0].reference_id, "__task1");
  EXPECT_EQ(ex.tasks[1].kind, Kind::Line);
  EXPECT_EQ(ex.tasks[2].kind, Kind::Scalar);
  EXPECT_DOUBLE_EQ(ex.max_score(), 20);
  EXPECT_EQ(ex.given_ids, (std::vector<std::string>{"A", "B", "ax", "Q", "h", "P"}));
  ASSERT_EQ(ex.vary.size(), 2u);
  EXPECT_EQ(ex.trials, 8);
}

TEST(ExerciseFile, RefusesAVaryIdThatIsNotAGivenPoint) {
  auto doc = test::helix_exercise_json();
  doc["vary"] = {{{"id", "h"}, {"within", 0.1}}};
  EXPECT_NE(error_of(doc).find("'h' is not a given free or glued point"), std::string::npos) << error_of(doc);
}

TEST(ExerciseFile, RefusesARejectedGivenCommandNamingIt) {
  auto doc = test::helix_exercise_json();
  doc["given"][2]["through"] = {"A", "Nope"};
  EXPECT_EQ(error_of(doc).rfind("given[2]: ", 0), 0u) << error_of(doc);
}

TEST(ExerciseFile, RefusesAReferenceUndefinedInTheGivenPosition) {
  auto doc = test::helix_exercise_json();
  doc["given"].push_back({{"op", "point"}, {"id", "C"}, {"at", {1, 0, 0}}});
  doc["given"].push_back({{"op", "line"}, {"id", "l"}, {"through", {"A", "C"}}});
  doc["given"].push_back({{"op", "point_on"}, {"id", "R"}, {"object", "l"}, {"near", {0.5, 0, 0}}});
  doc["tasks"][0]["expect"] = {{"op", "curvature_center"}, {"curve", "l"}, {"point", "R"}};
  EXPECT_NE(error_of(doc).find("tasks[0].expect: the reference is undefined in the given position"), std::string::npos)
      << error_of(doc);
}

TEST(ExerciseFile, RefusesTasksWithBothOrNeitherOfExpectAndFields) {
  auto doc = test::helix_exercise_json();
  doc["tasks"][2].erase("fields");
  EXPECT_NE(error_of(doc).find("tasks[2]: give either"), std::string::npos) << error_of(doc);
}

TEST(ExerciseFile, RefusesAFieldTheKindDoesNotHave) {
  auto doc = test::helix_exercise_json();
  doc["tasks"][2]["fields"] = {{"radius", 1}};
  EXPECT_NE(error_of(doc).find("a scalar has no field 'radius'"), std::string::npos) << error_of(doc);
}

TEST(ExerciseFile, RefusesUnknownKeysNegativeTolerancesAndTooManyTrials) {
  auto doc = test::helix_exercise_json();
  doc["trails"] = 3;
  EXPECT_NE(error_of(doc).find("trails: unknown key"), std::string::npos);
  doc = test::helix_exercise_json();
  doc["tolerance"]["absolute"] = -1;
  EXPECT_NE(error_of(doc).find("tolerance.absolute: must be between"), std::string::npos);
  doc = test::helix_exercise_json();
  doc["trials"] = 1000000;
  EXPECT_NE(error_of(doc).find("trials: expected an integer"), std::string::npos);
}

TEST(ExerciseFile, LoadNamesTheFileForBadJson) {
  test::TempDir dir;
  test::write_text(dir.file("bad.json"), "{\"exercise\": ");
  try {
    load_exercise(dir.file("bad.json"));
    FAIL();
  } catch (const ExerciseError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(dir.file("bad.json") + ": not valid JSON", 0), 0u) << e.what();
  }
}

TEST(ExerciseFile, EveryBundledExerciseParses) {
  for (const auto& dir : test::bundled_exercises()) {
    SCOPED_TRACE(dir.string());
    const Exercise ex = load_exercise((dir / "exercise.json").string());
    EXPECT_FALSE(ex.tasks.empty());
    EXPECT_GT(ex.trials, 0);
    EXPECT_FALSE(ex.vary.empty());
    EXPECT_EQ(ex.source_digest.size(), 64u);
  }
}

}  // namespace
}  // namespace c3d::grader
