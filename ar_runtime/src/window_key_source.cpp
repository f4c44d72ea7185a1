// The OpenCV window as desktop mode's key source (key_source.h): the only
// key source with a real clock, since a person's key presses have no other
// time. OpenCV reports presses only, so the space bar toggles the pen's
// button (desktop_keys.h); the mouse button presses and releases it.
#include <opencv2/highgui.hpp>

#include "c3d/ar_runtime/desktop_keys.h"
#include "c3d/ar_runtime/key_source.h"

namespace c3d::ar {
namespace {

class WindowKeySource final : public KeySource {
 public:
  WindowKeySource(const ButtonInput& mouse, Clock clock, int wait_ms)
      : mouse_(mouse), clock_(std::move(clock)), origin_(clock_()), wait_ms_(wait_ms) {}

  KeyPoll poll(double /*until: a person's keys come when they come*/) override {
    KeyPoll p;
    const int code = cv::waitKeyEx(wait_ms_);
    if (is_quit_key(code)) {
      p.quit = true;
      return p;
    }
    const double t = clock_() - origin_;
    if (const auto name = desktop_key_name(code))
      p.keys.push_back({t, 0, *name, *name == "space" ? space_.press() : true});
    if (mouse_.mouse != mouse_down_) {  // the mouse button presses and releases
      mouse_down_ = mouse_.mouse;
      p.keys.push_back({t, 0, "space", mouse_down_});
    }
    return p;
  }

 private:
  const ButtonInput& mouse_;
  Clock clock_;
  double origin_;
  int wait_ms_;
  ToggleButton space_;
  bool mouse_down_ = false;
};

}  // namespace

std::unique_ptr<KeySource> make_window_key_source(const ButtonInput& mouse, Clock clock, int wait_ms) {
  return std::make_unique<WindowKeySource>(mouse, clock ? std::move(clock) : steady_clock_seconds(), wait_ms);
}

}  // namespace c3d::ar
