// The pen in the scene: highlight, selection, dragging, point mode.
#include <algorithm>

#include "interaction/layer_impl.h"

namespace c3d::interaction {

using detail::ordered_json;
using detail::vec_json;

void InteractionLayer::Impl::on_pen(LayerOutput& out, double t, UserState& u, const Pose& pose,
                                    int64_t buttons) {
  u.pen = pose;
  const Vec3 tip = pose.position;
  const bool down = buttons & 1, was = u.buttons & 1;
  u.buttons = buttons;
  const bool pressed = down && !was, released = !down && was;

  switch (u.press) {
    case UserState::Press::Scene:
      scene_hold(out, t, u, tip);
      if (released) scene_release(out, t, u);
      return;
    case UserState::Press::Slider: {
      if (u.pip) slider_to(out, t, u, u.pip->to_local(tip));
      if (released) {
        u.press = UserState::Press::None;
        u.slider = nullptr;
      }
      return;
    }
    case UserState::Press::Pip:
    case UserState::Press::Consumed:
      if (released) u.press = UserState::Press::None;
      break;  // hover still follows the pen
    case UserState::Press::None:
      break;
  }

  const std::optional<Vec3> panel = at_panel(u, tip);
  if (panel) {
    if (!u.at_pip) {
      u.at_pip = true;
      set_highlight(out, t, u, std::nullopt);
    }
    pip_hover(out, t, u, *panel);
    if (pressed && u.press == UserState::Press::None) pip_press(out, t, u, *panel);
    return;
  }
  if (u.at_pip) {
    u.at_pip = false;
    leave_pip(out, t, u);
  }
  scene_hover(out, t, u, tip);
  if (pressed && u.press == UserState::Press::None) scene_press(out, t, u, tip);
}

PickFilter InteractionLayer::Impl::glue_filter(const UserState& u) const {
  PickFilter f = filter(u);
  f.kinds = kCurveKinds | kSurfaceKinds;
  if (!opt.glue_to_unselected) {
    std::vector<int> slots;
    for (const auto& id : u.selection)
      if (auto o = c.find(id)) slots.push_back(o->slot);
    f.only_slots = std::move(slots);
  }
  return f;
}

void InteractionLayer::Impl::scene_hover(LayerOutput& out, double t, UserState& u,
                                         const Vec3& tip) {
  index.sync(c);
  // In point mode the highlight shows the curve or surface a click glues to.
  const auto hit = index.nearest(tip, u.point_mode ? glue_filter(u) : filter(u));
  set_highlight(out, t, u, hit ? std::optional<std::string>(hit->id) : std::nullopt);
}

void InteractionLayer::Impl::scene_press(LayerOutput& out, double t, UserState& u,
                                         const Vec3& tip) {
  if (u.point_mode) {
    create_point(out, t, u, tip);
    u.press = UserState::Press::Consumed;
    return;
  }
  u.press = UserState::Press::Scene;
  u.press_tip = tip;
  u.press_target = u.highlight;
  u.press_movable = false;
  u.dragging = false;
  u.last_to.reset();
  if (!u.press_target) return;
  auto o = c.find(*u.press_target);
  if (o && o->definition.op->move && o->evaluation.defined())
    if (const auto* p = std::get_if<PointValue>(&*o->evaluation.value)) {
      u.press_movable = true;
      u.press_point = p->point;
    }
}

void InteractionLayer::Impl::scene_hold(LayerOutput& out, double t, UserState& u,
                                        const Vec3& tip) {
  if (!u.press_movable || !u.press_target) return;
  if (!u.dragging) {
    if ((tip - u.press_tip).norm() <= opt.drag_threshold) return;
    u.dragging = true;
    u.drag_token = "pen" + std::to_string(u.user) + ":" + std::to_string(++u.drags);
    emit(out, t, "drag",
         {{"user", u.user}, {"id", *u.press_target}, {"token", u.drag_token}, {"phase", "start"}});
  }
  // The point keeps its offset from the tip. Pressed right on the point the
  // offset is 0 and the point goes exactly where the tip is, so any target is
  // reached bit for bit (press_point + (tip - press_tip) cannot hit every double).
  const Vec3 to = tip + (u.press_point - u.press_tip);
  if (u.last_to && *u.last_to == to) return;
  u.last_to = to;
  const std::string id = *u.press_target;
  apply(out, t, u,
        ordered_json{{"op", "move"}, {"id", id}, {"to", vec_json(to)}, {"drag", u.drag_token}});
}

void InteractionLayer::Impl::scene_release(LayerOutput& out, double t, UserState& u) {
  if (u.dragging && u.press_target) {
    emit(out, t, "drag",
         {{"user", u.user}, {"id", *u.press_target}, {"token", u.drag_token}, {"phase", "end"}});
    set_status(out, t, u, "moved " + *u.press_target, false);
  } else if (u.press_target && c.find(*u.press_target)) {
    toggle_selection(out, t, u, *u.press_target);
  }
  u.press = UserState::Press::None;
  u.press_target.reset();
  u.press_movable = false;
  u.dragging = false;
  u.last_to.reset();
}

void InteractionLayer::Impl::toggle_selection(LayerOutput& out, double t, UserState& u,
                                              const std::string& id) {
  auto it = std::find(u.selection.begin(), u.selection.end(), id);
  if (it == u.selection.end()) {
    u.selection.push_back(id);
  } else {
    const std::size_t k = static_cast<std::size_t>(it - u.selection.begin());
    u.selection.erase(it);
    std::vector<std::size_t> rows;
    for (std::size_t r : u.row_ends) {
      const std::size_t moved = r > k ? r - 1 : r;
      if (moved > 0 && (rows.empty() || rows.back() != moved)) rows.push_back(moved);
    }
    u.row_ends = std::move(rows);
  }
  emit_selection(out, t, u);
}

void InteractionLayer::Impl::create_point(LayerOutput& out, double t, UserState& u,
                                          const Vec3& tip) {
  index.sync(c);
  const auto hit = index.nearest(tip, glue_filter(u));
  ordered_json cmd;
  if (hit) cmd = {{"op", "point_on"}, {"object", hit->id}, {"near", vec_json(tip)}};
  else cmd = {{"op", "point"}, {"at", vec_json(tip)}};
  add_attributes(u, cmd);
  if (auto o = apply(out, t, u, std::move(cmd)))
    set_status(out, t, u,
               describe_created(*o) + (hit ? " on " + hit->id : std::string()), false);
}

}  // namespace c3d::interaction
