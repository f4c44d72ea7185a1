#pragma once
// Desktop mode (seed 5.5.2, table 2): the keyboard drives a virtual pen and
// PIP, and the viewpoint, producing ordinary samples of pen<N>, pip<N> and
// hmd<N> - so that replaying the samples gives what the keys did.
//
// Keys (KeyEvent::key) and what a key-down does (key-up only matters for the
// pen button):
//   left / right        move the pen (or the PIP) by -x / +x  (kStep)
//   up / down           move by +y / -y (away from / towards the user)
//   page_up / page_down move by +z / -z
//   0                   switch between moving the pen and moving the PIP
//   1                   pen back to its home pose
//   w / e               rotate counter-clockwise / clockwise about the world x axis (kTurn)
//   d / g               ... about the y axis
//   t / r               ... about the z axis
//   home                viewpoint back to its home pose (showing the PIP)
//   end                 viewpoint moves backwards (kBack along its view direction's opposite)
//   space               the pen's primary button: down presses, up releases
// Table 2's "f" has no function in the seed; here it has none either. Any
// other key is ignored. The rig follows every sample of its user's devices
// (InteractionLayer::feed), so keys move a device from its latest pose. The world frame is construction.md's (z up); the
// user stands on the -y side looking along +y (the seed's "y-axis pointing
// away from the user").
#include <cstdint>
#include <string>
#include <vector>

#include "c3d/core/interaction/pose.h"
#include "c3d/core/journal/records.h"

namespace c3d::interaction {

struct KeyEvent {
  double t = 0;        // session seconds
  int64_t user = 0;    // whose virtual devices the key drives
  std::string key;     // see above
  bool down = true;    // key-down (auto-repeat sends more downs) or key-up
};

class DesktopRig {
 public:
  static constexpr double kStep = 0.01;   // metres per key press
  static constexpr double kTurn = 15.0;   // degrees per key press
  static constexpr double kBack = 0.25;   // metres per "end"

  explicit DesktopRig(int64_t user = 0);

  /// Home poses (all three devices) as samples at time t.
  std::vector<journal::Sample> home_samples(double t) const;
  /// The device's pose (and for the pen its buttons) is now this: a user who
  /// also moves the devices another way (a mouse, a headset) continues with
  /// the keys from where they are.
  void follow(DeviceType device, const Pose& pose, int64_t buttons);
  /// Applies a key; returns a sample of each device the key changed (time k.t).
  std::vector<journal::Sample> on_key(const KeyEvent& k);

  bool moving_pip() const { return moving_pip_; }
  const Pose& pen() const { return pen_; }
  const Pose& pip() const { return pip_; }
  const Pose& hmd() const { return hmd_; }
  int64_t buttons() const { return buttons_; }

  /// The key names above, in this order: left right up down page_up
  /// page_down home end space 0 1 w e d g t r f.
  static const std::vector<std::string>& key_names();

  static Pose home_pen();
  static Pose home_pip();
  static Pose home_hmd();

 private:
  journal::Sample sample_of(DeviceType d, double t) const;
  int64_t user_;
  Pose pen_, pip_, hmd_;
  bool moving_pip_ = false;
  int64_t buttons_ = 0;
};

}  // namespace c3d::interaction
