#include "c3d/ar_runtime/exercise_start.h"

#include <fstream>

#include "c3d/ar_runtime/ar_error.h"
#include "c3d/core/construction.h"

namespace c3d::ar {

std::vector<nlohmann::ordered_json> checked_given(const nlohmann::ordered_json& list, const std::string& where) {
  auto fail = [&](const std::string& what) { return ArError(where + ": " + what); };
  if (!list.is_array()) throw fail("\"given\" must be a list of commands");
  std::vector<nlohmann::ordered_json> given;
  Construction scratch;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const auto& cmd = list[i];
    if (!cmd.is_object()) throw fail("given command " + std::to_string(i + 1) + " is not an object");
    try {
      scratch.apply(nlohmann::json(cmd));
    } catch (const Error& e) {
      throw fail("given command " + std::to_string(i + 1) + " " + cmd.dump() + ": " + e.what());
    }
    given.push_back(cmd);
  }
  return given;
}

ExerciseStart parse_exercise_start(const nlohmann::ordered_json& doc, const std::string& name) {
  auto fail = [&](const std::string& what) { return ArError("exercise " + name + ": " + what); };
  if (!doc.is_object()) throw fail("not a JSON object");
  ExerciseStart start;
  const auto id = doc.find("exercise");
  if (id == doc.end() || !id->is_string() || id->get<std::string>().empty())
    throw fail("needs a non-empty string \"exercise\"");
  start.exercise = id->get<std::string>();
  if (const auto given = doc.find("given"); given != doc.end()) start.given = checked_given(*given, "exercise " + name);
  return start;
}

ExerciseStart read_exercise_start(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ArError("exercise " + path + ": cannot be read");
  nlohmann::ordered_json doc;
  try {
    doc = nlohmann::ordered_json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw ArError("exercise " + path + ": not JSON (" + e.what() + ")");
  }
  return parse_exercise_start(doc, path);
}

}  // namespace c3d::ar
