#include "c3d/core/number_text.h"
#include "c3d/grader/result_output.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "c3d/grader/verification_output.h"

namespace c3d::grader {

namespace {

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char ch : s) {
    switch (ch) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        // XML 1.0 forbids most control characters even escaped.
        if (static_cast<unsigned char>(ch) < 0x20 && ch != '\n' && ch != '\t' && ch != '\r') out += '?';
        else out += ch;
    }
  }
  return out;
}

std::size_t count_status(const std::vector<SessionResult>& results, TaskStatus s) {
  std::size_t n = 0;
  for (const auto& r : results)
    for (const auto& t : r.tasks) n += t.status == s && r.graded;
  return n;
}

}  // namespace

std::string short_number(double v) {
  if (!std::isfinite(v)) return "-";
  return number_text(v, 3);
}

nlohmann::ordered_json task_to_json(const TaskResult& t) {
  nlohmann::ordered_json j;
  j["name"] = t.name;
  j["status"] = std::string(status_name(t.status));
  j["points"] = t.points;
  j["earned"] = t.earned;
  if (!t.object_id.empty()) {
    j["object"] = {{"id", t.object_id}, {"command", t.command}};
    j["error"] = std::isfinite(t.error) ? nlohmann::ordered_json(t.error) : nlohmann::ordered_json(nullptr);
    j["field"] = t.field;
  } else {
    j["object"] = nullptr;
  }
  j["trials"] = {{"held", t.trials_held}, {"total", t.trials}};
  nlohmann::ordered_json drag = {{"states", t.drag_states}, {"held", t.drag_held}};
  if (t.drag_failure)
    drag["first_failure"] = {{"t", t.drag_failure->t}, {"seq", t.drag_failure->seq}, {"moved", t.drag_failure->moved}};
  j["drag"] = drag;
  j["note"] = t.note;
  return j;
}

nlohmann::ordered_json session_to_json(const SessionResult& s) {
  nlohmann::ordered_json j;
  j["session"] = s.path;
  j["student"] = s.student;
  j["graded"] = s.graded;
  if (!s.graded) j["error"] = s.error;
  j["score"] = s.score;
  j["max_score"] = s.max_score;
  j["records"] = s.records;
  j["commands"] = s.commands;
  j["work"] = s.work;
  j["digest"] = s.session_digest;
  j["warnings"] = s.warnings;
  if (!s.forbidden.empty()) j["forbidden"] = s.forbidden;
  j["verification"] = verification_to_json(s.verification);
  nlohmann::ordered_json tasks = nlohmann::ordered_json::array();
  for (const auto& t : s.tasks) tasks.push_back(task_to_json(t));
  j["tasks"] = std::move(tasks);
  if (s.graded) j["process"] = process_to_json(s.process);
  return j;
}

nlohmann::ordered_json results_to_json(const Exercise& ex, const std::vector<SessionResult>& results) {
  nlohmann::ordered_json j;
  j["format"] = "c3d-grade";
  j["version"] = 1;
  j["exercise"] = {{"id", ex.id}, {"title", ex.title}, {"digest", ex.source_digest},
                   {"max_score", ex.max_score()}, {"trials", ex.trials}, {"seed", ex.seed}};
  nlohmann::ordered_json sessions = nlohmann::ordered_json::array();
  for (const auto& r : results) sessions.push_back(session_to_json(r));
  j["sessions"] = std::move(sessions);
  std::size_t broken = 0;
  for (const auto& r : results) broken += !r.graded;
  j["summary"] = {{"sessions", results.size()},
                  {"not_graded", broken},
                  {"correct", count_status(results, TaskStatus::Correct)},
                  {"static", count_status(results, TaskStatus::Static)},
                  {"wrong", count_status(results, TaskStatus::Wrong)},
                  {"missing", count_status(results, TaskStatus::Missing)},
                  {"signatures", signatures_to_json(results)}};
  return j;
}

