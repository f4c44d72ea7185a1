#include "c3d/sim/render/video_writer.h"

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "c3d/core/errors.h"

namespace c3d::sim::render {

struct VideoWriter::Impl {
  cv::VideoWriter writer;
};

namespace {

/// Opens `writer` with the codec `fourcc` ("avc1"); false when OpenCV has no
/// such encoder here (or the file cannot be made).
bool open_with(cv::VideoWriter& writer, const std::string& path, const char* fourcc, double fps, int width, int height) {
  try {
    return writer.open(path, cv::VideoWriter::fourcc(fourcc[0], fourcc[1], fourcc[2], fourcc[3]), fps,
                       cv::Size(width, height), true);
  } catch (const cv::Exception&) {
    return false;
  }
}

}  // namespace

VideoWriter::VideoWriter(const std::string& path, double fps, int width, int height)
    : impl_(std::make_unique<Impl>()), path_(path), width_(width), height_(height) {
  // H.264 is what browsers play; its 4:2:0 chroma needs even sizes.
  if (width % 2 == 0 && height % 2 == 0 && open_with(impl_->writer, path, "avc1", fps, width, height)) {
    codec_ = "avc1";
    return;
  }
  if (!open_with(impl_->writer, path, "mp4v", fps, width, height))
    throw Error(path + ": cannot open the video for writing (OpenCV has neither an H.264 nor an mp4v encoder, or "
                       "the folder is missing)");
  codec_ = "mp4v";
  warning_ = width % 2 || height % 2
                 ? "the video is MPEG-4 part 2 (mp4v), which browsers do not play: H.264 needs an even width and "
                   "height (got " + std::to_string(width) + " x " + std::to_string(height) + ")"
                 : "OpenCV has no H.264 encoder here: the video is MPEG-4 part 2 (mp4v), which browsers do not play";
}

VideoWriter::~VideoWriter() {
  try {
    close();
  } catch (...) {
  }
}

void VideoWriter::write(const Image& frame) {
  if (frame.width != width_ || frame.height != height_ || frame.channels != 3)
    throw Error(path_ + ": a video frame must be an RGB image of " + std::to_string(width_) + " x " +
                std::to_string(height_));
  cv::Mat rgb(frame.height, frame.width, CV_8UC3, const_cast<uint8_t*>(frame.pixels.data()), frame.stride());
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  impl_->writer.write(bgr);
  ++frames_;
}

void VideoWriter::close() {
  if (impl_->writer.isOpened()) impl_->writer.release();
}

}  // namespace c3d::sim::render
