#include <chrono>

#include <opencv2/videoio.hpp>

#include "c3d/ar_runtime/ar_error.h"
#include "c3d/ar_runtime/frame_source.h"

namespace c3d::ar {

Clock steady_clock_seconds() {
  return [] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  };
}

namespace {

class CameraSource final : public FrameSource {
 public:
  CameraSource(int index, int width, int height, Clock clock) : index_(index), clock_(std::move(clock)) {
    if (!clock_) clock_ = steady_clock_seconds();
    if (!capture_.open(index) || !capture_.isOpened())
      throw ArError("camera " + std::to_string(index) + " does not open (is it connected, is it busy?)");
    if (width > 0) capture_.set(cv::CAP_PROP_FRAME_WIDTH, width);
    if (height > 0) capture_.set(cv::CAP_PROP_FRAME_HEIGHT, height);
  }
  std::optional<Frame> next() override {
    Frame f;
    if (!capture_.read(f.image) || f.image.empty()) return std::nullopt;
    const double now = clock_();
    if (!origin_) origin_ = now;
    f.t = now - *origin_;
    f.index = count_++;
    return f;
  }
  std::string describe() const override { return "camera " + std::to_string(index_); }
  bool is_live() const override { return true; }
  double fps() const override { return capture_.get(cv::CAP_PROP_FPS); }

 private:
  int index_;
  Clock clock_;
  mutable cv::VideoCapture capture_;
  std::optional<double> origin_;
  int64_t count_ = 0;
};

}  // namespace

std::unique_ptr<FrameSource> open_camera(int index, int width, int height, Clock clock) {
  return std::make_unique<CameraSource>(index, width, height, std::move(clock));
}

}  // namespace c3d::ar
