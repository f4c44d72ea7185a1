#pragma once
// The poses of a session's devices over time, from its samples: the pose at
// any time by linear interpolation of positions and slerp of rotations
// between the samples around it, the buttons of the latest sample. What the
// synthetic camera films, and what the closed loop compares against.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "c3d/core/journal/records.h"

namespace c3d::ar {

class DeviceTrajectory {
 public:
  /// Samples of any devices, in time order per device.
  explicit DeviceTrajectory(const std::vector<journal::Sample>& samples);

  /// The pose at t (device to world); nullopt before the device's first
  /// sample or after its last.
  std::optional<Eigen::Isometry3d> pose_at(const std::string& device, double t) const;
  /// Buttons of the device's latest sample at or before t (0 before the first).
  int64_t buttons_at(const std::string& device, double t) const;
  std::vector<std::string> devices() const;
  /// Time of the last sample of any device.
  double end_time() const;

 private:
  std::map<std::string, std::vector<journal::Sample>> samples_;
};

}  // namespace c3d::ar
