#pragma once
// What a class session starts from: an exercise file's (exercise.md) id and
// its `given` commands. `c3d-ar run --exercise FILE` builds them before the
// first frame and journals them as the session's first commands, so that the
// student constructs on the given objects and `c3d-grade` finds them under
// their own ids. Only these two fields are read here; the grader reads the
// whole exercise (tasks, tolerances, trials) when it grades.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace c3d::ar {

struct ExerciseStart {
  std::string exercise;                         // the file's "exercise" id
  std::vector<nlohmann::ordered_json> given;    // construction.md commands, in order
};

/// Reads and checks an exercise file: a JSON object with a string
/// "exercise" and a "given" list whose commands build (each is applied to a
/// scratch construction). Throws ArError naming the file and the command.
ExerciseStart read_exercise_start(const std::string& path);
ExerciseStart parse_exercise_start(const nlohmann::ordered_json& doc, const std::string& name);

/// A list of given commands (an exercise's, or a journal header's "given"),
/// each applied to a scratch construction; throws ArError naming `where`
/// and the command's 1-based position.
std::vector<nlohmann::ordered_json> checked_given(const nlohmann::ordered_json& list, const std::string& where);

}  // namespace c3d::ar
