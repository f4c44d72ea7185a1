#include "process_section.h"

#include <algorithm>
#include <sstream>

#include "c3d/grader/result_output.h"
#include "html_text.h"

namespace c3d::grader {

namespace {

constexpr int kWidth = 640, kHeight = 46, kMargin = 8;

const char* colour_of(journal::TimelineEntry::Kind k) {
  using K = journal::TimelineEntry::Kind;
  switch (k) {
    case K::Create: return "#2b6cd4";
    case K::Edit: return "#888888";
    case K::Undo:
    case K::Redo: return "#e08a00";
    case K::Drag: return "#2e9e44";
    case K::Error: return "#d42b2b";
    case K::Menu: return "#8a4fd4";
  }
  return "#000000";
}

std::string seconds_text(double s) { return short_number(s) + " s"; }

std::string optional_seconds(const std::optional<double>& v) { return v ? seconds_text(*v) : "-"; }

}  // namespace

std::string check_answers_text(const std::vector<journal::CheckAnswer>& answers) {
  std::string s;
  for (const auto& c : answers) {
    if (!s.empty()) s += ", ";
    s += std::to_string(c.n) + ": " +
         (c.graded ? std::to_string(c.done) + "/" + std::to_string(c.total) + " done" : std::string("not graded"));
  }
  return s;
}

namespace {

}  // namespace

std::string timeline_svg(const journal::UserActivity& user, double from, double to) {
  if (user.timeline.empty()) return "";
  if (!(to > from)) to = from + 1;
  const double scale = (kWidth - 2 * kMargin) / (to - from);
  auto x = [&](double t) { return kMargin + std::clamp(t - from, 0.0, to - from) * scale; };
  std::ostringstream s;
  s.precision(5);
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"timeline\" width=\"" << kWidth << "\" height=\"" << kHeight
    << "\" viewBox=\"0 0 " << kWidth << " " << kHeight << "\">";
  s << "<title>user " << user.user << ": " << user.timeline.size() << " events from t " << short_number(from) << " s to "
    << short_number(to) << " s</title>";
  s << "<line x1=\"" << kMargin << "\" y1=\"30\" x2=\"" << kWidth - kMargin
    << "\" y2=\"30\" stroke=\"#bbbbbb\" stroke-width=\"1\"/>";
  for (const auto& e : user.timeline) {
    const char* colour = colour_of(e.kind);
    const std::string tip = "<title>" + html_escape(std::string(journal::timeline_kind_name(e.kind))) + " " +
                            html_escape(e.text) + " at " + short_number(e.t) + " s</title>";
    if (e.kind == journal::TimelineEntry::Kind::Drag) {
      s << "<rect class=\"drag\" x=\"" << x(e.t) << "\" y=\"24\" width=\"" << std::max(2.0, x(e.end) - x(e.t))
        << "\" height=\"12\" fill=\"" << colour << "\">" << tip << "</rect>";
    } else {
      const bool error = e.kind == journal::TimelineEntry::Kind::Error;
      s << "<rect class=\"" << journal::timeline_kind_name(e.kind) << "\" x=\"" << x(e.t) - 1 << "\" y=\""
        << (error ? 4 : 18) << "\" width=\"2\" height=\"" << (error ? 36 : 24) << "\" fill=\"" << colour << "\">" << tip
        << "</rect>";
    }
  }
  s << "</svg>";
  return s.str();
}

std::string process_section_html(const ProcessMetrics& process) {
  if (process.users.empty()) return "";
  double from = process.start, to = process.start;
  for (const auto& u : process.users) {
    from = std::min(from, u.first_t);
    to = std::max(to, u.last_t);
    for (const auto& e : u.timeline) to = std::max(to, e.end);
  }
  std::ostringstream p;
  p << "<h2>How it went</h2>\n<table id=\"process\"><tr><th>user</th><th>time on task</th><th>idle</th>"
       "<th>commands</th><th>undo / redo</th><th>drags (path)</th><th>PIP errors</th><th>menus opened</th>"
       "<th>checks</th><th>timeline</th></tr>\n";
  for (const auto& u : process.users) {
    std::string menus;
    for (const auto& m : u.menus) menus += (menus.empty() ? "" : ", ") + m;
    p << "<tr><td>" << u.user << "</td><td>" << seconds_text(u.time_on_task) << "</td><td>" << seconds_text(u.idle_time)
      << "</td><td>" << u.commands << "</td><td>" << u.undos << " / " << u.redos << "</td><td>" << u.drags << " ("
      << short_number(u.drag_path) << " m)</td><td>" << u.pip_errors << "</td><td>" << u.menu_opens
      << (menus.empty() ? "" : " (" + html_escape(menus) + ")") << "</td><td class=\"checks\">" << u.checks
      << (u.check_answers.empty() ? "" : " (" + html_escape(check_answers_text(u.check_answers)) + ")") << "</td><td>"
      << timeline_svg(u, from, to)
      << "</td></tr>\n";
  }
  p << "</table>\n<table id=\"task-process\"><tr><th>task</th><th>object made at</th><th>right from</th>"
       "<th>time to right</th><th>time on task</th><th>commands</th></tr>\n";
  for (const auto& t : process.tasks)
    p << "<tr><td>" << html_escape(t.task) << "</td><td>" << optional_seconds(t.made_t) << "</td><td>"
      << optional_seconds(t.correct_t) << "</td><td>" << optional_seconds(t.time_to_correct) << "</td><td>"
      << (t.made_t ? seconds_text(t.time_on_task) : "-") << "</td><td>" << t.commands << "</td></tr>\n";
  p << "</table>\n<p>Times are session seconds; the student started at " << seconds_text(process.start)
    << ". Timeline: <span style=\"color:#2b6cd4\">made</span>, <span style=\"color:#888888\">set or deleted</span>, "
       "<span style=\"color:#e08a00\">undo or redo</span>, <span style=\"color:#2e9e44\">drag</span>, "
       "<span style=\"color:#8a4fd4\">menu opened</span>, <span style=\"color:#d42b2b\">PIP error</span>.</p>\n";
  return p.str();
}

}  // namespace c3d::grader
