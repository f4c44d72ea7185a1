#pragma once
// Desktop mode's keyboard in an OpenCV window: the key codes cv::waitKeyEx
// returns (GTK and Qt backends) mapped to the key names of core's
// DesktopRig (desktop_rig.h, docs/interaction.md "Desktop mode").
//
// OpenCV reports key presses only, never releases, so the space bar toggles
// the pen's button (first press: down, second: up); the left mouse button in
// the window presses and releases it directly.
#include <optional>
#include <string>
#include <vector>

namespace c3d::ar {

/// "left", "right", "up", "down", "page_up", "page_down", "home", "end",
/// "space", "0", "1", "w", "e", "d", "g", "t", "r", "f"; nullopt for any other code.
std::optional<std::string> desktop_key_name(int opencv_key_code);

/// Those names, in that order (what a key file may say).
const std::vector<std::string>& desktop_key_names();

/// The escape key or 'q': leave the window.
bool is_quit_key(int opencv_key_code);

/// The space bar's toggle: returns whether the button is down after a press.
class ToggleButton {
 public:
  bool press() { return down_ = !down_; }
  bool down() const { return down_; }

 private:
  bool down_ = false;
};

}  // namespace c3d::ar
