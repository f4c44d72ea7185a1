// c3d-grade: grades a class's sessions against an exercise (docs/grader.md).
//   c3d-grade EXERCISE.json SESSION... [--json F] [--junit F] [--db F] [--report DIR] [--require-correct]
//             [--key-file F [--require-signed]]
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
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "c3d/core/journal/key_file.h"
#include "c3d/core/scene_reader.h"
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

int parse_error(CLI::App& app, const CLI::ParseError& e) {
  app.exit(e);
  return e.get_exit_code() == 0 ? 0 : 2;
}

int grade_main(int argc, char** argv) {
  CLI::App app{"c3d-grade: grade sessions against an exercise (docs/grader.md)"};
  std::string exercise_path, json_path, junit_path, db_path, report_dir, key_file;
  std::vector<std::string> session_args;
  bool require_correct = false, quiet = false, no_pictures = false, require_signed = false;
  int threads = 2;
  app.add_option("exercise", exercise_path, "exercise file (JSON)")->required();
  app.add_option("sessions", session_args, "session files (.jsonl, .sqlite) or folders of them")->required();
  app.add_option("--json", json_path, "write the full result as JSON");
  app.add_option("--junit", junit_path, "write JUnit XML: one test case per session and task");
  app.add_option("--db", db_path, "record the grading in this gradebook (SQLite)");
  app.add_option("--report", report_dir, "write the HTML report into this folder");
  app.add_option("--threads", threads, "sessions graded in parallel")->check(CLI::Range(1, 64));
  app.add_flag("--require-correct", require_correct, "exit 1 unless every task of every session is correct");
  auto* key_option = app.add_option("--key-file", key_file,
                                    "the class key: grade only sessions signed with it by a recorder (docs/grader.md)");
  app.add_flag("--require-signed", require_signed, "exit 3 unless every session verifies under the class key")
      ->needs(key_option);
  app.add_flag("--quiet", quiet, "no summary on standard output");
  app.add_flag("--no-pictures", no_pictures, "report without rendered pictures");
  app.footer("Subcommands: c3d-grade report GRADEBOOK -o DIR | selftest EXERCISE.json | make-session ...");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return parse_error(app, e);
  }
  PreparedExercise prep;
  std::vector<std::string> sessions;
  try {
    prep = prepare_exercise(load_exercise(exercise_path));
    sessions = collect_sessions(session_args);
  } catch (const ExerciseError& e) {
    std::cerr << "c3d-grade: " << e.what() << "\n";
    return 2;
  } catch (const c3d::Error& e) {
    std::cerr << "c3d-grade: " << e.what() << "\n";
    return 2;
  }
  BatchOptions options;
  options.threads = threads;
  if (!key_file.empty()) {
    try {
      options.key = c3d::journal::read_key_file(key_file);
    } catch (const c3d::Error& e) {
      std::cerr << "c3d-grade: " << e.what() << "\n";
      return 2;
    }
  }
  if (isatty(STDERR_FILENO)) options.progress = progress_bar;
  std::vector<std::shared_ptr<c3d::Construction>> finals;
  const auto results = grade_batch(prep, sessions, options, report_dir.empty() ? nullptr : &finals);
  std::vector<SessionFingerprint> fingerprints;
  for (const auto& s : sessions) fingerprints.push_back(fingerprint_session(s, prep.exercise));
  const std::vector<CopyFinding> copies = find_copies(fingerprints);
  if (!quiet) std::cout << results_to_text(prep.exercise, results) << copies_to_text(fingerprints, copies);
  bool ok = true;
  if (!json_path.empty()) {
    auto j = results_to_json(prep.exercise, results);
    j["copies"] = copies_to_json(fingerprints, copies);
    ok &= write_file(json_path, j.dump(2) + "\n");
  }
  if (!junit_path.empty()) ok &= write_file(junit_path, results_to_junit(prep.exercise, results));
  try {
    if (!db_path.empty()) {
      Gradebook book(db_path);
      const int64_t n = book.record(prep.exercise, results);
      if (!quiet) std::cout << "gradebook " << db_path << ": grading " << n << " recorded\n";
    }
    if (!report_dir.empty()) {
      ReportOptions ro;
      ro.pictures = !no_pictures;
      ro.copies = copies;
      write_html_report(report_dir, prep, results, finals, ro);
      if (!quiet) std::cout << "report: " << report_dir << "/index.html\n";
    }
  } catch (const c3d::Error& e) {
    std::cerr << "c3d-grade: " << e.what() << "\n";
    ok = false;
  }
  if (!ok) return 1;
  if (require_signed)
    for (const auto& r : results)
      if (!r.verification.verified()) return 3;
  if (require_correct)
    for (const auto& r : results)
      if (!r.all_correct()) return 1;
  return 0;
}

