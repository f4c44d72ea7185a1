// A class session on an exercise: `c3d-ar run --exercise` builds the given
// objects before the first frame and journals them as the first commands,
// so the journal replays and c3d-grade grades it like any other session.
#include <filesystem>
#include <fstream>
#include <variant>

#include <opencv2/imgcodecs.hpp>

#include "ar_test_support.h"
#include "ar_tool_support.h"
#include "desktop_key_script.h"
#include "c3d/ar_runtime/ar_error.h"
#include "c3d/ar_runtime/exercise_start.h"
#include "c3d/core/journal/journal_open.h"

namespace c3d::ar {
namespace {

namespace fs = std::filesystem;

const std::string kExercise = std::string(C3D_SOURCE_DIR) + "/recordings/ar/desk_line_exercise.json";

std::string error_of(const std::string& json) {
  try {
    parse_exercise_start(nlohmann::ordered_json::parse(json), "ex.json");
  } catch (const ArError& e) {
    return e.what();
  }
  return "";
}

TEST(ArExercise, ReadsTheIdAndTheGivenCommandsOfAnExerciseFile) {
  const ExerciseStart s = read_exercise_start(kExercise);
  EXPECT_EQ(s.exercise, "desk-line");
  ASSERT_EQ(s.given.size(), 3u);
  EXPECT_EQ(s.given[0]["id"], "A");
  EXPECT_EQ(s.given[2]["at"], nlohmann::ordered_json::parse("[0.0, 0.08, 0.06]"));
  EXPECT_TRUE(parse_exercise_start(nlohmann::ordered_json::parse(R"({"exercise": "x", "tasks": []})"), "x")
                  .given.empty());
}

TEST(ArExercise, BadExerciseFilesNameTheFileAndTheCommand) {
  EXPECT_NE(error_of("[1]").find("ex.json: not a JSON object"), std::string::npos);
  EXPECT_NE(error_of(R"({"given": []})").find("\"exercise\""), std::string::npos);
  EXPECT_NE(error_of(R"({"exercise": "e", "given": {}})").find("list of commands"), std::string::npos);
  const std::string unknown = error_of(R"({"exercise": "e", "given": [
      {"op": "point", "id": "A", "at": [0, 0, 0]}, {"op": "line", "id": "l", "through": ["A", "Z"]}]})");
  EXPECT_NE(unknown.find("given command 2"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("Z"), std::string::npos) << unknown;
  try {
    read_exercise_start("/nonexistent/ex.json");
    ADD_FAILURE() << "no error";
  } catch (const ArError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/ex.json"), std::string::npos);
  }
}

TEST(ArExercise, ARunOnAnExerciseJournalsItsGivenObjectsFirstAndIsGraded) {
  const fs::path dir = fs::temp_directory_path() / ("c3d_ar_exercise_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "frames");
  const Rig rig = test::example_rig();
  const TagScene scene(rig);
  const CameraModel cam = test::test_camera();
  for (int i = 0; i < 3; ++i)
    cv::imwrite((dir / "frames" / ("f" + std::to_string(i) + ".png")).string(),
                test::paint_rig(scene, cam, camera_looking_at({0.0, -0.38, 0.33}, {0.0, -0.03, 0}),
                                {{"pen0", test::pose({-0.12 + 0.01 * i, 0.05, 0.06}, 25)}}));
  write_camera_file((dir / "cam.yml").string(), cam);
  std::ofstream((dir / "rig.json").string()) << rig.to_json().dump();
  const std::string session = (dir / "s.sqlite").string();
  const auto r = test::run_tool(test::kArTool + " run --images " + (dir / "frames").string() + " --calib " +
                                (dir / "cam.yml").string() + " --rig " + (dir / "rig.json").string() +
                                " --exercise " + kExercise + " --student alice --no-latency --record " + session);
  ASSERT_EQ(r.code, 0) << r.out;

  const auto reader = journal::open_journal_reader(session);
  EXPECT_EQ(reader->header().fields["exercise"], "desk-line");
  EXPECT_EQ(reader->header().fields["student"], "alice");
  EXPECT_EQ(reader->header().fields["given"].size(), 3u);
  std::vector<journal::CommandRecord> commands;
  bool frame_before_command = false;
  int64_t frames = 0;
  reader->for_each(0, [&](std::size_t, const journal::Record& rec) {
    if (const auto* c = std::get_if<journal::CommandRecord>(&rec)) {
      commands.push_back(*c);
      frame_before_command |= frames > 0;
    }
    if (const auto* e = std::get_if<journal::EventRecord>(&rec)) frames += e->key == "ar_frame";
    return true;
  });
  EXPECT_EQ(frames, 3);
  ASSERT_EQ(commands.size(), 3u);  // the pen pressed nothing
  EXPECT_FALSE(frame_before_command);
  const ExerciseStart ex = read_exercise_start(kExercise);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(commands[i].seq, static_cast<int64_t>(i + 1));
    EXPECT_EQ(commands[i].t, 0.0);
    EXPECT_EQ(commands[i].command, ex.given[i]);
    EXPECT_TRUE(commands[i].hash.has_value());
  }

  const auto replay = test::run_tool(std::string(C3D_BINARY) + " replay --verify " + session);
  EXPECT_EQ(replay.code, 0) << replay.out;
  const std::string result = (dir / "grade.json").string();
  const auto grade = test::run_tool(std::string(C3D_GRADE_BINARY) + " " + kExercise + " " + session + " --json " + result);
  ASSERT_EQ(grade.code, 0) << grade.out;
  std::ifstream in(result);
  const auto j = nlohmann::json::parse(in);
  // Graded: the given objects were found under their ids (no warning); the
  // student built nothing, so both tasks are missing.
  ASSERT_EQ(j["sessions"].size(), 1u);
  const auto& g = j["sessions"][0];
  EXPECT_TRUE(g["graded"].get<bool>());
  EXPECT_EQ(g["student"], "alice");
  EXPECT_TRUE(g["warnings"].empty()) << g["warnings"].dump();
  ASSERT_EQ(g["tasks"].size(), 2u);
  for (const auto& t : g["tasks"]) EXPECT_EQ(t["status"], "missing");

  // Re-tracked, the session starts from the same given objects again.
  const std::string again = (dir / "again.sqlite").string();
  const auto rt = test::run_tool(test::kArTool + " retrack " + session + " -o " + again);
  ASSERT_EQ(rt.code, 0) << rt.out;
  const auto re = journal::open_journal_reader(again);
  EXPECT_EQ(re->header().fields["exercise"], "desk-line");
  EXPECT_EQ(re->header().fields["given"], reader->header().fields["given"]);
  std::vector<journal::CommandRecord> recommands;
  re->for_each(0, [&](std::size_t, const journal::Record& rec) {
    if (const auto* c = std::get_if<journal::CommandRecord>(&rec)) recommands.push_back(*c);
    return true;
  });
  ASSERT_EQ(recommands.size(), commands.size());
  for (std::size_t i = 0; i < commands.size(); ++i) {
    EXPECT_EQ(recommands[i].command, commands[i].command);
    EXPECT_EQ(recommands[i].hash, commands[i].hash);
  }
  fs::remove_all(dir);
}

/// An exercise on three points the desktop pen reaches in whole grid steps.
nlohmann::ordered_json grid_exercise(const std::array<std::array<int, 3>, 3>& cells) {
  auto j = nlohmann::ordered_json::parse(std::ifstream(kExercise));
  for (std::size_t i = 0; i < 3; ++i) {
    const Vec3 p = test::tip_at(cells[i]);
    j["given"][i]["at"] = {p.x(), p.y(), p.z()};
  }
  return j;
}

/// The status of each task of the one session graded by c3d-grade.
std::vector<std::string> graded_statuses(const std::string& exercise, const std::string& session,
                                         const std::string& result) {
  const auto grade = test::run_tool(std::string(C3D_GRADE_BINARY) + " " + exercise + " " + session + " --json " + result);
  EXPECT_EQ(grade.code, 0) << grade.out;
  std::ifstream in(result);
  const auto j = nlohmann::json::parse(in);
  std::vector<std::string> out;
  for (const auto& t : j["sessions"][0]["tasks"]) out.push_back(t["status"].get<std::string>());
  EXPECT_TRUE(j["sessions"][0]["warnings"].empty()) << j["sessions"][0]["warnings"].dump();
  return out;
}

TEST(ArExercise, ADesktopStudentWhoConstructsOnTheGivenPointsIsGradedCorrectAndAWrongLineWrong) {
  const std::array<std::array<int, 3>, 3> cells{{{-2, 0, 2}, {2, 3, 2}, {0, -3, 4}}};
  const fs::path dir = fs::temp_directory_path() / ("c3d_ar_desk_exercise_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto exercise = grid_exercise(cells);
  const std::string exercise_file = (dir / "ex.json").string();
  std::ofstream(exercise_file) << exercise.dump(1);
  const auto given = parse_exercise_start(exercise, "ex.json").given;

  // Select two given points (point mode is off: a click picks), then the
  // 2D menu's line; select three, then its circle.
  auto student = [&](const std::string& name, const std::array<int, 3>& second) {
    test::KeyScript s(0.05, given);
    s.move_to(cells[0]);
    s.click();
    s.move_to(second);
    s.click();
    s.press_widget("tab:2D");
    s.press_widget("op:line");
    for (const auto& c : cells) {
      s.move_to(c);
      s.click();
    }
    s.press_widget("op:circle");
    EXPECT_EQ(s.probe().command_count(), 2) << name;  // the probe built the line and the circle
    const std::string keys = (dir / (name + ".jsonl")).string();
    std::ofstream(keys) << s.jsonl();
    const std::string session = (dir / (name + ".sqlite")).string();
    const auto r = test::run_tool(test::kArTool + " run --desktop --keys " + keys + " --exercise " + exercise_file +
                                  " --student " + name + " --record " + session);
    EXPECT_EQ(r.code, 0) << r.out;
    const auto replay = test::run_tool(std::string(C3D_BINARY) + " replay --verify " + session);
    EXPECT_EQ(replay.code, 0) << replay.out;
    return graded_statuses(exercise_file, session, (dir / (name + ".json")).string());
  };
  // Constructed on A and B: it follows when the grader moves them.
  EXPECT_EQ(student("alice", cells[1]), (std::vector<std::string>{"correct", "correct"}));
  // Through A and C: a line, but not the one asked.
  EXPECT_EQ(student("bob", cells[2]), (std::vector<std::string>{"wrong", "correct"}));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace c3d::ar
