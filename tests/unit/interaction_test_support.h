#pragma once
// Shared helpers of the interaction tests: a scripted user who holds a pen, a
// PIP and an HMD and sends their samples at 120 Hz to an InteractionLayer -
// pointing at objects, clicking, dragging and pressing PIP widgets by name -
// collecting everything the layer outputs.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "c3d/core/construction.h"
#include "c3d/core/errors.h"
#include "c3d/core/interaction/interaction_layer.h"
#include "c3d/core/journal/records.h"
#include "c3d/core/state_hash.h"

namespace c3d::itest {

using namespace c3d::interaction;
using nlohmann::json;
using nlohmann::ordered_json;
using J = nlohmann::ordered_json;  // commands and events are ordered: compare with J

inline void exec(Construction& c, const std::string& command) { c.apply(json::parse(command)); }

/// A circle of radius 0.1 about the origin in the xy plane, running from +x
/// towards +y (its point at parameter s is 0.1 (cos s, sin s, 0)), and P glued
/// to it nearest `near` (JSON "[x,y,z]"): the animation tests' scene.
inline Construction& with_circle_and_point(Construction& c, const std::string& near) {
  exec(c, R"({"op":"point","id":"O","at":[0,0,0]})");
  exec(c, R"({"op":"point","id":"X","at":[0.1,0,0]})");
  exec(c, R"({"op":"point","id":"Y","at":[0,0.1,0]})");
  exec(c, R"({"op":"circle","id":"k","center":"O","point":"X","plane_point":"Y"})");
  exec(c, R"({"op":"point_on","id":"P","object":"k","near":)" + near + "}");
  return c;
}

/// Grid and generated names ("G" + 1 + 2 = "G12"), without string
/// concatenation chains (GCC 12's false -Wrestrict, PR 105651).
inline std::string name(const char* prefix, int i, int j = -1) {
  std::string s(prefix);
  s += std::to_string(i);
  if (j >= 0) s += std::to_string(j);
  return s;
}
inline void add_point(Construction& c, const std::string& id, const Vec3& p) {
  c.apply(json{{"op", "point"}, {"id", id}, {"at", {p.x(), p.y(), p.z()}}});
}

/// Candidate tip positions on an object's geometry, for pointing at it.
inline std::vector<Vec3> points_on(const Value& v) {
  std::vector<Vec3> out;
  const double fractions[] = {0.5, 0.3, 0.7, 0.15, 0.85, 0.4, 0.6, 0.05, 0.95, 0.22, 0.78};
  auto perp = [](const Vec3& n) {
    const Vec3 a = std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
    return n.cross(a).normalized();
  };
  if (auto* p = std::get_if<PointValue>(&v)) {
    out.push_back(p->point);
  } else if (auto* l = std::get_if<LineValue>(&v)) {
    const Vec3 a = l->segment ? l->segment->first : l->point - 0.9 * l->direction;
    const Vec3 b = l->segment ? l->segment->second : l->point + 0.9 * l->direction;
    for (double f : fractions) out.push_back(a + f * (b - a));
  } else if (auto* pl = std::get_if<PlaneValue>(&v)) {
    const Vec3 u = perp(pl->normal), w = pl->normal.cross(u);
    for (double f : fractions)
      for (double g : {0.1, -0.2, 0.3}) out.push_back(pl->point + (f - 0.5) * 0.6 * u + g * w);
  } else if (auto* s = std::get_if<SphereValue>(&v)) {
    for (const Vec3& d : {Vec3(1, 0, 0), Vec3(0, 0, 1), Vec3(0, -1, 0), Vec3(-1, 0, 0),
                          Vec3(0, 1, 0), Vec3(0, 0, -1), Vec3(1, 1, 1).normalized()})
      out.push_back(s->center + s->radius * d);
  } else if (auto* f = std::get_if<FrameValue>(&v)) {
    for (const Vec3& a : {f->tangent, f->normal, f->binormal}) out.push_back(f->origin + 0.07 * a);
  } else if (auto* k = std::get_if<CurvaturesValue>(&v)) {
    for (const Vec3& a : {k->dir1, k->dir2, k->normal}) out.push_back(k->point + 0.07 * a);
  } else if (CurvePtr cv = as_curve(v)) {
    double t0 = cv->first_parameter(), t1 = cv->last_parameter();
    for (double f : fractions) out.push_back(cv->point(t0 + f * (t1 - t0)));
  } else if (SurfacePtr sf = as_surface(v)) {
    const ParameterBounds b = sf->bounds();
    for (double f : fractions)
      for (double g : {0.5, 0.3, 0.7})
        out.push_back(sf->point(b.u0 + f * (b.u1 - b.u0), b.v0 + g * (b.v1 - b.v0)));
  } else if (auto* so = std::get_if<SolidValue>(&v)) {
    for (const SurfacePtr& face : so->solid->faces()) {
      const ParameterBounds b = face->bounds();
      for (double f : {0.5, 0.3, 0.7})
        out.push_back(face->point(b.u0 + f * (b.u1 - b.u0), b.v0 + 0.5 * (b.v1 - b.v0)));
    }
  }
  return out;
}

/// One scripted user. `last` holds the output of the last action (a click,
/// a press, a hover, ... or a single pen sample).
class Rig {
  struct Action {
    Rig& r;
    bool outer;
    explicit Action(Rig& rig) : r(rig), outer(!rig.in_action_) {
      if (outer) {
        r.last = {};
        r.in_action_ = true;
      }
    }
    ~Action() {
      if (outer) r.in_action_ = false;
    }
  };

