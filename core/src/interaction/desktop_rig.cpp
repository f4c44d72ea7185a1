#include "c3d/core/interaction/desktop_rig.h"

#include <cmath>

namespace c3d::interaction {

namespace {

Eigen::Quaterniond about(const Vec3& axis, double degrees) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(degrees * M_PI / 180.0, axis));
}

}  // namespace

// The user stands at -y looking along +y: the HMD's -z is world +y, its +y
// world +z (a quarter turn about x); the PIP faces the user the same way.
Pose DesktopRig::home_hmd() { return {Vec3(0.0, -0.9, 0.35), about(Vec3::UnitX(), 90)}; }
Pose DesktopRig::home_pip() { return {Vec3(-0.25, -0.45, 0.25), about(Vec3::UnitX(), 90)}; }
// The pen points away from the user (its +x is world +y).
Pose DesktopRig::home_pen() { return {Vec3(0.0, -0.4, 0.3), about(Vec3::UnitZ(), 90)}; }

DesktopRig::DesktopRig(int64_t user)
    : user_(user), pen_(home_pen()), pip_(home_pip()), hmd_(home_hmd()) {}

journal::Sample DesktopRig::sample_of(DeviceType d, double t) const {
  const Pose& p = d == DeviceType::Pen ? pen_ : d == DeviceType::Pip ? pip_ : hmd_;
  journal::Sample s;
  s.t = t;
  s.device = device_name(d, user_);
  s.pos = p.position;
  s.rot = p.quaternion();
  s.buttons = d == DeviceType::Pen ? buttons_ : 0;
  return s;
}

std::vector<journal::Sample> DesktopRig::home_samples(double t) const {
  return {sample_of(DeviceType::Hmd, t), sample_of(DeviceType::Pip, t),
          sample_of(DeviceType::Pen, t)};
}

void DesktopRig::follow(DeviceType device, const Pose& pose, int64_t buttons) {
  switch (device) {
    case DeviceType::Pen:
      pen_ = pose;
      buttons_ = buttons;
      break;
    case DeviceType::Pip:
      pip_ = pose;
      break;
    case DeviceType::Hmd:
      hmd_ = pose;
      break;
  }
}

std::vector<journal::Sample> DesktopRig::on_key(const KeyEvent& k) {
  const std::string& key = k.key;
  if (key == "space") {
    const int64_t b = k.down ? (buttons_ | 1) : (buttons_ & ~int64_t(1));
    if (b == buttons_) return {};
    buttons_ = b;
    return {sample_of(DeviceType::Pen, k.t)};
  }
  if (!k.down) return {};
  if (key == "0") {
    moving_pip_ = !moving_pip_;
    return {};
  }
  if (key == "1") {
    pen_ = home_pen();
    return {sample_of(DeviceType::Pen, k.t)};
  }
  if (key == "home") {
    hmd_ = home_hmd();
    return {sample_of(DeviceType::Hmd, k.t)};
  }
  if (key == "end") {
    hmd_.position += kBack * hmd_.axis(2);  // backwards: against the view direction -z
    return {sample_of(DeviceType::Hmd, k.t)};
  }
  Pose& p = moving_pip_ ? pip_ : pen_;
  const DeviceType d = moving_pip_ ? DeviceType::Pip : DeviceType::Pen;
  struct Move {
    const char* key;
    Vec3 step;
  };
  static const Move kMoves[] = {
      {"left", -Vec3::UnitX()}, {"right", Vec3::UnitX()},    {"up", Vec3::UnitY()},
      {"down", -Vec3::UnitY()}, {"page_up", Vec3::UnitZ()}, {"page_down", -Vec3::UnitZ()},
  };
  for (const Move& m : kMoves)
    if (key == m.key) {
      p.position += kStep * m.step;
      return {sample_of(d, k.t)};
    }
  struct Turn {
    const char* key;
    Vec3 axis;
    double sign;  // +1 counter-clockwise
  };
  static const Turn kTurns[] = {
      {"w", Vec3::UnitX(), 1}, {"e", Vec3::UnitX(), -1}, {"d", Vec3::UnitY(), 1},
      {"g", Vec3::UnitY(), -1}, {"t", Vec3::UnitZ(), 1}, {"r", Vec3::UnitZ(), -1},
  };
  for (const Turn& t : kTurns)
    if (key == t.key) {
      p.rotation = (about(t.axis, t.sign * kTurn) * p.rotation).normalized();
      return {sample_of(d, k.t)};
    }
  return {};
}

const std::vector<std::string>& DesktopRig::key_names() {
  static const std::vector<std::string> names{"left", "right", "up", "down", "page_up", "page_down",
                                              "home", "end", "space", "0", "1", "w", "e", "d", "g", "t", "r", "f"};
  return names;
}

}  // namespace c3d::interaction
