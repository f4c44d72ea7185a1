#pragma once
// Poses of tracked devices and the names of the devices of session.md: the
// pen's tip is its origin and it points along its +x axis; the PIP's panel is
// its xy plane with +z out of the writing side; the HMD looks along its -z
// axis with +y up (an OpenGL camera).
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include <Eigen/Geometry>

#include "c3d/core/journal/records.h"
#include "c3d/core/vec.h"

namespace c3d::interaction {

/// Position (metres, world frame) and orientation (device to world).
struct Pose {
  Vec3 position = Vec3::Zero();
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();

  /// The sample's pose with its quaternion normalized; nullopt if a number is
  /// not finite or the quaternion is zero.
  static std::optional<Pose> from_sample(const journal::Sample& s);
  /// A device point given in device coordinates, in world coordinates.
  Vec3 to_world(const Vec3& local) const { return position + rotation * local; }
  /// A world point in device coordinates.
  Vec3 to_local(const Vec3& world) const { return rotation.conjugate() * (world - position); }
  /// Unit vector of the device's x, y or z axis (0, 1, 2) in the world.
  Vec3 axis(int i) const { return rotation * Vec3::Unit(i); }
  /// [w, x, y, z] as in a sample.
  std::array<double, 4> quaternion() const;
};

enum class DeviceType : uint8_t { Pen, Pip, Hmd };

struct DeviceName {
  DeviceType type;
  int64_t user;  // N of pen<N>, pip<N>, hmd<N>
};

/// "pen0" -> {Pen, 0}; nullopt for any other name ("camera0", "pen", "pen01").
std::optional<DeviceName> parse_device_name(std::string_view name);
/// {Pip, 2} -> "pip2".
std::string device_name(DeviceType type, int64_t user);

}  // namespace c3d::interaction
