#include "c3d/grader/exercise.h"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "c3d/core/operation_registry.h"
#include "c3d/core/state_hash.h"
#include "c3d/core/value_fields.h"
#include "c3d/grader/reference_scene.h"
#include "c3d/grader/value_match.h"

namespace c3d::grader {

namespace {

constexpr std::size_t kMaxExerciseBytes = std::size_t{4} << 20;
constexpr int kMaxTrials = 10000;

[[noreturn]] void fail(const std::string& where, const std::string& what) {
  throw ExerciseError(where + ": " + what);
}

double number_at(const nlohmann::json& j, const std::string& where, double lo, double hi) {
  if (!j.is_number()) fail(where, "expected a number");
  const double v = j.get<double>();
  if (!std::isfinite(v) || v < lo || v > hi)
    fail(where, "must be between " + nlohmann::json(lo).dump() + " and " + nlohmann::json(hi).dump());
  return v;
}

Tolerance parse_tolerance(const nlohmann::json& j, const std::string& where, Tolerance base) {
  if (!j.is_object()) fail(where, "expected an object {\"absolute\": a, \"relative\": r}");
  for (const auto& [key, value] : j.items()) {
    if (key == "absolute") base.absolute = number_at(value, where + ".absolute", 0, 1e6);
    else if (key == "relative") base.relative = number_at(value, where + ".relative", 0, 1e6);
    else fail(where, "unknown key '" + key + "' (absolute, relative)");
  }
  return base;
}

std::string text_at(const nlohmann::json& doc, const char* key, bool required) {
  auto it = doc.find(key);
  if (it == doc.end()) {
    if (required) fail(key, "missing");
    return "";
  }
  if (!it->is_string() || it->get<std::string>().empty()) fail(key, "expected a non-empty string");
  return it->get<std::string>();
}

std::vector<nlohmann::json> commands_at(const nlohmann::json& j, const std::string& where) {
  std::vector<nlohmann::json> out;
  if (j.is_object()) out.push_back(j);
  else if (j.is_array() && !j.empty()) {
    for (std::size_t i = 0; i < j.size(); ++i) {
      if (!j[i].is_object()) fail(where + "[" + std::to_string(i) + "]", "expected a command object");
      out.push_back(j[i]);
    }
  } else {
    fail(where, "expected a command object or a non-empty list of commands");
  }
  for (std::size_t i = 0; i < out.size(); ++i)
    if (!out[i].contains("op") || !out[i]["op"].is_string())
      fail(where, "command " + std::to_string(i + 1) + " has no \"op\"");
  return out;
}

Task parse_task(const nlohmann::json& j, std::size_t index, const Tolerance& exercise_tol) {
  const std::string where = "tasks[" + std::to_string(index) + "]";
  if (!j.is_object()) fail(where, "expected an object");
  Task t;
  t.tolerance = exercise_tol;
  for (const auto& [key, value] : j.items()) {
    if (key == "name") {
      if (!value.is_string() || value.get<std::string>().empty())
        fail(where + ".name", "expected a non-empty string");
      t.name = value.get<std::string>();
    } else if (key == "points") {
      t.points = number_at(value, where + ".points", 0, 1e6);
    } else if (key == "expect") {
      t.expect = commands_at(value, where + ".expect");
    } else if (key == "kind") {
      if (!value.is_string()) fail(where + ".kind", "expected a kind name");
      auto k = kind_from_name(value.get<std::string>());
      if (!k) fail(where + ".kind", "unknown kind '" + value.get<std::string>() + "'");
      t.kind = *k;
    } else if (key == "fields") {
      if (!value.is_object() || value.empty()) fail(where + ".fields", "expected a non-empty object");
      t.fields = value;
    } else if (key != "tolerance") {
      fail(where, "unknown key '" + key + "' (name, points, expect, kind, fields, tolerance)");
    }
  }
  if (auto it = j.find("tolerance"); it != j.end())
    t.tolerance = parse_tolerance(*it, where + ".tolerance", exercise_tol);
  if (t.name.empty()) t.name = "task " + std::to_string(index + 1);
  if (t.has_expect() == !t.fields.empty())
    fail(where, "give either \"expect\" (a reference construction) or \"kind\" and \"fields\"");
  if (!t.fields.empty()) {
    if (!j.contains("kind")) fail(where, "a task with \"fields\" needs \"kind\"");
    const auto allowed = printed_field_names(t.kind);  // the fields `c3d eval` prints
    for (const auto& [field, value] : t.fields.items()) {
      if (std::find(allowed.begin(), allowed.end(), field) == allowed.end())
        fail(where + ".fields", "a " + std::string(kind_name(t.kind)) + " has no field '" + field + "'");
    }
  }
  return t;
}

/// true, false, or {"max_checks": n} (n from 0, no limit, to 1000).
SelfCheck parse_self_check(const nlohmann::json& v) {
  SelfCheck s;
  if (v.is_boolean()) {
    s.allowed = v.get<bool>();
    return s;
  }
  if (!v.is_object()) fail("self_check", "expected true, false or {\"max_checks\": n}");
  for (const auto& [key, value] : v.items())
    if (key != "max_checks") fail("self_check", "unknown key '" + key + "' (max_checks)");
  s.allowed = true;
  if (auto it = v.find("max_checks"); it != v.end()) {
    if (!it->is_number_integer() || it->get<int64_t>() < 0 || it->get<int64_t>() > 1000)
      fail("self_check.max_checks", "expected an integer from 0 (no limit) to 1000");
    s.max_checks = it->get<int64_t>();
  }
  return s;
}

}  // namespace

double Exercise::max_score() const {
  double s = 0;
  for (const auto& t : tasks) s += t.points;
  return s;
}

Exercise parse_exercise(const nlohmann::json& doc) {
  if (!doc.is_object()) throw ExerciseError("an exercise is a JSON object");
  static const std::set<std::string> known{"exercise", "title", "given", "tasks", "tolerance",
                                           "vary", "trials", "seed", "description", "forbid", "self_check"};
  for (const auto& [key, value] : doc.items())
    if (!known.count(key))
      fail(key, "unknown key (exercise, title, given, tasks, tolerance, vary, trials, seed, forbid, self_check)");
  Exercise ex;
  ex.id = text_at(doc, "exercise", true);
  ex.title = text_at(doc, "title", false);
  if (ex.title.empty()) ex.title = ex.id;
  if (auto it = doc.find("tolerance"); it != doc.end())
    ex.tolerance = parse_tolerance(*it, "tolerance", ex.tolerance);
  if (auto it = doc.find("given"); it != doc.end()) {
    if (!it->is_array()) fail("given", "expected a list of commands");
    if (!it->empty()) ex.given = commands_at(*it, "given");
  }
  auto tasks = doc.find("tasks");
  if (tasks == doc.end() || !tasks->is_array() || tasks->empty())
    fail("tasks", "expected a non-empty list of tasks");
  for (std::size_t i = 0; i < tasks->size(); ++i)
    ex.tasks.push_back(parse_task((*tasks)[i], i, ex.tolerance));
  if (auto it = doc.find("trials"); it != doc.end()) {
    if (!it->is_number_integer() || it->get<int64_t>() < 0 || it->get<int64_t>() > kMaxTrials)
      fail("trials", "expected an integer from 0 to " + std::to_string(kMaxTrials));
    ex.trials = it->get<int>();
  }
  if (auto it = doc.find("seed"); it != doc.end()) {
    if (!it->is_number_integer() || it->get<int64_t>() < 0) fail("seed", "expected a non-negative integer");
    ex.seed = it->get<uint64_t>();
  }
  if (auto it = doc.find("self_check"); it != doc.end()) ex.self_check = parse_self_check(*it);
  if (auto it = doc.find("vary"); it != doc.end()) {
    if (!it->is_array()) fail("vary", "expected a list of {\"id\", \"within\"}");
    for (std::size_t i = 0; i < it->size(); ++i) {
      const auto& v = (*it)[i];
      const std::string where = "vary[" + std::to_string(i) + "]";
      if (!v.is_object() || !v.contains("id") || !v["id"].is_string() || !v.contains("within"))
        fail(where, "expected {\"id\": ..., \"within\": metres}");
      ex.vary.push_back({v["id"].get<std::string>(), number_at(v["within"], where + ".within", 0, 1e6)});
    }
  }
  // Task names must tell the tasks apart in reports and the gradebook.
  std::set<std::string> names;
  for (auto& t : ex.tasks)
    if (!names.insert(t.name).second) fail("tasks", "two tasks are named '" + t.name + "'");

  // Building the reference scene checks the given commands and the references,
  // and fills in the reference ids and kinds.
  for (std::size_t i = 0; i < ex.tasks.size(); ++i) {
    Task& t = ex.tasks[i];
    if (!t.has_expect()) continue;
    const auto& last = t.expect.back();
    if (last.contains("id")) {
      if (!last["id"].is_string()) fail("tasks[" + std::to_string(i) + "].expect", "\"id\" must be a string");
      t.reference_id = last["id"].get<std::string>();
    } else {
      t.reference_id = "__task" + std::to_string(i + 1);
    }
  }
  ReferenceScene scene(ex);
  ex.given_ids = scene.given_ids();
  for (Task& t : ex.tasks)
    if (t.has_expect()) t.kind = scene.construction().find(t.reference_id)->evaluation.kind;
  if (auto it = doc.find("forbid"); it != doc.end()) {
    if (!it->is_array()) fail("forbid", "expected a list of operation or tool names");
    for (const auto& name : *it) {
      if (!name.is_string()) fail("forbid", "expected a list of operation or tool names");
      const std::string n = name.get<std::string>();
      if (!OperationRegistry::builtin().find(n) && !scene.construction().find_tool(n))
        fail("forbid", "'" + n + "' is neither an operation nor a tool the given commands define");
      ex.forbidden_ops.push_back(n);
    }
  }
  for (const auto& v : ex.vary) {
    const auto& movable = scene.movable_ids();
    if (std::find(movable.begin(), movable.end(), v.id) == movable.end())
      fail("vary", "'" + v.id + "' is not a given free or glued point");
  }
  for (std::size_t i = 0; i < ex.tasks.size(); ++i) {
    const Task& t = ex.tasks[i];
    if (!t.has_expect()) continue;
    if (!scene.reference(t))
      fail("tasks[" + std::to_string(i) + "].expect",
           "the reference is undefined in the given position (" + scene.reference_reason(t) + ")");
  }
  return ex;
}

Exercise load_exercise(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ExerciseError(path + ": cannot open the exercise file");
  std::string bytes;
  char buf[65536];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    bytes.append(buf, static_cast<std::size_t>(in.gcount()));
    if (bytes.size() > kMaxExerciseBytes) throw ExerciseError(path + ": the file is larger than 4 MiB");
  }
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(bytes);
  } catch (const nlohmann::json::exception& e) {
    throw ExerciseError(path + ": not valid JSON (" + std::string(e.what()) + ")");
  }
  try {
    Exercise ex = parse_exercise(doc);
    ex.source_digest = sha256_hex(bytes);
    return ex;
  } catch (const ExerciseError& e) {
    throw ExerciseError(path + ": " + e.what());
  }
}

}  // namespace c3d::grader
