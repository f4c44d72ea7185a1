#pragma once
// The teachers' report: `DIR/index.html` with the class
// table (score and status per task), and per student `DIR/<student>.html` with
// each task's status, judged object, error and note, a rendered picture of the
// final construction framed on the judged object and its inputs, the object
// highlighted and drawn through the translucent surfaces that would hide it
// (sim's renderer), an SVG plot of the curvature along the task's curve for
// curvature tasks, and how the student worked (process metrics, a timeline).
#include <memory>
#include <string>
#include <vector>

#include "c3d/core/construction.h"
#include "c3d/grader/copy_detection.h"
#include "c3d/grader/grading.h"
#include "c3d/grader/session_video_style.h"

namespace c3d::grader {

struct ReportOptions {
  bool pictures = true;  // PNGs through the renderer
  int picture_width = 640, picture_height = 480;
  /// Pairs of sessions that share beyond chance (positions in the results),
  /// shown beside the students and listed under the class table.
  std::vector<CopyFinding> copies;
  /// The task's object in its pictures ("#rrggbb"): a colour nothing else is
  /// drawn in, so that it can be found (and counted) in the picture.
  std::string highlight_color = "#ff00ff";
  /// The session's video beside the pictures (H.264, rendered at report
  /// time; docs/grader.md "Videos"): On, Off, or Auto, on when the report has
  /// pictures and all its videos together cost at most video_budget_pixels
  /// rendered pixels (frames * width * height).
  enum class Videos : uint8_t { Auto, On, Off };
  Videos videos = Videos::Auto;
  VideoStyle video_style;
  double video_budget_pixels = kCheapVideoPixels;
};

/// Writes the report; `finals` as grade_batch gives them. Throws c3d::Error
/// when a file cannot be written.
void write_html_report(const std::string& dir, const PreparedExercise& exercise,
                       const std::vector<SessionResult>& results,
                       const std::vector<std::shared_ptr<Construction>>& finals, const ReportOptions& options = {});

/// A file name for a student's page: letters, digits, '-' and '_' kept, the rest '_'.
std::string page_name(const std::string& student, std::size_t index);

/// The SVG plot of curvature kappa (1/m) against arc length along `curve`,
/// with the point nearest `at` marked and, if `student_kappa` > 0, that value
/// dashed. Empty when the curve has no curvature to plot.
std::string curvature_plot_svg(const CurveGeometry& curve, const Vec3& at, double student_kappa,
                               const std::string& title);

}  // namespace c3d::grader
