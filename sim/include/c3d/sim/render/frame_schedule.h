#pragma once
// Which session time each video frame shows. Frame k (from 0) shows session
// time from + k * rate / fps: --fps is frames per second of video, --rate
// session seconds per video second (2 = twice as fast), [from, to] the
// session interval. The last frame is the last k with time <= to (to within
// 1e-9 s, so that a range that is a whole number of frames ends on `to`).
#include <cstddef>
#include <optional>
#include <vector>

namespace c3d::sim::render {

struct FrameSchedule {
  double fps = 30;
  double rate = 1;
  double from = 0;
  double to = 0;

  /// Throws c3d::Error naming the bad value (fps or rate not positive and
  /// finite, to < from, or more than 1,000,000 frames).
  void check() const;
  std::size_t frame_count() const;
  /// Session time of frame k.
  double time_of(std::size_t frame) const { return from + static_cast<double>(frame) * rate / fps; }
  std::vector<double> times() const;
  /// The frame showing session time t (the last frame at or before t), or
  /// nullopt before `from` or after `to`.
  std::optional<std::size_t> frame_at(double t) const;
};

}  // namespace c3d::sim::render