 public:
  static constexpr double kDt = 1.0 / 120;

  Rig(InteractionLayer& layer, int64_t user = 0, Vec3 pip_origin = Vec3(0, 0, -2))
      : layer_(layer), user_(user), pip_origin_(pip_origin) {}

  /// Puts the HMD and the PIP in place (the PIP far below the scene, facing up).
  void start() {
    Action a(*this);
    journal::Sample h;
    h.t = t;
    h.device = device_name(DeviceType::Hmd, user_);
    h.pos = Vec3(0, -1, 0.5);
    send(h);
    journal::Sample p;
    p.t = t;
    p.device = device_name(DeviceType::Pip, user_);
    p.pos = pip_origin_;
    send(p);
    pen(away(), false);
  }

  /// A place touching nothing.
  Vec3 away() const { return Vec3(5, 5, 5) + Vec3(user_ * 1.0, 0, 0); }

  /// One pen sample at the next time step.
  const LayerOutput& pen(const Vec3& tip, bool down) {
    t += kDt;
    journal::Sample s;
    s.t = t;
    s.device = device_name(DeviceType::Pen, user_);
    s.pos = tip;
    s.buttons = down ? 1 : 0;
    tip_ = tip;
    down_ = down;
    return send(s);
  }
  const LayerOutput& send(const journal::Sample& s) {
    Action a(*this);
    samples.push_back(s);
    LayerOutput out = layer_.feed(s);
    LayerOutput copy = out;
    log.append(std::move(copy));
    last.append(std::move(out));
    return last;
  }

  /// Moves there in `steps` samples (straight line), button as it is.
  void move_to(const Vec3& tip, int steps = 1) {
    Action a(*this);
    const Vec3 from = tip_;
    for (int i = 1; i <= steps; ++i) pen(from + (tip - from) * (double(i) / steps), down_);
  }
  /// Move there, press, release.
  void click(const Vec3& tip) {
    Action a(*this);
    move_to(tip);
    pen(tip, true);
    pen(tip, false);
  }
  /// Points at the object and clicks; fails the test if no point of it picks it.
  void select(const std::string& id) {
    Action a(*this);
    const auto tip = tip_for(id);
    ASSERT_TRUE(tip) << "cannot point at " << id;
    click(*tip);
  }
  std::optional<Vec3> tip_for(const std::string& id) {
    auto o = layer_.construction().find(id);
    if (!o || !o->evaluation.defined()) return std::nullopt;
    for (const Vec3& p : points_on(*o->evaluation.value)) {
      auto hit = layer_.pick(user_, p);
      if (hit && hit->id == id) return p;
    }
    return std::nullopt;
  }
  /// Presses the point and moves it by `delta` in `steps` samples, then releases.
  void drag(const std::string& id, const Vec3& delta, int steps = 10) {
    Action a(*this);
    const auto tip = tip_for(id);
    ASSERT_TRUE(tip) << "cannot point at " << id;
    move_to(*tip);
    pen(*tip, true);
    for (int i = 1; i <= steps; ++i) pen(*tip + delta * (double(i) / steps), true);
    pen(*tip + delta, false);
  }

