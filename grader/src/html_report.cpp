#include "c3d/grader/html_report.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "c3d/grader/result_output.h"
#include "html_text.h"
#include "integrity_html.h"
#include "picture.h"
#include "process_section.h"
#include "session_video.h"

namespace c3d::grader {

namespace fs = std::filesystem;

namespace {

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out) throw Error(path.string() + ": cannot write");
}

/// The curvature the student's object claims, for the plot's dashed line.
double student_kappa(const Construction* c, const TaskResult& t, const std::string& op) {
  if (!c || t.object_id.empty()) return 0;
  auto o = c->find(t.object_id);
  if (!o || !o->evaluation.defined()) return 0;
  const Value& v = *o->evaluation.value;
  if (const auto* circle = std::get_if<CircleValue>(&v)) return 1 / circle->radius;
  if (const auto* f = std::get_if<FrameValue>(&v)) return f->curvature;
  if (const auto* s = std::get_if<ScalarValue>(&v)) {
    if (op == "curvature") return s->value;
    if (op == "curvature_radius") return s->value > 0 ? 1 / s->value : 0;
  }
  return 0;
}

bool is_curvature_task(const Task& t) {
  if (!t.has_expect()) return false;
  const auto& e = t.expect.back();
  return e.contains("curve") && e.contains("point") && e["curve"].is_string() && e["point"].is_string();
}

std::string command_text(const nlohmann::ordered_json& c) { return c.is_null() ? "" : c.dump(); }

/// The session's video on its student's page (DIR/NAME.mp4), or why there is none.
std::string session_video_html(const std::string& session, const VideoPlan& plan, const VideoStyle& style,
                               const std::string& dir, const std::string& name) {
  std::string error;
  if (!render_session_video(session, plan, style, (fs::path(dir) / (name + ".mp4")).string(), error))
    return "<p>No video: " + html_escape(error) + "</p>\n";
  std::ostringstream v;
  v << "<figure><video src=\"" << name << ".mp4\" controls muted playsinline preload=\"metadata\" width=\""
    << style.width << "\" height=\"" << style.height << "\"></video><figcaption>the session from an observer's view ("
    << short_number(plan.seconds()) << " s"
    << (plan.rate > 1 ? ", " + short_number(plan.rate) + " times as fast" : std::string()) << ")</figcaption></figure>\n";
  return v.str();
}

}  // namespace

std::string page_name(const std::string& student, std::size_t index) {
  std::string s;
  for (char c : student) s += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_') ? c : '_';
  if (s.empty() || s.size() > 64) s = "student";
  return std::to_string(index + 1) + "-" + s;
}

