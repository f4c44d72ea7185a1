#include <chrono>
#include <functional>
#include <string>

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

/// A live source: a device, or a stream that some other machine feeds.
class CameraSource final : public FrameSource {
 public:
  /// `open` opens capture_; `name` is what describe() says.
  CameraSource(std::string name, const std::function<bool(cv::VideoCapture&)>& open, int width, int height,
               Clock clock)
      : name_(std::move(name)), clock_(std::move(clock)) {
    if (!clock_) clock_ = steady_clock_seconds();
    if (!open(capture_) || !capture_.isOpened())
      throw ArError(name_ + " does not open (is it connected, is it busy, is the address right?)");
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
  std::string describe() const override { return name_; }
  bool is_live() const override { return true; }
  double fps() const override { return capture_.get(cv::CAP_PROP_FPS); }

 private:
  std::string name_;
  Clock clock_;
  mutable cv::VideoCapture capture_;
  std::optional<double> origin_;
  int64_t count_ = 0;
};

}  // namespace

std::unique_ptr<FrameSource> open_camera(int index, int width, int height, Clock clock) {
  return std::make_unique<CameraSource>(
      "camera " + std::to_string(index), [index](cv::VideoCapture& c) { return c.open(index); }, width, height,
      std::move(clock));
}

std::string without_credentials(const std::string& url) {
  const auto scheme = url.find("://");
  if (scheme == std::string::npos) return url;
  const auto host = scheme + 3;
  const auto at = url.find('@', host);
  if (at == std::string::npos || at > url.find('/', host)) return url;
  return url.substr(0, host) + url.substr(at + 1);
}

std::unique_ptr<FrameSource> open_camera_stream(const std::string& url, int width, int height, Clock clock) {
  if (url.empty()) throw ArError("camera stream: the address is empty");
  return std::make_unique<CameraSource>(
      "camera stream " + without_credentials(url),
      [&url](cv::VideoCapture& c) {
        // An address (http://, rtsp://) is FFmpeg's to open; anything else (a
        // GStreamer pipeline) goes to whichever backend takes it.
        return c.open(url, url.find("://") != std::string::npos ? cv::CAP_FFMPEG : cv::CAP_ANY);
      },
      width, height, std::move(clock));
}

}  // namespace c3d::ar