std::string results_to_junit(const Exercise& ex, const std::vector<SessionResult>& results) {
  std::ostringstream x;
  std::size_t tests = 0, failures = 0, errors = 0;
  for (const auto& r : results) {
    tests += r.tasks.size();
    for (const auto& t : r.tasks) {
      if (!r.graded) ++errors;
      else if (t.status != TaskStatus::Correct) ++failures;
    }
  }
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  x << "<testsuites name=\"" << xml_escape(ex.id) << "\" tests=\"" << tests << "\" failures=\"" << failures
    << "\" errors=\"" << errors << "\">\n";
  for (const auto& r : results) {
    std::size_t f = 0;
    for (const auto& t : r.tasks) f += r.graded && t.status != TaskStatus::Correct;
    x << "  <testsuite name=\"" << xml_escape(r.student) << "\" tests=\"" << r.tasks.size() << "\" failures=\"" << f
      << "\" errors=\"" << (r.graded ? 0 : r.tasks.size()) << "\" file=\"" << xml_escape(r.path) << "\">\n";
    for (const auto& t : r.tasks) {
      x << "    <testcase classname=\"" << xml_escape(ex.id + "." + r.student) << "\" name=\"" << xml_escape(t.name)
        << "\"";
      if (r.graded && t.status == TaskStatus::Correct) {
        x << "/>\n";
        continue;
      }
      x << ">\n";
      if (!r.graded) {
        x << "      <error message=\"" << xml_escape(r.error) << "\"/>\n";
      } else {
        std::string msg = std::string(status_name(t.status));
        if (!t.object_id.empty()) msg += " (" + t.object_id + ")";
        if (!t.note.empty()) msg += ": " + t.note;
        x << "      <failure type=\"" << status_name(t.status) << "\" message=\"" << xml_escape(msg) << "\"/>\n";
      }
      x << "    </testcase>\n";
    }
    x << "  </testsuite>\n";
  }
  x << "</testsuites>\n";
  return x.str();
}

std::string results_to_text(const Exercise& ex, const std::vector<SessionResult>& results) {
  std::ostringstream o;
  o << ex.title << " (" << ex.id << "): " << results.size() << " session" << (results.size() == 1 ? "" : "s") << ", "
    << ex.trials << " trials each\n";
  for (const auto& r : results) {
    o << "\n" << r.student << "  " << short_number(r.score) << " / " << short_number(r.max_score) << "  (" << r.path
      << ")\n";
    if (const std::string mark = verification_mark(r.verification); !mark.empty())
      o << "  " << mark << (r.verification.verified() ? ": " + r.verification.message : "") << "\n";
    if (!r.graded) {
      o << "  NOT GRADED: " << r.error << "\n";
      continue;
    }
    for (const auto& w : r.warnings) o << "  warning: " << w << "\n";
    for (const auto& f : r.forbidden) o << "  forbidden: " << f << "\n";
    for (const auto& t : r.tasks) {
      char status[16];
      std::snprintf(status, sizeof status, "%-8s", std::string(status_name(t.status)).c_str());
      o << "  " << status << t.name;
      if (!t.object_id.empty()) {
        o << "  [" << t.object_id;
        if (t.command.is_object() && t.command.contains("op")) o << ": " << t.command["op"].get<std::string>();
        o << "]";
        if (t.status == TaskStatus::Wrong) o << " error " << short_number(t.error) << " in " << t.field;
        if (t.trials > 0 && t.status != TaskStatus::Wrong) o << " trials " << t.trials_held << "/" << t.trials;
        if (t.drag_states > 0) o << " drag " << t.drag_held << "/" << t.drag_states;
      }
      o << "\n";
      if (!t.note.empty() && t.status != TaskStatus::Correct) o << "           " << t.note << "\n";
    }
  }
  std::size_t broken = 0;
  for (const auto& r : results) broken += !r.graded;
  o << "\ntasks: " << count_status(results, TaskStatus::Correct) << " correct, " << count_status(results, TaskStatus::Static)
    << " static, " << count_status(results, TaskStatus::Wrong) << " wrong, " << count_status(results, TaskStatus::Missing)
    << " missing";
  if (broken) o << "; " << broken << " session" << (broken == 1 ? "" : "s") << " not graded";
  o << "\n" << signatures_summary(results) << "\n";
  return o.str();
}

}  // namespace c3d::grader
