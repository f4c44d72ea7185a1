// The exercise field self_check: true, false or {"max_checks": n}; anything
// else is refused naming the field.
#include <gtest/gtest.h>

#include "c3d/grader/exercise.h"
#include "grader_test_support.h"

namespace c3d::grader {
namespace {

Exercise with_self_check(const nlohmann::json& value) {
  nlohmann::json doc = test::helix_exercise_json();
  doc["self_check"] = value;
  return parse_exercise(doc);
}

void expect_refused(const nlohmann::json& value, const std::string& part) {
  try {
    with_self_check(value);
    ADD_FAILURE() << value.dump() << " was accepted";
  } catch (const ExerciseError& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

TEST(ExerciseSelfCheck, TrueFalseOrALimit) {
  EXPECT_FALSE(parse_exercise(test::helix_exercise_json()).self_check.allowed);
  EXPECT_TRUE(with_self_check(true).self_check.allowed);
  EXPECT_EQ(with_self_check(true).self_check.max_checks, 0);
  EXPECT_FALSE(with_self_check(false).self_check.allowed);
  const SelfCheck limited = with_self_check({{"max_checks", 3}}).self_check;
  EXPECT_TRUE(limited.allowed);
  EXPECT_EQ(limited.max_checks, 3);
  EXPECT_TRUE(with_self_check(nlohmann::json::object()).self_check.allowed);
}

TEST(ExerciseSelfCheck, BadValuesAreRefusedNamingTheField) {
  expect_refused("yes", "self_check");
  expect_refused({{"max_checks", -1}}, "self_check.max_checks");
  expect_refused({{"max_checks", 1.5}}, "self_check.max_checks");
  expect_refused({{"max_checks", 1001}}, "from 0 (no limit) to 1000");
  expect_refused({{"limit", 2}}, "unknown key 'limit' (max_checks)");
}

}  // namespace
}  // namespace c3d::grader
