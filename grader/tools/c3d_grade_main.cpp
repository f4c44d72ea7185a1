// c3d-grade: grades a class's sessions against an exercise (docs/grader.md).
//   c3d-grade EXERCISE.json SESSION... [--json F] [--junit F] [--db F] [--report DIR [--videos auto|on|off]]
//             [--require-correct] [--key-file F [--require-signed]]
//   c3d-grade report GRADEBOOK.sqlite -o DIR
//   c3d-grade selftest EXERCISE.json [--dir DIR]
//   c3d-grade make-session EXERCISE.json ANSWER.jsonl --student NAME -o SESSION
// Exit: 0 grading ran; 1 --require-correct and a task not correct, or an
// output could not be written; 2 a bad exercise or usage; 3 --require-signed
// and a session did not verify under the class key.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "c3d/core/journal/key_file.h"
#include "c3d/core/scene_reader.h"
#include "c3d/core/tools/subcommand_runner.h"
#include "c3d/grader/batch.h"
#include "c3d/grader/command_session.h"
#include "c3d/grader/copy_detection.h"
#include "c3d/grader/gradebook.h"
#include "c3d/grader/html_report.h"
#include "c3d/grader/place_by_eye.h"
#include "c3d/grader/result_output.h"
#include "c3d/grader/selftest.h"

namespace {

using namespace c3d::grader;

bool write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out) {
    std::cerr << "c3d-grade: cannot write " << path << "\n";
    return false;
  }
  return true;
}

/// A bar on stderr, only when stderr is a terminal (logs stay clean).
void progress_bar(std::size_t done, std::size_t total) {
  constexpr int kWidth = 30;
  const int filled = total ? static_cast<int>(kWidth * done / total) : kWidth;
  std::cerr << "\r[" << std::string(filled, '#') << std::string(kWidth - filled, ' ') << "] " << done << "/" << total
            << " sessions" << (done == total ? "\n" : "") << std::flush;
}

struct GradeArgs {
  std::string exercise_path, json_path, junit_path, db_path, report_dir, key_file;
  std::vector<std::string> session_args;
  std::string videos = "auto";
  bool require_correct = false, quiet = false, no_pictures = false, require_signed = false;
  int threads = 2;
};

int grade(const GradeArgs& a) {
  PreparedExercise prep;
  std::vector<std::string> sessions;
  try {
    prep = prepare_exercise(load_exercise(a.exercise_path));
    sessions = collect_sessions(a.session_args);
  } catch (const ExerciseError& e) {
    std::cerr << "c3d-grade: " << e.what() << "\n";
    return 2;
  } catch (const c3d::Error& e) {
    std::cerr << "c3d-grade: " << e.what() << "\n";
    return 2;
  }
  BatchOptions options;
  options.threads = a.threads;
  if (!a.key_file.empty()) {
    try {
      options.key = c3d::journal::read_key_file(a.key_file);
    } catch (const c3d::Error& e) {
      std::cerr << "c3d-grade: " << e.what() << "\n";
      return 2;
    }
  }
  if (isatty(STDERR_FILENO)) options.progress = progress_bar;
  std::vector<std::shared_ptr<c3d::Construction>> finals;
  const auto results = grade_batch(prep, sessions, options, a.report_dir.empty() ? nullptr : &finals);
  std::vector<SessionFingerprint> fingerprints;
  for (const auto& s : sessions) fingerprints.push_back(fingerprint_session(s, prep.exercise));
  const std::vector<CopyFinding> copies = find_copies(fingerprints);
  if (!a.quiet) std::cout << results_to_text(prep.exercise, results) << copies_to_text(fingerprints, copies);
  bool ok = true;
  if (!a.json_path.empty()) {
    auto j = results_to_json(prep.exercise, results);
    j["copies"] = copies_to_json(fingerprints, copies);
    ok &= write_file(a.json_path, j.dump(2) + "\n");
  }
  if (!a.junit_path.empty()) ok &= write_file(a.junit_path, results_to_junit(prep.exercise, results));
  try {
    if (!a.db_path.empty()) {
      Gradebook book(a.db_path);
      const int64_t n = book.record(prep.exercise, results);
      if (!a.quiet) std::cout << "gradebook " << a.db_path << ": grading " << n << " recorded\n";
    }
    if (!a.report_dir.empty()) {
      ReportOptions ro;
      ro.pictures = !a.no_pictures;
      ro.videos = a.videos == "on"    ? ReportOptions::Videos::On
                  : a.videos == "off" ? ReportOptions::Videos::Off
                                      : ReportOptions::Videos::Auto;
      ro.copies = copies;
      write_html_report(a.report_dir, prep, results, finals, ro);
      if (!a.quiet) std::cout << "report: " << a.report_dir << "/index.html\n";
    }
  } catch (const c3d::Error& e) {
    std::cerr << "c3d-grade: " << e.what() << "\n";
    ok = false;
  }
  if (!ok) return 1;
  if (a.require_signed)
    for (const auto& r : results)
      if (!r.verification.verified()) return 3;
  if (a.require_correct)
    for (const auto& r : results)
      if (!r.all_correct()) return 1;
  return 0;
}

