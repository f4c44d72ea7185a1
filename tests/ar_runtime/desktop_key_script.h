#pragma once
// Desktop-mode key files written in the tests the way the key map is meant
// to be used (docs/interaction.md "Desktop mode"): the pen moves in whole
// 1 cm grid steps from its home pose, so where the tip is follows in closed
// form (tip_at), and presses on the PIP's widgets find them through a probe
// layer fed the same keys.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "c3d/core/construction.h"
#include "c3d/core/interaction/desktop_rig.h"
#include "c3d/core/interaction/interaction_layer.h"

namespace c3d::ar::test {

using interaction::DesktopRig;
using interaction::KeyEvent;

/// The tip after `cell` grid steps from home: the key map's closed form.
inline Vec3 tip_at(const std::array<int, 3>& cell) {
  return DesktopRig::home_pen().position + DesktopRig::kStep * Vec3(cell[0], cell[1], cell[2]);
}

/// A key script written the way the key map is meant to be used: the pen
/// moves in whole grid steps (right +x, up +y, page_up +z) and its cell is
/// counted, so where the tip is follows in closed form. Where the PIP's
/// widgets are comes from a probe layer fed the same keys (it only answers
/// "which cell is on this button"; the layout is core's, not this test's).
class KeyScript {
 public:
  /// `given`: commands the session starts from (c3d-ar run --exercise); the
  /// probe starts from them too, so its selections match the session's.
  explicit KeyScript(double dt = 0.05, const std::vector<nlohmann::ordered_json>& given = {}) : dt_(dt) {
    for (const auto& c : given) probe_construction_.apply(nlohmann::json(c));
  }

  void key(const std::string& name, bool down = true) {
    const KeyEvent k{dt_ * static_cast<double>(events_.size()), 0, name, down};
    events_.push_back(k);
    probe_.feed_key(k);
  }
  void click() {
    key("space", true);
    key("space", false);
  }
  /// Along x, then z, then y (towards or away from the panel last).
  void move_to(const std::array<int, 3>& target) {
    static const std::array<std::array<const char*, 2>, 3> names{{{"left", "right"}, {"down", "up"},
                                                                  {"page_down", "page_up"}}};
    for (int axis : {0, 2, 1}) {
      while (cell_[axis] != target[axis]) {
        const int dir = target[axis] > cell_[axis] ? 1 : 0;
        key(names[axis][dir]);
        cell_[axis] += dir ? 1 : -1;
      }
    }
  }
  /// The grid cell nearest the centre of the widget `name` on the panel's plane.
  std::array<int, 3> cell_of(const std::string& name) const {
    for (const auto& w : probe_.widgets(0)) {
      if (w.name != name) continue;
      const Vec2 c = w.rect.center();
      const Vec3 world = DesktopRig::home_pip().to_world(Vec3(c.x(), c.y(), 0));
      const Vec3 steps = (world - DesktopRig::home_pen().position) / DesktopRig::kStep;
      // Rounded to a millionth of a step first, so that a centre half way
      // between two cells (the Point button's x) always goes the same way.
      const auto nearest = [](double v) { return static_cast<int>(std::lround(std::round(v * 1e6) / 1e6)); };
      const std::array<int, 3> cell{nearest(steps.x()), nearest(steps.y()), nearest(steps.z())};
      const Vec3 local = DesktopRig::home_pip().to_local(tip_at(cell));
      EXPECT_TRUE(w.rect.contains(local.x(), local.y())) << name;
      EXPECT_NEAR(local.z(), 0.0, 0.005) << name;  // within the slab that counts as at the PIP
      return cell;
    }
    ADD_FAILURE() << "no widget " << name;
    return cell_;
  }
  void press_widget(const std::string& name) {
    move_to(cell_of(name));
    click();
  }

  const std::vector<KeyEvent>& events() const { return events_; }
  const interaction::InteractionLayer& probe() const { return probe_; }
  std::string jsonl() const {
    std::string out = "# a KeyScript of the AR tests\n";
    for (const auto& k : events_) {
      nlohmann::ordered_json j;
      j["t"] = k.t;
      j["key"] = k.key;
      if (k.key == "space") j["down"] = k.down;
      out += j.dump() + "\n";
    }
    return out;
  }

 private:
  double dt_;
  std::vector<KeyEvent> events_;
  std::array<int, 3> cell_{0, 0, 0};
  Construction probe_construction_;  // before probe_: the layer keeps a reference
  interaction::InteractionLayer probe_{probe_construction_};
};

}  // namespace c3d::ar::test
