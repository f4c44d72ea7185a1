#include "c3d/ar_runtime/device_trajectory.h"

#include <algorithm>

namespace c3d::ar {

DeviceTrajectory::DeviceTrajectory(const std::vector<journal::Sample>& samples) {
  for (const auto& s : samples) samples_[s.device].push_back(s);
  for (auto& [name, list] : samples_)
    std::stable_sort(list.begin(), list.end(), [](const auto& a, const auto& b) { return a.t < b.t; });
}

namespace {

Eigen::Quaterniond rotation_of(const journal::Sample& s) {
  return Eigen::Quaterniond(s.rot[0], s.rot[1], s.rot[2], s.rot[3]).normalized();
}

}  // namespace

std::optional<Eigen::Isometry3d> DeviceTrajectory::pose_at(const std::string& device, double t) const {
  const auto it = samples_.find(device);
  if (it == samples_.end() || it->second.empty()) return std::nullopt;
  const auto& list = it->second;
  if (t < list.front().t || t > list.back().t) return std::nullopt;
  // The first sample later than t, and the one before it.
  auto next = std::upper_bound(list.begin(), list.end(), t, [](double v, const journal::Sample& s) { return v < s.t; });
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  if (next == list.end() || next == list.begin()) {
    const auto& s = next == list.end() ? list.back() : list.front();
    out.linear() = rotation_of(s).toRotationMatrix();
    out.translation() = s.pos;
    return out;
  }
  const auto& a = *(next - 1);
  const auto& b = *next;
  const double f = b.t > a.t ? (t - a.t) / (b.t - a.t) : 0.0;
  out.linear() = rotation_of(a).slerp(f, rotation_of(b)).toRotationMatrix();
  out.translation() = a.pos + f * (b.pos - a.pos);
  return out;
}

int64_t DeviceTrajectory::buttons_at(const std::string& device, double t) const {
  const auto it = samples_.find(device);
  if (it == samples_.end()) return 0;
  const auto& list = it->second;
  auto next = std::upper_bound(list.begin(), list.end(), t, [](double v, const journal::Sample& s) { return v < s.t; });
  if (next == list.begin()) return 0;
  return (next - 1)->buttons;
}

std::vector<std::string> DeviceTrajectory::devices() const {
  std::vector<std::string> out;
  for (const auto& [name, list] : samples_) out.push_back(name);
  return out;
}

double DeviceTrajectory::end_time() const {
  double t = 0;
  for (const auto& [name, list] : samples_)
    if (!list.empty()) t = std::max(t, list.back().t);
  return t;
}

}  // namespace c3d::ar