c3d::tools::Runner add_grade_command(CLI::App& app) {
  auto a = std::make_shared<GradeArgs>();
  CLI::App* cmd = app.add_subcommand("grade", "grade sessions against an exercise (the default subcommand)");
  cmd->add_option("exercise", a->exercise_path, "exercise file (JSON)")->required();
  cmd->add_option("sessions", a->session_args, "session files (.jsonl, .sqlite) or folders of them")->required();
  cmd->add_option("--json", a->json_path, "write the full result as JSON");
  cmd->add_option("--junit", a->junit_path, "write JUnit XML: one test case per session and task");
  cmd->add_option("--db", a->db_path, "record the grading in this gradebook (SQLite)");
  cmd->add_option("--report", a->report_dir, "write the HTML report into this folder");
  cmd->add_option("--threads", a->threads, "sessions graded in parallel")->check(CLI::Range(1, 64));
  cmd->add_flag("--require-correct", a->require_correct, "exit 1 unless every task of every session is correct");
  auto* key_option = cmd->add_option(
      "--key-file", a->key_file, "the class key: grade only sessions signed with it by a recorder (docs/grader.md)");
  cmd->add_flag("--require-signed", a->require_signed, "exit 3 unless every session verifies under the class key")
      ->needs(key_option);
  cmd->add_flag("--quiet", a->quiet, "no summary on standard output");
  cmd->add_flag("--no-pictures", a->no_pictures, "report without rendered pictures");
  cmd->add_option("--videos", a->videos,
                  "the session's video on each student's page: on, off, or auto (on when the report has pictures "
                  "and the videos are cheap; docs/grader.md)")
      ->check(CLI::IsMember({"auto", "on", "off"}));
  cmd->footer("Other subcommands: c3d-grade report GRADEBOOK -o DIR | selftest EXERCISE.json | make-session ...");
  return [a] { return grade(*a); };
}

int report(const std::string& db, const std::string& dir) {
  try {
    write_gradebook_report(db, dir);
  } catch (const c3d::Error& e) {
    std::cerr << "c3d-grade report: " << e.what() << "\n";
    return 1;
  }
  std::cout << "report: " << dir << "/index.html\n";
  return 0;
}

c3d::tools::Runner add_report_command(CLI::App& app) {
  auto db = std::make_shared<std::string>(), dir = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("report", "the class overview of a gradebook as HTML");
  cmd->add_option("gradebook", *db, "gradebook (SQLite) written by c3d-grade --db")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", *dir, "output folder")->required();
  return [db, dir] { return report(*db, *dir); };
}

