#pragma once
// The size and length of the session videos on the report's student pages.
namespace c3d::grader {

struct VideoStyle {
  int width = 320, height = 240;  // even sides (H.264)
  double fps = 10;
  double max_seconds = 20;  // the video's length at most (a longer session plays faster)
};

/// The rendering a report's videos may cost before they are left out by
/// default: rendered pixels (frames * width * height), all videos together.
/// Replaying and drawing observer frames of 320x240 without antialiasing
/// takes about 0.1 s of CPU per Mpixel (docs/benchmarks.md), so this is about
/// 10 s of CPU: some six 20-second videos.
inline constexpr double kCheapVideoPixels = 100e6;

}  // namespace c3d::grader
