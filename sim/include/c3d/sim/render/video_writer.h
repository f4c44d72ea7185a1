#pragma once
// Writing frames to a video file with OpenCV's VideoWriter: H.264 (fourcc
// "avc1", which Chromium and Firefox play; Debian's OpenCV 4.6 writes it
// through FFmpeg), else MPEG-4 Part 2 ("mp4v") with a warning, for an odd
// frame size or an OpenCV without an H.264 encoder. Video files are not
// byte-compared (encoders may embed versions); the PNG frames are.
#include <memory>
#include <string>

#include "c3d/sim/render/image.h"

namespace c3d::sim::render {

class VideoWriter {
 public:
  /// Throws c3d::Error naming the file if it cannot be opened for writing.
  VideoWriter(const std::string& path, double fps, int width, int height);
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;
  /// An RGB frame of the opened size; throws c3d::Error otherwise.
  void write(const Image& frame);
  /// Finishes the file (also done by the destructor).
  void close();
  std::size_t frames() const { return frames_; }
  /// The codec written: "avc1" (H.264) or "mp4v".
  const std::string& codec() const { return codec_; }
  /// Why the video is not H.264 ("" when it is).
  const std::string& warning() const { return warning_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string path_;
  int width_, height_;
  std::size_t frames_ = 0;
  std::string codec_, warning_;
};

}  // namespace c3d::sim::render