int selftest(const std::string& exercise_path, std::string dir) {
  try {
    const PreparedExercise prep = prepare_exercise(load_exercise(exercise_path));
    if (dir.empty())
      dir = (std::filesystem::temp_directory_path() / ("c3d-selftest-" + std::to_string(getpid()))).string();
    const SelftestResult r = run_selftest(prep, dir);
    for (const auto& line : r.findings) std::cout << line << "\n";
    std::cout << (r.passed ? "selftest passed" : "selftest FAILED") << " (" << prep.exercise.id << ", sessions in "
              << dir << ")\n";
    return r.passed ? 0 : 1;
  } catch (const ExerciseError& e) {
    std::cerr << "c3d-grade selftest: " << e.what() << "\n";
    return 2;
  } catch (const c3d::Error& e) {
    std::cerr << "c3d-grade selftest: " << e.what() << "\n";
    return 1;
  }
}

struct MakeSessionArgs {
  std::string exercise_path, answer_path, student, out;
  bool place_reference = false;
};

int make_session(const MakeSessionArgs& a) {
  try {
    const Exercise ex = load_exercise(a.exercise_path);
    std::vector<nlohmann::json> commands;
    if (!a.answer_path.empty()) {
      std::ifstream in(a.answer_path);
      c3d::read_scene(in, [&](std::size_t, const nlohmann::json& c) { commands.push_back(c); });
    }
    if (a.place_reference) {
      const PreparedExercise prep = prepare_exercise(ex);
      for (std::size_t i = 0; i < ex.tasks.size(); ++i) {
        if (!prep.given_references[i]) continue;
        const auto placed = commands_placing(*prep.given_references[i], "placed_" + std::to_string(i + 1));
        commands.insert(commands.end(), placed.begin(), placed.end());
      }
    }
    write_command_session(a.out, ex, a.student, commands);
  } catch (const ExerciseError& e) {
    std::cerr << "c3d-grade make-session: " << e.what() << "\n";
    return 2;
  } catch (const c3d::LineError& e) {
    std::cerr << a.answer_path << ":" << e.line() << ": " << e.what() << "\n";
    return 1;
  } catch (const c3d::Error& e) {
    std::cerr << "c3d-grade make-session: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

c3d::tools::Runner add_selftest_command(CLI::App& app) {
  auto exercise = std::make_shared<std::string>(), dir = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("selftest", "a constructed session must grade correct, a placed one static");
  cmd->add_option("exercise", *exercise, "exercise file (JSON)")->required();
  cmd->add_option("--dir", *dir, "where to write the synthesized sessions (default: a temporary folder)");
  return [exercise, dir] { return selftest(*exercise, *dir); };
}

c3d::tools::Runner add_make_session_command(CLI::App& app) {
  auto a = std::make_shared<MakeSessionArgs>();
  CLI::App* cmd =
      app.add_subcommand("make-session", "a command session of the given commands and a student's answer");
  cmd->add_option("exercise", a->exercise_path, "exercise file (JSON)")->required();
  cmd->add_option("answer", a->answer_path, "the student's commands (JSON Lines, after the given ones)")
      ->check(CLI::ExistingFile);
  cmd->add_flag("--place-reference", a->place_reference,
                "then place every task's reference answer by eye (free points at its numbers)");
  cmd->add_option("--student", a->student, "student name for the header")->required();
  cmd->add_option("-o,--output", a->out, "session file to write (.jsonl or .sqlite)")->required();
  return [a] { return make_session(*a); };
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"c3d-grade: grade sessions against an exercise (docs/grader.md)"};
  // Grading is the default: `c3d-grade EXERCISE SESSION...` is `c3d-grade grade EXERCISE SESSION...`.
  std::vector<const char*> args(argv, argv + argc);
  const std::string first = argc > 1 ? argv[1] : "";
  if (first != "grade" && first != "report" && first != "selftest" && first != "make-session")
    args.insert(args.begin() + 1, "grade");
  return c3d::tools::run_subcommands(app, static_cast<int>(args.size()), args.data(),
                                     {add_grade_command, add_report_command, add_selftest_command,
                                      add_make_session_command});
}