int report_main(int argc, char** argv) {
  CLI::App app{"c3d-grade report: the class overview of a gradebook as HTML"};
  std::string db, dir;
  app.add_option("gradebook", db, "gradebook (SQLite) written by c3d-grade --db")->required()->check(CLI::ExistingFile);
  app.add_option("-o,--output", dir, "output folder")->required();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return parse_error(app, e);
  }
  try {
    write_gradebook_report(db, dir);
  } catch (const c3d::Error& e) {
    std::cerr << "c3d-grade report: " << e.what() << "\n";
    return 1;
  }
  std::cout << "report: " << dir << "/index.html\n";
  return 0;
}

int selftest_main(int argc, char** argv) {
  CLI::App app{"c3d-grade selftest: a constructed session must grade correct, a placed one static"};
  std::string exercise_path, dir;
  app.add_option("exercise", exercise_path, "exercise file (JSON)")->required();
  app.add_option("--dir", dir, "where to write the synthesized sessions (default: a temporary folder)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return parse_error(app, e);
  }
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

int make_session_main(int argc, char** argv) {
  CLI::App app{"c3d-grade make-session: a command session of the given commands and a student's answer"};
  std::string exercise_path, answer_path, student, out;
  bool place_reference = false;
  app.add_option("exercise", exercise_path, "exercise file (JSON)")->required();
  app.add_option("answer", answer_path, "the student's commands (JSON Lines, after the given ones)")
      ->check(CLI::ExistingFile);
  app.add_flag("--place-reference", place_reference,
               "then place every task's reference answer by eye (free points at its numbers)");
  app.add_option("--student", student, "student name for the header")->required();
  app.add_option("-o,--output", out, "session file to write (.jsonl or .sqlite)")->required();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return parse_error(app, e);
  }
  try {
    const Exercise ex = load_exercise(exercise_path);
    std::vector<nlohmann::json> commands;
    if (!answer_path.empty()) {
      std::ifstream in(answer_path);
      c3d::read_scene(in, [&](std::size_t, const nlohmann::json& c) { commands.push_back(c); });
    }
    if (place_reference) {
      const PreparedExercise prep = prepare_exercise(ex);
      for (std::size_t i = 0; i < ex.tasks.size(); ++i) {
        if (!prep.given_references[i]) continue;
        const auto placed = commands_placing(*prep.given_references[i], "placed_" + std::to_string(i + 1));
        commands.insert(commands.end(), placed.begin(), placed.end());
      }
    }
    write_command_session(out, ex, student, commands);
  } catch (const ExerciseError& e) {
    std::cerr << "c3d-grade make-session: " << e.what() << "\n";
    return 2;
  } catch (const c3d::LineError& e) {
    std::cerr << answer_path << ":" << e.line() << ": " << e.what() << "\n";
    return 1;
  } catch (const c3d::Error& e) {
    std::cerr << "c3d-grade make-session: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string first = argc > 1 ? argv[1] : "";
  if (first == "report") return report_main(argc - 1, argv + 1);
  if (first == "selftest") return selftest_main(argc - 1, argv + 1);
  if (first == "make-session") return make_session_main(argc - 1, argv + 1);
  return grade_main(argc, argv);
}
