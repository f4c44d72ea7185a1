#pragma once
// Shared helpers of the classroom tests: a RoomClient that keeps what it is
// sent, a clock the test sets, and pressing a PIP widget with pen samples.
#include <gtest/gtest.h>

#include <chrono>
#include <mutex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "c3d/classroom/room.h"
#include "c3d/core/interaction/pip_layout.h"

namespace c3d::classroom::test {

class CapturingClient : public RoomClient {
 public:
  void send_text(std::string text) override {
    std::lock_guard lock(mu_);
    texts_.push_back(nlohmann::json::parse(text));
  }
  void send_binary(std::string bytes) override {
    std::lock_guard lock(mu_);
    binaries_.push_back(std::move(bytes));
  }
  std::vector<nlohmann::json> texts() const {
    std::lock_guard lock(mu_);
    return texts_;
  }
  /// The first message of a type (an empty object and a failure if none).
  nlohmann::json first(const std::string& type) const {
    for (const auto& m : texts())
      if (m.value("type", "") == type) return m;
    ADD_FAILURE() << "no \"" << type << "\" message";
    return nlohmann::json::object();
  }
  /// The latest "object" message of an id.
  nlohmann::json object(const std::string& id) const {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& m : texts())
      if (m.value("type", "") == "object" && m.value("id", "") == id) out = m;
    if (out.empty()) ADD_FAILURE() << "no object " << id;
    return out;
  }
  std::vector<std::string> objects() const {
    std::vector<std::string> ids;
    for (const auto& m : texts())
      if (m.value("type", "") == "object") ids.push_back(m["id"]);
    return ids;
  }
  /// The latest state of a user from the "users" messages.
  nlohmann::json last_user(int64_t user) const {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& m : texts())
      if (m.value("type", "") == "users")
        for (const auto& u : m["users"])
          if (u["user"] == user) out = u;
    return out;
  }
  std::size_t errors() const {
    std::size_t n = 0;
    for (const auto& m : texts()) n += m.contains("error");
    return n;
  }
  std::size_t binary_count() const {
    std::lock_guard lock(mu_);
    return binaries_.size();
  }

 private:
  mutable std::mutex mu_;
  std::vector<nlohmann::json> texts_;
  std::vector<std::string> binaries_;
};

/// A steady clock the test moves; session time t is `start + t`.
class FakeClock {
 public:
  SteadyClock fn() {
    return [this] { return now(); };
  }
  std::chrono::steady_clock::time_point now() const {
    std::lock_guard lock(mu_);
    return start_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(t_));
  }
  void advance(double seconds) {
    std::lock_guard lock(mu_);
    t_ += seconds;
  }
  void set(double t) {
    std::lock_guard lock(mu_);
    t_ = t;
  }
  double t() const {
    std::lock_guard lock(mu_);
    return t_;
  }

 private:
  mutable std::mutex mu_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::time_point{} + std::chrono::hours(1);
  double t_ = 0;
};

/// A pen sample 0.05 s after the clock's last, at `pos` with `buttons`.
inline SampleMessage pen_at(const Vec3& pos, int64_t buttons, FakeClock& clock) {
  SampleMessage s;
  clock.advance(0.05);
  s.t = clock.t();
  s.device = interaction::DeviceType::Pen;
  s.pos = pos;
  s.buttons = buttons;
  return s;
}

/// User 0 presses and releases the pen at a place in the scene (point mode
/// off: selects what is there).
inline void click_at(Room& room, ConnectionClock& cc, RoomClient& reply, FakeClock& clock, const Vec3& at) {
  for (int64_t b : {0, 1, 0}) room.handle(0, cc, pen_at(at, b, clock), reply, clock.now());
}

/// The PIP of the tests' users lies flat at (1, 0, 0), writing side up.
inline const Vec3 kPipAt{1.0, 0.0, 0.0};

/// Puts `user`'s PIP at kPipAt, then presses and releases the widget `name`
/// (a system button or anything of the closed menu bar) with the pen.
inline void press_widget(Room& room, int64_t user, ConnectionClock& cc, RoomClient& reply, FakeClock& clock,
                         const std::string& name) {
  SampleMessage pip;
  pip.device = interaction::DeviceType::Pip;
  pip.pos = kPipAt;
  clock.advance(0.05);
  pip.t = clock.t();
  room.handle(user, cc, pip, reply, clock.now());
  const interaction::PipLayout layout;
  for (const auto& w : layout.widgets(0, std::nullopt)) {
    if (w.name != name) continue;
    const Vec2 c = w.rect.center();
    for (int64_t b : {1, 0}) {
      SampleMessage pen;
      pen.device = interaction::DeviceType::Pen;
      pen.pos = kPipAt + Vec3(c.x(), c.y(), 0.005);
      pen.buttons = b;
      clock.advance(0.05);
      pen.t = clock.t();
      room.handle(user, cc, pen, reply, clock.now());
    }
    return;
  }
  ADD_FAILURE() << "no widget " << name;
}

}  // namespace c3d::classroom::test
