#include <cmath>
#include <filesystem>

#include <opencv2/videoio.hpp>

#include "c3d/ar_runtime/ar_error.h"
#include "c3d/ar_runtime/frame_source.h"

namespace c3d::ar {
namespace {

class VideoFileSource final : public FrameSource {
 public:
  explicit VideoFileSource(const std::string& path) : path_(path) {
    if (!std::filesystem::exists(path)) throw ArError("video " + path + ": no such file");
    if (!capture_.open(path) || !capture_.isOpened())
      throw ArError("video " + path + ": cannot be opened as a video");
    fps_ = capture_.get(cv::CAP_PROP_FPS);
    if (!(fps_ > 0) || !std::isfinite(fps_)) fps_ = 30;
  }
  std::optional<Frame> next() override {
    Frame f;
    if (!capture_.read(f.image) || f.image.empty()) return std::nullopt;
    f.index = count_++;
    // The file's own time of the frame just decoded; i / fps where the
    // container has none or it does not advance. Rounded to microseconds so
    // that the time is the same decimal on every run.
    const double ms = capture_.get(cv::CAP_PROP_POS_MSEC);
    double t = std::isfinite(ms) && ms >= 0 ? ms / 1000.0 : -1;
    if (t < 0 || (f.index > 0 && t <= last_t_)) t = static_cast<double>(f.index) / fps_;
    f.t = std::round(t * 1e6) / 1e6;
    last_t_ = f.t;
    return f;
  }
  std::string describe() const override { return "video " + path_; }
  double fps() const override { return fps_; }

 private:
  std::string path_;
  cv::VideoCapture capture_;
  double fps_ = 30, last_t_ = -1;
  int64_t count_ = 0;
};

}  // namespace

std::unique_ptr<FrameSource> open_video_file(const std::string& path) {
  return std::make_unique<VideoFileSource>(path);
}

}  // namespace c3d::ar
