// The reference scenes of tests/reference/eval (closed-form expectations from
// shared/reference/eval): every check of every NAME.expect.json, at its
// tolerance and in its mode, on every variant scene.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "c3d/core/construction.h"
#include "c3d/core/scene_reader.h"
#include "c3d/core/scene_writer.h"

namespace fs = std::filesystem;

namespace {

struct Outcome {
  int exit = 0;
  std::string error;
  nlohmann::json objects = nlohmann::json::object();  // id -> object
};

Outcome evaluate_scene(const fs::path& scene) {
  Outcome out;
  std::ifstream in(scene);
  c3d::Construction c;
  try {
    c3d::read_scene(in, [&](std::size_t, const nlohmann::json& cmd) { c.apply(cmd); });
  } catch (const c3d::LineError& e) {
    out.exit = 1;
    out.error = e.what();
    return out;
  }
  for (const auto& o : c.objects())
    out.objects[o.definition.id] = nlohmann::json::parse(c3d::object_to_json(c, o).dump());
  return out;
}

std::vector<double> numbers(const nlohmann::json& j) {
  if (j.is_number()) return {j.get<double>()};
  std::vector<double> v;
  for (const auto& e : j) v.push_back(e.get<double>());
  return v;
}

/// Checks one expectation; returns "" or a description of the failure.
std::string check(const nlohmann::json& object, const nlohmann::json& c) {
  const std::string mode = c["mode"], field = c["field"];
  if (mode == "defined") {
    return object["defined"] == c["value"] ? "" : "defined is " + object["defined"].dump();
  }
  if (!object["defined"].get<bool>()) return "undefined: " + object["reason"].get<std::string>();
  const double tol = c.value("tol", 0.0);
  std::ostringstream why;
  if (mode == "set") {
    std::vector<double> actual;
    std::stringstream fields(field);
    for (std::string f; std::getline(fields, f, ',');) actual.push_back(std::abs(object[f].get<double>()));
    std::vector<double> expected = numbers(c["value"]);
    for (double& e : expected) e = std::abs(e);
    std::sort(actual.begin(), actual.end());
    std::sort(expected.begin(), expected.end());
    for (std::size_t i = 0; i < expected.size(); ++i)
      if (!(std::abs(actual[i] - expected[i]) <= tol)) why << "set entry " << i << " " << actual[i];
    return why.str();
  }
  if (!object.contains(field)) return "no field " + field;
  if (mode == "eq") return object[field] == c["value"] ? "" : "is " + object[field].dump();
  const std::vector<double> a = numbers(object[field]), e = numbers(c["value"]);
  if (a.size() != e.size()) return "size mismatch";
  double plus = 0, minus = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    plus = std::max(plus, std::abs(a[i] - e[i]));
    minus = std::max(minus, std::abs(a[i] + e[i]));
  }
  bool ok = false;
  if (mode == "abs") ok = plus <= tol;
  else if (mode == "rel") ok = plus <= tol * std::max(std::abs(e[0]), 1e-300);
  else if (mode == "sign") ok = std::min(plus, minus) <= tol;
  else if (mode == "absval") ok = std::abs(std::abs(a[0]) - std::abs(e[0])) <= tol;
  else return "unknown mode " + mode;
  if (!ok) why << "actual " << object[field].dump() << " error " << std::min(plus, minus);
  return why.str();
}

std::vector<fs::path> reference_cases() {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(C3D_REFERENCE_DIR))
    if (e.path().string().ends_with(".expect.json")) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

TEST(ReferenceEval, AllReferenceCasesPresent) { EXPECT_GE(reference_cases().size(), 5u); }

TEST(ReferenceEval, EveryCheckOfEveryCaseHoldsAtItsTolerance) {
  for (const fs::path& expect_path : reference_cases()) {
    const nlohmann::json expect = nlohmann::json::parse(std::ifstream(expect_path));
    const std::string name = expect_path.filename().string().substr(
        0, expect_path.filename().string().size() - std::string(".expect.json").size());
    std::vector<fs::path> scenes;
    const int variants = expect.value("variants", 0);
    if (variants == 0) scenes.push_back(expect_path.parent_path() / (name + ".jsonl"));
    for (int v = 0; v < variants; ++v)
      scenes.push_back(expect_path.parent_path() / (name + "." + std::to_string(v) + ".jsonl"));
    for (const fs::path& scene : scenes) {
      SCOPED_TRACE(scene.filename().string());
      const Outcome out = evaluate_scene(scene);
      ASSERT_EQ(out.exit, expect.value("exit", 0)) << out.error;
      for (const auto& c : expect["checks"]) {
        const std::string id = c["id"];
        ASSERT_TRUE(out.objects.contains(id)) << "no object " << id;
        EXPECT_EQ(check(out.objects[id], c), "") << id << "." << c["field"].get<std::string>();
      }
    }
  }
}
