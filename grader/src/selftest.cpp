#include "c3d/grader/selftest.h"

#include <filesystem>

#include "c3d/grader/command_session.h"
#include "c3d/grader/place_by_eye.h"
#include "c3d/sim/synth/synthesize.h"

namespace c3d::grader {

namespace {

void expect_status(SelftestResult& out, const Exercise& ex, const SessionResult& r, const char* session,
                   TaskStatus want) {
  if (!r.graded) {
    out.passed = false;
    out.findings.push_back(std::string(session) + ": not graded: " + r.error);
    return;
  }
  for (std::size_t i = 0; i < ex.tasks.size(); ++i) {
    const auto& t = r.tasks[i];
    if (!ex.tasks[i].has_expect()) {
      out.findings.push_back(std::string(session) + ": '" + t.name + "' has fields, not a reference: " +
                             std::string(status_name(t.status)) + " (not checked)");
      continue;
    }
    const bool ok = t.status == want;
    out.passed &= ok;
    std::string line = std::string(ok ? "ok    " : "FAIL  ") + session + ": '" + t.name + "' is " +
                       std::string(status_name(t.status)) + (ok ? "" : ", expected " + std::string(status_name(want)));
    if (!ok && !t.note.empty()) line += " (" + t.note + ")";
    if (!ok && want == TaskStatus::Static && t.status == TaskStatus::Correct)
      line += ": the task does not depend on the varied points, so a placed answer passes";
    out.findings.push_back(line);
  }
}

}  // namespace

SelftestResult run_selftest(const PreparedExercise& prep, const std::string& dir) {
  const Exercise& ex = prep.exercise;
  SelftestResult out;
  out.passed = true;
  std::filesystem::create_directories(dir);
  std::vector<nlohmann::json> constructed, placed;
  for (std::size_t i = 0; i < ex.tasks.size(); ++i) {
    const Task& task = ex.tasks[i];
    if (!task.has_expect()) continue;
    for (std::size_t k = 0; k < task.expect.size(); ++k) {
      nlohmann::json c = task.expect[k];
      if (k + 1 == task.expect.size()) c["id"] = task.reference_id;
      constructed.push_back(std::move(c));
    }
    try {
      const auto cmds = commands_placing(*prep.given_references[i], "placed_" + std::to_string(i + 1));
      placed.insert(placed.end(), cmds.begin(), cmds.end());
    } catch (const Error& e) {
      out.passed = false;
      out.findings.push_back("'" + task.name + "' cannot be placed by eye: " + e.what());
    }
  }
  const std::string constructed_path = (std::filesystem::path(dir) / "constructed.jsonl").string();
  const std::string placed_path = (std::filesystem::path(dir) / "placed.jsonl").string();
  write_command_session(constructed_path, ex, "selftest-constructed", constructed);
  write_command_session(placed_path, ex, "selftest-placed", placed);
  out.constructed = grade_session(prep, constructed_path);
  out.placed = grade_session(prep, placed_path);
  expect_status(out, ex, out.constructed, "constructed", TaskStatus::Correct);
  const bool moves = ex.trials > 0 && !ex.vary.empty();
  if (!moves) {
    out.passed = false;
    out.findings.push_back("the exercise varies nothing (no vary or no trials): a placed answer cannot be told apart");
  }
  expect_status(out, ex, out.placed, "placed", TaskStatus::Static);

  // The reference construction performed with pen and PIP (sim's synthesizer):
  // the session of samples and derived commands a student's recording would be.
  const std::string performed_path = (std::filesystem::path(dir) / "performed.sqlite").string();
  std::filesystem::remove(performed_path);
  sim::synth::Script script;
  script.name = ex.id + "-performed";
  std::size_t line = 0;
  for (const auto& c : ex.given) script.commands.push_back({++line, nlohmann::ordered_json(c)});
  for (const auto& c : constructed) script.commands.push_back({++line, nlohmann::ordered_json(c)});
  try {
    sim::synth::synthesize_to_file(script, {}, performed_path);
    out.performed = grade_session(prep, performed_path);
    out.has_performed = true;
    expect_status(out, ex, out.performed, "performed", TaskStatus::Correct);
  } catch (const Error& e) {
    out.findings.push_back(std::string("note  performed: the reference cannot be performed with pen and PIP (") +
                           e.what() + "); checked as commands only");
  }
  return out;
}

}  // namespace c3d::grader