void write_html_report(const std::string& dir, const PreparedExercise& prep, const std::vector<SessionResult>& results,
                       const std::vector<std::shared_ptr<Construction>>& finals, const ReportOptions& options) {
  const Exercise& ex = prep.exercise;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw Error(dir + ": cannot create the report folder (" + ec.message() + ")");
  ReferenceScene scene(ex);

  // The class table.
  std::ostringstream index;
  index << html_page_start(ex.title) << "<h1>" << html_escape(ex.title) << "</h1>\n<p>Exercise <code>"
        << html_escape(ex.id) << "</code>: " << results.size() << " sessions, " << ex.trials
        << " trials each.</p>\n<table id=\"class\"><tr><th>student</th><th>score</th>";
  for (const Task& t : ex.tasks) index << "<th>" << html_escape(t.name) << "</th>";
  index << "</tr>\n";
  for (std::size_t i = 0; i < results.size(); ++i) {
    const auto& r = results[i];
    index << "<tr><td><a href=\"" << page_name(r.student, i) << ".html\">" << html_escape(r.student) << "</a>"
          << integrity_marks_html(results, i, options.copies) << "</td><td>"
          << short_number(r.score) << " / " << short_number(r.max_score) << "</td>";
    if (!r.graded) {
      index << "<td colspan=\"" << ex.tasks.size() << "\" class=\"missing\">not graded: " << html_escape(r.error)
            << "</td>";
    } else {
      for (const auto& t : r.tasks) index << status_cell(status_name(t.status));
    }
    index << "</tr>\n";
  }
  index << "</table>\n" << integrity_section_html(results, options.copies) << html_page_end();
  write_text(fs::path(dir) / "index.html", index.str());

  // One page per student.
  const std::vector<std::optional<VideoPlan>> videos = plan_report_videos(results, options);
  for (std::size_t i = 0; i < results.size(); ++i) {
    const auto& r = results[i];
    const std::string name = page_name(r.student, i);
    const Construction* final_state = i < finals.size() ? finals[i].get() : nullptr;
    std::ostringstream p;
    p << html_page_start(r.student + " - " + ex.title) << "<p><a href=\"index.html\">class</a></p><h1>"
      << html_escape(r.student) << "</h1>\n<p>" << html_escape(ex.title) << ": " << short_number(r.score) << " / "
      << short_number(r.max_score) << " points. Session <code>" << html_escape(r.path) << "</code>, " << r.commands
      << " commands.</p>\n";
    p << student_integrity_html(results, i, options.copies);
    if (!r.graded) p << "<p class=\"wrong\">This session could not be graded: " << html_escape(r.error) << "</p>\n";
    for (const auto& w : r.warnings) p << "<p>Warning: " << html_escape(w) << "</p>\n";
    for (const auto& f : r.forbidden) p << "<p>Forbidden: " << html_escape(f) << "</p>\n";
    p << "<table id=\"tasks\"><tr><th>task</th><th>status</th><th>object</th><th>error</th><th>trials</th>"
         "<th>drag states</th><th>note</th></tr>\n";
    for (const auto& t : r.tasks) {
      p << "<tr><td>" << html_escape(t.name) << "</td>" << status_cell(status_name(t.status)) << "<td>";
      if (!t.object_id.empty()) p << "<b>" << html_escape(t.object_id) << "</b><br><code>" << html_escape(command_text(t.command)) << "</code>";
      p << "</td><td>" << (t.object_id.empty() ? "" : short_number(t.error) + " (" + html_escape(t.field) + ")")
        << "</td><td>" << t.trials_held << " / " << t.trials << "</td><td>" << t.drag_held << " / " << t.drag_states
        << "</td><td>" << html_escape(t.note) << "</td></tr>\n";
    }
    p << "</table>\n" << process_section_html(r.process);
    if (videos[i]) p << session_video_html(r.path, *videos[i], options.video_style, dir, name);
    for (std::size_t k = 0; k < r.tasks.size() && r.graded; ++k) {
      const TaskResult& t = r.tasks[k];
      const Task& task = ex.tasks[k];
      const std::string stem = name + "-task" + std::to_string(k + 1);
      if (options.pictures && final_state) {
        std::string error;
        const PictureStyle style{options.picture_width, options.picture_height, options.highlight_color};
        if (render_picture(*final_state, t.object_id, style, (fs::path(dir) / (stem + ".png")).string(), error))
          p << "<figure><img src=\"" << stem << ".png\" alt=\"final construction, " << html_escape(t.object_id)
            << " highlighted\" width=\"" << options.picture_width << "\" height=\"" << options.picture_height
            << "\"><figcaption>" << html_escape(t.name) << ": the final construction"
            << (t.object_id.empty() ? "" : ", " + html_escape(t.object_id) + " highlighted and its inputs framed")
            << "</figcaption></figure>\n";
        else
          p << "<p>No picture: " << html_escape(error) << "</p>\n";
      }
      if (is_curvature_task(task)) {
        const auto& e = task.expect.back();
        auto curve_obj = scene.construction().find(e["curve"].get<std::string>());
        auto point_obj = scene.construction().find(e["point"].get<std::string>());
        if (curve_obj && point_obj && curve_obj->evaluation.defined() && point_obj->evaluation.defined()) {
          const CurvePtr curve = as_curve(*curve_obj->evaluation.value);
          const auto* at = std::get_if<PointValue>(&*point_obj->evaluation.value);
          if (curve && at) {
            const std::string svg = curvature_plot_svg(*curve, at->point, student_kappa(final_state, t, e["op"].get<std::string>()),
                                                       "curvature along " + e["curve"].get<std::string>() + " (" + t.name + ")");
            if (!svg.empty()) {
              write_text(fs::path(dir) / (stem + "-curvature.svg"), svg);
              p << "<figure><img src=\"" << stem << "-curvature.svg\" alt=\"curvature plot\"><figcaption>curvature "
                   "along " << html_escape(e["curve"].get<std::string>()) << ", the task's point in red</figcaption></figure>\n";
            }
          }
        }
      }
    }
    p << html_page_end();
    write_text(fs::path(dir) / (name + ".html"), p.str());
  }
}

}  // namespace c3d::grader
