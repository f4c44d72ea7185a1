#include "c3d/sim/render/frame_schedule.h"

#include <cmath>
#include <string>

#include "c3d/core/errors.h"

namespace c3d::sim::render {

namespace {
constexpr double kSlack = 1e-9;  // seconds: float rounding of from + k * rate / fps
constexpr std::size_t kMaxFrames = 1000000;
}  // namespace

void FrameSchedule::check() const {
  if (!std::isfinite(fps) || fps <= 0) throw Error("--fps must be a positive number of frames per second");
  if (!std::isfinite(rate) || rate <= 0) throw Error("--rate must be a positive speed factor");
  if (!std::isfinite(from) || !std::isfinite(to)) throw Error("--from and --to must be finite times");
  if (to < from)
    throw Error("--to (" + std::to_string(to) + " s) is before --from (" + std::to_string(from) + " s)");
  if ((to - from) * fps / rate > static_cast<double>(kMaxFrames))
    throw Error("the range would give more than 1,000,000 frames");
}

std::size_t FrameSchedule::frame_count() const {
  check();
  return static_cast<std::size_t>(std::floor((to - from + kSlack) * fps / rate)) + 1;
}

std::vector<double> FrameSchedule::times() const {
  std::vector<double> t;
  const std::size_t n = frame_count();
  t.reserve(n);
  for (std::size_t k = 0; k < n; ++k) t.push_back(time_of(k));
  return t;
}

std::optional<std::size_t> FrameSchedule::frame_at(double t) const {
  if (!(t >= from - kSlack) || !(t <= to + kSlack)) return std::nullopt;
  const auto k = static_cast<std::size_t>(std::floor((t - from + kSlack) * fps / rate));
  return std::min(k, frame_count() - 1);
}

}  // namespace c3d::sim::render
