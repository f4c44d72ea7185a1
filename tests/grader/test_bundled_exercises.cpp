// The bundled exercises (recordings/exercises/*): every session grades as its
// expected.json says, and the sessions are what make_exercise_sessions.sh
// writes (regenerated here byte for byte).
#include <gtest/gtest.h>

#include "c3d/core/scene_reader.h"
#include "c3d/grader/batch.h"
#include "c3d/grader/command_session.h"
#include "c3d/grader/place_by_eye.h"
#include "grader_test_support.h"

namespace c3d::grader {
namespace {

namespace fs = std::filesystem;

TEST(BundledExercises, AtLeastEightEachWithCorrectPlacedWrongAndMissingSessions) {
  const auto dirs = test::bundled_exercises();
  EXPECT_GE(dirs.size(), 8u);
  for (const auto& d : dirs)
    for (const char* s : {"correct", "placed", "wrong", "missing"})
      EXPECT_TRUE(fs::exists(d / "sessions" / (std::string(s) + ".jsonl"))) << d << " " << s;
}

TEST(BundledExercises, EverySessionGradesAsExpected) {
  for (const auto& d : test::bundled_exercises()) {
    SCOPED_TRACE(d.filename().string());
    const auto prep = prepare_exercise(load_exercise((d / "exercise.json").string()));
    const auto expected = nlohmann::json::parse(test::read_text(d / "expected.json"));
    const auto sessions = collect_sessions({(d / "sessions").string()});
    ASSERT_EQ(sessions.size(), expected["sessions"].size());
    const auto results = grade_batch(prep, sessions);
    for (const auto& r : results) {
      const std::string name = fs::path(r.path).stem().string();
      SCOPED_TRACE(name);
      ASSERT_TRUE(r.graded) << r.error;
      const auto& e = expected["sessions"][name];
      EXPECT_DOUBLE_EQ(r.score, e["score"].get<double>());
      ASSERT_EQ(r.tasks.size(), e["tasks"].size());
      for (std::size_t i = 0; i < r.tasks.size(); ++i) {
        const auto& t = r.tasks[i];
        const auto& et = e["tasks"][i];
        EXPECT_EQ(t.name, et["name"].get<std::string>());
        EXPECT_EQ(std::string(status_name(t.status)), et["status"].get<std::string>()) << t.name << ": " << t.note;
        EXPECT_EQ(t.object_id, et["object"].get<std::string>()) << t.name;
        const std::string prefix = et["note_starts_with"].get<std::string>();
        EXPECT_EQ(t.note.substr(0, prefix.size()), prefix) << t.name;
      }
    }
  }
}

TEST(BundledExercises, SessionsAreWhatTheirAnswersGive) {
  test::TempDir tmp;
  for (const auto& d : test::bundled_exercises()) {
    const Exercise ex = load_exercise((d / "exercise.json").string());
    for (const auto& answer : fs::directory_iterator(d / "answers")) {
      const std::string name = answer.path().stem().string();
      SCOPED_TRACE(d.filename().string() + "/" + name);
      std::vector<nlohmann::json> commands;
      std::ifstream in(answer.path());
      read_scene(in, [&](std::size_t, const nlohmann::json& c) { commands.push_back(c); });
      if (name == "placed") {
        const auto prep = prepare_exercise(ex);
        for (std::size_t i = 0; i < ex.tasks.size(); ++i)
          if (prep.given_references[i]) {
            const auto placed = commands_placing(*prep.given_references[i], "placed_" + std::to_string(i + 1));
            commands.insert(commands.end(), placed.begin(), placed.end());
          }
      }
      const std::string out = tmp.file(name + ".jsonl");
      write_command_session(out, ex, d.filename().string() + "-" + name, commands);
      EXPECT_EQ(test::read_text(out), test::read_text(d / "sessions" / (name + ".jsonl")))
          << "regenerate with scripts/make_exercise_sessions.sh";
    }
  }
}

}  // namespace
}  // namespace c3d::grader
