#pragma once
// Helpers of the grader tests: paths of the bundled exercises, writing
// exercises and command sessions to a temporary folder, running c3d-grade.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "c3d/grader/command_session.h"
#include "c3d/grader/exercise.h"
#include "c3d/grader/grading.h"

namespace c3d::grader::test {

namespace fs = std::filesystem;

inline fs::path exercises_dir() { return fs::path(C3D_SOURCE_DIR) / "recordings" / "exercises"; }

inline std::vector<fs::path> bundled_exercises() {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(exercises_dir()))
    if (fs::exists(e.path() / "exercise.json")) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

inline std::string c3d_grade() { return (fs::path(C3D_BINARY_DIR) / "bin" / "c3d-grade").string(); }

/// A fresh folder under the temporary directory, removed at the end of the test.
class TempDir {
 public:
  TempDir() : TempDir(current_test_name()) {}
  /// For suite-wide fixtures, where no test is running yet.
  explicit TempDir(const std::string& name) {
    path_ = fs::temp_directory_path() / ("c3d-grader-" + name + "-" + std::to_string(getpid()));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  static std::string current_test_name() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    return info ? std::string(info->test_suite_name()) + "-" + info->name() : "suite";
  }
  fs::path path_;
};

inline std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void write_text(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
}

/// A small exercise: the curvature circle, centre and plane of a helix at P.
inline nlohmann::json helix_exercise_json() {
  return nlohmann::json::parse(R"({
    "exercise": "helix-test", "title": "helix test",
    "given": [
      {"op": "point", "id": "A", "at": [0, 0, 0]}, {"op": "point", "id": "B", "at": [0, 0, 1]},
      {"op": "line", "id": "ax", "through": ["A", "B"]}, {"op": "point", "id": "Q", "at": [1, 0, 0]},
      {"op": "helix", "id": "h", "axis": "ax", "point": "Q", "parameter": 0.25, "angle": 720},
      {"op": "point_on", "id": "P", "object": "h", "near": [0, 1, 0.3927]}
    ],
    "tasks": [
      {"name": "circle", "points": 10, "expect": {"op": "curvature_circle", "curve": "h", "point": "P"}},
      {"name": "tangent", "points": 5, "expect": {"op": "tangent", "curve": "h", "point": "P"}},
      {"name": "radius", "points": 5, "kind": "scalar", "fields": {"value": 1.0625}}
    ],
    "tolerance": {"absolute": 1e-3, "relative": 1e-3},
    "vary": [{"id": "P", "within": 0.5}, {"id": "Q", "within": 0.2}],
    "trials": 8, "seed": 1
  })");
}

/// Writes a command session of `exercise` with these answer commands (JSON text lines).
inline std::string make_session(const TempDir& dir, const Exercise& exercise, const std::string& name,
                                const std::vector<std::string>& answer) {
  std::vector<nlohmann::json> commands;
  for (const auto& line : answer) commands.push_back(nlohmann::json::parse(line));
  const std::string path = dir.file(name + ".jsonl");
  write_command_session(path, exercise, name, commands);
  return path;
}

struct RunResult {
  int exit_code = -1;
  std::string out, err;
};

/// Runs a command line through the shell, capturing stdout and stderr.
inline RunResult run(const std::string& command) {
  static int counter = 0;
  const std::string base = (fs::temp_directory_path() / ("c3d-grader-run-" + std::to_string(getpid()) + "-" +
                                                          std::to_string(++counter))).string();
  const std::string full = command + " > " + base + ".out 2> " + base + ".err";
  const int status = std::system(full.c_str());
  RunResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_text(base + ".out");
  r.err = read_text(base + ".err");
  fs::remove(base + ".out");
  fs::remove(base + ".err");
  return r;
}

/// Headless Chromium's DOM of `page` with `probe` (HTML: a script that
/// writes what it finds into the DOM) inserted before </body>; the probed
/// copy is written beside the page, so that its relative links resolve.
inline RunResult chromium_dom_with_probe(const fs::path& page, const std::string& probe, int virtual_ms) {
  std::string html = read_text(page);
  html.insert(html.rfind("</body>"), probe);
  const fs::path probed = page.parent_path() / ("probe-" + page.filename().string());
  write_text(probed, html);
  return run("timeout 120 chromium --headless --no-sandbox --disable-gpu --allow-file-access-from-files "
             "--virtual-time-budget=" + std::to_string(virtual_ms) + " --dump-dom 'file://" + probed.string() + "'");
}

}  // namespace c3d::grader::test
