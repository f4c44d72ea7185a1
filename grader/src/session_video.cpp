#include "session_video.h"

#include <algorithm>
#include <cmath>

#include "c3d/core/errors.h"
#include "c3d/core/journal/journal_open.h"
#include "c3d/sim/render/frame_schedule.h"
#include "c3d/sim/render/session_render.h"
#include "c3d/sim/render/video_writer.h"

namespace c3d::grader {

namespace render = c3d::sim::render;

double VideoPlan::seconds() const { return static_cast<double>(frames) / fps; }

VideoPlan plan_session_video(const std::string& session_path, const VideoStyle& style) {
  const auto reader = journal::open_journal_reader(session_path);
  const render::SessionOverview ov = render::overview_of(*reader);
  VideoPlan plan;
  plan.fps = style.fps;
  plan.from = std::min(0.0, ov.start);
  plan.to = std::max(plan.from, ov.end);
  const double length = plan.to - plan.from;
  plan.rate = std::max(1.0, length / style.max_seconds);
  render::FrameSchedule schedule{.fps = plan.fps, .rate = plan.rate, .from = plan.from, .to = plan.to};
  plan.frames = schedule.frame_count();
  return plan;
}

bool render_session_video(const std::string& session_path, const VideoPlan& plan, const VideoStyle& style,
                          const std::string& mp4_path, std::string& error) {
  try {
    const auto reader = journal::open_journal_reader(session_path);
    render::SessionRenderOptions o;
    o.width = style.width;
    o.height = style.height;
    o.renderer.msaa_samples = 1;  // small frames: antialiasing is four times the cost for little
    render::SessionRenderer session(*reader, o);
    render::FrameSchedule schedule{.fps = plan.fps, .rate = plan.rate, .from = plan.from, .to = plan.to};
    render::VideoWriter video(mp4_path, plan.fps, style.width, style.height);
    for (double t : schedule.times()) video.write(session.render(t));
    video.close();
    return true;
  } catch (const Error& e) {
    error = e.what();
    return false;
  }
}

std::vector<std::optional<VideoPlan>> plan_report_videos(const std::vector<SessionResult>& results,
                                                         const ReportOptions& options) {
  std::vector<std::optional<VideoPlan>> plans(results.size());
  using Videos = ReportOptions::Videos;
  if (options.videos == Videos::Off || (options.videos == Videos::Auto && !options.pictures)) return plans;
  const VideoStyle style = options.video_style;
  double pixels = 0;
  for (std::size_t i = 0; i < results.size(); ++i) {
    try {
      plans[i] = plan_session_video(results[i].path, style);
      pixels += static_cast<double>(plans[i]->frames) * style.width * style.height;
    } catch (const Error&) {
      // No video of a session that cannot be read (its page says why it was not graded).
    }
  }
  if (options.videos == Videos::Auto && pixels > options.video_budget_pixels)
    for (auto& p : plans) p.reset();
  return plans;
}

}  // namespace c3d::grader
