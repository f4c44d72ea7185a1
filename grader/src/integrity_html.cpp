#include "integrity_html.h"

#include "c3d/grader/verification_output.h"
#include "html_text.h"

namespace c3d::grader {

namespace {

std::string pair_anchor(std::size_t k) { return "copy" + std::to_string(k + 1); }

std::string verification_html(const SessionVerification& v) {
  const std::string mark = verification_mark(v);
  if (mark.empty()) return "";
  return " <span class=\"" + std::string(v.verified() ? "correct" : "wrong") + "\" title=\"" + html_escape(v.message) +
         "\">" + html_escape(mark) + "</span>";
}

}  // namespace

std::string integrity_marks_html(const std::vector<SessionResult>& results, std::size_t index,
                                 const std::vector<CopyFinding>& copies) {
  std::string s = verification_html(results[index].verification);
  for (std::size_t k = 0; k < copies.size(); ++k) {
    const auto& f = copies[k];
    if (f.first != index && f.second != index) continue;
    const std::size_t other = f.first == index ? f.second : f.first;
    s += " <a class=\"static\" href=\"index.html#" + pair_anchor(k) + "\" title=\"" + html_escape(f.description) +
         "\">shares with " + html_escape(results[other].student) + "</a>";
  }
  return s;
}

std::string integrity_section_html(const std::vector<SessionResult>& results, const std::vector<CopyFinding>& copies) {
  std::string s = "<h2>Integrity</h2>\n<p>" + html_escape(signatures_summary(results)) + ".</p>\n";
  if (copies.empty()) return s + "<p>No two sessions share more than chance allows.</p>\n";
  s += "<p>Sessions that share more than chance allows (the teacher decides; no grade was changed):</p>\n"
       "<table id=\"copies\"><tr><th>pair</th><th>sessions</th><th>what they share</th></tr>\n";
  for (std::size_t k = 0; k < copies.size(); ++k) {
    const auto& f = copies[k];
    const auto& a = results[f.first];
    const auto& b = results[f.second];
    s += "<tr id=\"" + pair_anchor(k) + "\"><td>" + std::to_string(k + 1) + "</td><td>" + html_escape(a.student) +
         " <code>" + html_escape(a.path) + "</code><br>" + html_escape(b.student) + " <code>" + html_escape(b.path) +
         "</code></td><td>" + html_escape(f.description) + "</td></tr>\n";
  }
  return s + "</table>\n";
}

std::string student_integrity_html(const std::vector<SessionResult>& results, std::size_t index,
                                   const std::vector<CopyFinding>& copies) {
  const auto& v = results[index].verification;
  std::string s;
  if (v.status == VerificationStatus::NotChecked)
    s += "<p>Signature: not checked (graded without the class key).</p>\n";
  else
    s += "<p>Signature: <span class=\"" + std::string(v.verified() ? "correct" : "wrong") + "\">" +
         html_escape(std::string(verification_name(v.status))) + "</span>: " + html_escape(v.message) + "</p>\n";
  for (const auto& f : copies) {
    if (f.first != index && f.second != index) continue;
    const auto& other = results[f.first == index ? f.second : f.first];
    s += "<p class=\"static\">Shares with " + html_escape(other.student) + " (<code>" + html_escape(other.path) +
         "</code>): " + html_escape(f.description) + ".</p>\n";
  }
  return s;
}

}  // namespace c3d::grader
