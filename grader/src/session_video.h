#pragma once
// The short video of a student's session on the report's page: the
// observer's view of the whole session, rendered at report time through sim's
// SessionRenderer and written as H.264 in MP4 (sim's VideoWriter), so that a
// browser plays it next to the pictures. A session longer than the video's
// length plays faster (the rate is chosen so that it fits).
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "c3d/grader/grading.h"
#include "c3d/grader/html_report.h"
#include "c3d/grader/session_video_style.h"

namespace c3d::grader {

/// The frames of a session's video: its start to its end at the rate (session
/// seconds per video second, at least 1) that fits it into max_seconds, so at
/// most max_seconds * fps + 1 frames.
struct VideoPlan {
  double from = 0, to = 0, rate = 1, fps = 10;
  std::size_t frames = 0;
  double seconds() const;  // frames / fps: what a player shows as its duration
};

/// The plan for the session at `session_path`; throws c3d::Error if it
/// cannot be read.
VideoPlan plan_session_video(const std::string& session_path, const VideoStyle& style);

/// Writes the session's video to `mp4_path`; false with the reason when it
/// cannot (no renderer, an unreadable session, a write error).
bool render_session_video(const std::string& session_path, const VideoPlan& plan, const VideoStyle& style,
                          const std::string& mp4_path, std::string& error);

/// The videos of a report: a plan per result (nullopt: no video, e.g. an
/// unreadable session). Off: none. On: every readable session's. Auto: the
/// same as On when the report has pictures and all its videos together are
/// cheap (frames * width * height at most options.video_budget_pixels),
/// else none.
std::vector<std::optional<VideoPlan>> plan_report_videos(const std::vector<SessionResult>& results,
                                                         const ReportOptions& options);

}  // namespace c3d::grader