  /// The world position of a widget's centre, just above the panel.
  std::optional<Vec3> widget_tip(const std::string& name) {
    for (const Widget& w : layer_.widgets(user_))
      if (w.name == name) {
        const Vec2 c = w.rect.center();
        return layer_.panel_to_world(user_, Vec3(c.x(), c.y(), 0.005));
      }
    return std::nullopt;
  }
  /// A point of a widget at fraction fx of its width.
  std::optional<Vec3> widget_tip(const std::string& name, double fx) {
    for (const Widget& w : layer_.widgets(user_))
      if (w.name == name) {
        const double x = w.rect.x0 + fx * (w.rect.x1 - w.rect.x0);
        return layer_.panel_to_world(user_, Vec3(x, w.rect.center().y(), 0.005));
      }
    return std::nullopt;
  }
  void hover(const std::string& name) {
    Action a(*this);
    const auto tip = widget_tip(name);
    ASSERT_TRUE(tip) << "no widget " << name;
    move_to(*tip);
  }
  /// Hovers the widget, presses and releases it; opens the widget's menu first
  /// (scrolling the bar if needed) for "op:" buttons.
  void press(const std::string& name) {
    Action a(*this);
    if (!widget_tip(name) && name.starts_with("op:")) open_menu_of(name);
    const auto tip = widget_tip(name);
    ASSERT_TRUE(tip) << "no widget " << name;
    move_to(*tip);
    pen(*tip, true);
    pen(*tip, false);
  }
  /// Opens the menu holding an operation button (scrolls the bar if needed).
  void open_menu_of(const std::string& button) {
    const PipLayout& layout = layer_.layout();
    for (Menu m : layout.bar())
      for (const OpButton& b : layout.buttons(m))
        if (b.name == button) return open(m);
    ADD_FAILURE() << "no menu has " << button;
  }
  void open(Menu m) {
    Action a(*this);
    const std::string tab = "tab:" + std::string(menu_name(m));
    for (int i = 0; i < 10 && !widget_tip(tab); ++i) press("menu_right");
    if (layer_.view(user_).open_menu != m) press(tab);
  }
  /// Leaves the PIP and the scene (hover and highlight clear).
  void rest() { move_to(away()); }

  /// Commands and events of the whole script so far.
  LayerOutput log;
  LayerOutput last;
  std::vector<journal::Sample> samples;
  double t = 0;

 private:
  InteractionLayer& layer_;
  int64_t user_;
  Vec3 pip_origin_;
  Vec3 tip_ = Vec3(5, 5, 5);
  bool down_ = false;
  bool in_action_ = false;
};

/// Events of one key in an output.
inline std::vector<journal::EventRecord> events_of(const LayerOutput& o, const std::string& key) {
  std::vector<journal::EventRecord> out;
  for (const auto& e : o.events)
    if (e.key == key) out.push_back(e);
  return out;
}

/// The last status text of an output ("" if none).
inline std::string last_status(const LayerOutput& o) {
  auto s = events_of(o, "status");
  return s.empty() ? std::string() : s.back().data["text"].get<std::string>();
}

/// Everything an output holds, as text (for comparing runs).
inline std::string dump(const LayerOutput& o) {
  std::string s;
  for (const auto& c : o.commands)
    s += "C " + json(c.t).dump() + " " + std::to_string(c.seq) + " " + std::to_string(c.user) +
         " " + c.command.dump() + " " + c.hash.value_or("") + "\n";
  for (const auto& e : o.events) s += "E " + json(e.t).dump() + " " + e.key + " " + e.data.dump() + "\n";
  return s;
}

}  // namespace c3d::itest
