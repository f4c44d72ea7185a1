// `c3d-grade report GRADEBOOK -o DIR`: the class overview from the gradebook,
// one table per exercise with each student's latest attempt.
#include <filesystem>
#include <fstream>
#include <sstream>

#include "c3d/grader/gradebook.h"
#include "c3d/grader/result_output.h"
#include "html_text.h"
#include "process_section.h"

namespace c3d::grader {

namespace {

/// Beside the student: how the attempt's session was verified, if it was.
std::string stored_verification_html(const GradebookEntry& e) {
  if (e.verification.empty() || e.verification == "not checked") return "";
  return " <span class=\"" + std::string(e.verification == "verified" ? "correct" : "wrong") + "\" title=\"" +
         html_escape(e.verification_message) + "\">" +
         html_escape(e.verification == "verified" ? "signed: verified" : "NOT VERIFIED: " + e.verification) + "</span>";
}

}  // namespace

void write_gradebook_report(const std::string& gradebook_path, const std::string& dir) {
  const Gradebook book(gradebook_path);
  const auto entries = book.overview();
  std::ostringstream o;
  o << html_page_start("Class overview") << "<h1>Class overview</h1>\n<p>Gradebook <code>" << html_escape(gradebook_path)
    << "</code>: " << book.gradings() << " gradings; each student's latest attempt per exercise.</p>\n";
  std::string current;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const auto& e = entries[i];
    if (e.exercise != current) {
      if (!current.empty()) o << "</table>\n";
      current = e.exercise;
      o << "<h2>" << html_escape(e.title) << " <code>" << html_escape(e.exercise) << "</code></h2>\n"
        << "<table class=\"exercise\"><tr><th>student</th><th>score</th><th>tasks</th><th>how it went</th><th>attempts</th><th>grading</th></tr>\n";
    }
    o << "<tr><td>" << html_escape(e.student) << stored_verification_html(e) << "</td><td>" << short_number(e.score) << " / " << short_number(e.max_score)
      << "</td><td>";
    if (!e.graded) o << "not graded: " << html_escape(e.error);
    else {
      o << "<table>";
      for (std::size_t k = 0; k < e.tasks.size(); ++k)
        o << "<tr><td>" << html_escape(e.tasks[k].first) << "</td>" << status_cell(e.tasks[k].second) << "<td>"
          << html_escape(e.tasks[k].second == "correct" ? "" : e.notes[k]) << "</td></tr>";
      o << "</table>";
    }
    o << "</td><td>";
    if (e.process)
      o << short_number(e.process->time_on_task) << " s on task, " << short_number(e.process->idle_time) << " s idle; "
        << e.process->commands << " commands, " << e.process->undos << " undo, " << e.process->redos << " redo, "
        << e.process->drags << " drags, " << e.process->pip_errors << " PIP errors, " << e.process->checks.size()
        << " checks" << (e.process->checks.empty() ? "" : " (" + html_escape(check_answers_text(e.process->checks)) + ")");
    o << "</td><td>" << e.attempts << "</td><td>" << e.grading << "</td></tr>\n";
  }
  if (!current.empty()) o << "</table>\n";
  if (entries.empty()) o << "<p>No attempts recorded yet.</p>\n";
  o << html_page_end();
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  std::ofstream out(std::filesystem::path(dir) / "index.html", std::ios::binary | std::ios::trunc);
  out << o.str();
  if (!out) throw GradebookError(dir + "/index.html: cannot write");
}

}  // namespace c3d::grader
