#include "c3d/sim/render/video_writer.h"

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "c3d/core/errors.h"

namespace c3d::sim::render {

struct VideoWriter::Impl {
  cv::VideoWriter writer;
};

VideoWriter::VideoWriter(const std::string& path, double fps, int width, int height)
    : impl_(std::make_unique<Impl>()), path_(path), width_(width), height_(height) {
  bool ok = false;
  try {
    ok = impl_->writer.open(path, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), fps, cv::Size(width, height), true);
  } catch (const cv::Exception& e) {
    throw Error(path + ": cannot open the video for writing (" + e.what() + ")");
  }
  if (!ok) throw Error(path + ": cannot open the video for writing (OpenCV has no mp4v encoder, or the folder is missing)");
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
