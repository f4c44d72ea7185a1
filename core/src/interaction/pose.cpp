#include "c3d/core/interaction/pose.h"

#include <charconv>
#include <cmath>

namespace c3d::interaction {

std::optional<Pose> Pose::from_sample(const journal::Sample& s) {
  if (!s.pos.allFinite()) return std::nullopt;
  Eigen::Quaterniond q(s.rot[0], s.rot[1], s.rot[2], s.rot[3]);
  const double n = q.norm();
  if (!(n > 1e-12) || !std::isfinite(n)) return std::nullopt;
  q.coeffs() /= n;
  return Pose{s.pos, q};
}

std::array<double, 4> Pose::quaternion() const {
  return {rotation.w(), rotation.x(), rotation.y(), rotation.z()};
}

std::optional<DeviceName> parse_device_name(std::string_view name) {
  DeviceType type;
  if (name.starts_with("pen")) type = DeviceType::Pen;
  else if (name.starts_with("pip")) type = DeviceType::Pip;
  else if (name.starts_with("hmd")) type = DeviceType::Hmd;
  else return std::nullopt;
  const std::string_view digits = name.substr(3);
  if (digits.empty() || digits.size() > 7 || (digits.size() > 1 && digits[0] == '0'))
    return std::nullopt;
  int64_t user = 0;
  auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), user);
  if (ec != std::errc() || ptr != digits.data() + digits.size()) return std::nullopt;
  return DeviceName{type, user};
}

std::string device_name(DeviceType type, int64_t user) {
  const char* prefix = type == DeviceType::Pen ? "pen" : type == DeviceType::Pip ? "pip" : "hmd";
  return prefix + std::to_string(user);
}

}  // namespace c3d::interaction
