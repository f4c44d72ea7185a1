// The pen at the PIP: hover (help note and preview), buttons, menus, sliders.
#include <algorithm>
#include <cmath>

#include "c3d/core/errors.h"
#include "c3d/core/scene_writer.h"
#include "interaction/layer_impl.h"

namespace c3d::interaction {

using detail::ordered_json;

std::optional<Vec3> InteractionLayer::Impl::at_panel(const UserState& u, const Vec3& tip) const {
  if (!u.pip) return std::nullopt;
  const Vec3 q = u.pip->to_local(tip);
  using G = PanelGeometry;
  if (std::abs(q.x()) <= G::kHalfWidth && std::abs(q.y()) <= G::kHalfHeight &&
      q.z() >= -G::kBelow && q.z() <= G::kAbove)
    return q;
  return std::nullopt;
}

const std::vector<Widget>& InteractionLayer::Impl::widgets_of(UserState& u) const {
  if (!u.widgets_valid) {
    u.widgets = layout.widgets(u.menu_offset, u.open_menu);
    u.widgets_valid = true;
  }
  return u.widgets;
}

const Widget* InteractionLayer::Impl::widget_at(UserState& u, const Vec3& panel) const {
  for (const Widget& w : widgets_of(u))
    if (w.rect.contains(panel.x(), panel.y())) return &w;
  return nullptr;
}

MappingInput InteractionLayer::Impl::mapping_input(
    const UserState& u, const std::optional<std::string>& choice,
    const std::optional<std::string>& alternative) const {
  MappingInput in;
  in.selection = selected_objects(u);
  in.row_ends = u.row_ends;
  for (const SliderSpec& s : slider_specs())
    if (s.fills_new_objects) in.values[s.field] = u.slider_values.at(s.field);
  in.choice = choice;
  in.alternative = alternative;
  return in;
}

void InteractionLayer::Impl::sync_tools() {
  const std::vector<const UserTool*> tools = c.tools();
  if (tools.size() == tools_shown) return;
  layout.set_tools(tools);
  tools_shown = tools.size();
  for (auto& [id, u] : users) u.widgets_valid = false;
}

void InteractionLayer::Impl::press_tool_define(LayerOutput& out, double t, UserState& u, ToolDefineButton b) {
  if (b == ToolDefineButton::Inputs) {
    if (u.selection.empty()) {
      set_status(out, t, u, "tool inputs: select the inputs of the new tool first", true);
      return;
    }
    u.tool_inputs = u.selection;
    std::string list;
    for (const auto& id : u.tool_inputs) list += (list.empty() ? "" : ", ") + id;
    clear_selection(out, t, u);
    set_status(out, t, u, "Inputs of the new tool: " + list + ". Select its outputs and press save tool.", false);
    return;
  }
  if (u.tool_inputs.empty()) {
    set_status(out, t, u, "save tool: choose the tool's inputs first (select them, press tool inputs)", true);
    return;
  }
  if (u.selection.empty()) {
    set_status(out, t, u, "save tool: select the tool's outputs first", true);
    return;
  }
  // The first free name tool1, tool2, ...
  std::string name;
  for (int k = static_cast<int>(c.tools().size()) + 1;; ++k) {
    name = "tool" + std::to_string(k);
    if (!c.find_tool(name) && !c.registry().find(name)) break;
  }
  ordered_json cmd = {{"op", "define_tool"}, {"name", name}, {"inputs", u.tool_inputs},
                      {"outputs", u.selection}, {"user", u.user}};
  if (apply(out, t, u, std::move(cmd))) {
    u.tool_inputs.clear();
    clear_selection(out, t, u);
    set_status(out, t, u, "Saved the tool '" + name + "' in the Tools menu: " + inputs_text(*c.find_tool(name)), false);
  }
}

void InteractionLayer::Impl::pip_hover(LayerOutput& out, double t, UserState& u,
                                       const Vec3& panel) {
  sync_tools();
  const Widget* w = widget_at(u, panel);
  const std::string name = w ? w->name : std::string();
  if (name != u.hovered) {
    u.hovered = name;
    u.help = w ? help_note(*w) : std::string();
    emit(out, t, "hover",
         {{"user", u.user},
          {"widget", w ? ordered_json(name) : ordered_json(nullptr)},
          {"help", u.help}});
  }
  if (w && w->type == WidgetType::OpButton) update_preview(out, t, u, w);
  else clear_preview(out, t, u);
}

void InteractionLayer::Impl::leave_pip(LayerOutput& out, double t, UserState& u) {
  if (!u.hovered.empty()) {
    u.hovered.clear();
    u.help.clear();
    emit(out, t, "hover", {{"user", u.user}, {"widget", nullptr}, {"help", ""}});
  }
  clear_preview(out, t, u);
}

void InteractionLayer::Impl::clear_preview(LayerOutput& out, double t, UserState& u) {
  if (!u.preview_shown) return;
  u.preview_shown = false;
  u.preview_key.clear();
  emit(out, t, "preview", {{"user", u.user}, {"widget", nullptr}});
}

void InteractionLayer::Impl::update_preview(LayerOutput& out, double t, UserState& u,
                                            const Widget* w) {
  // Recomputed when the button, the selection, a slider or the history changes.
  // (appended piece by piece: "|" + std::string trips GCC 12's false -Wrestrict, PR 105651)
  std::string key = w->name;
  auto add = [&key](const std::string& piece) {
    key += '|';
    key += piece;
  };
  for (const auto& id : u.selection) add(id);
  key += '#';
  for (std::size_t r : u.row_ends) add(std::to_string(r));
  for (const auto& [k, v] : u.slider_values) add(number_text(v));
  add(std::to_string(c.undo_position()));
  add(std::to_string(c.size()));
  add(std::to_string(issued));
  if (u.preview_shown && key == u.preview_key) return;
  u.preview_key = key;
  u.preview_shown = true;
  ordered_json data = {{"user", u.user}, {"widget", w->name}, {"op", w->op->name}};
  const MappingResult m = map_selection(*w->op, mapping_input(u, w->choice, w->alternative));
  if (!m.command) {
    data["error"] = m.error;
    emit(out, t, "preview", std::move(data));
    return;
  }
  data["command"] = *m.command;
  try {
    const Evaluation e = c.preview(nlohmann::json(*m.command));
    data["kind"] = std::string(kind_name(e.kind));
    data["defined"] = e.defined();
    if (e.defined()) value_to_json(*e.value, data);
    else data["reason"] = e.reason;
  } catch (const CommandError& e) {
    data["error"] = e.what();
  }
  emit(out, t, "preview", std::move(data));
}

void InteractionLayer::Impl::emit_menu(LayerOutput& out, double t, UserState& u) {
  u.widgets_valid = false;
  ordered_json visible = ordered_json::array();
  for (Menu m : layout.visible_menus(u.menu_offset)) visible.push_back(std::string(menu_name(m)));
  emit(out, t, "menu",
       {{"user", u.user},
        {"visible", std::move(visible)},
        {"open", u.open_menu ? ordered_json(std::string(menu_name(*u.open_menu)))
                             : ordered_json(nullptr)},
        {"offset", u.menu_offset}});
}

void InteractionLayer::Impl::pip_press(LayerOutput& out, double t, UserState& u,
                                       const Vec3& panel) {
  u.press = UserState::Press::Pip;
  sync_tools();
  const Widget* found = widget_at(u, panel);
  if (!found) return;
  const Widget w = *found;  // the widget list may be rebuilt below
  switch (w.type) {
    case WidgetType::MenuLeft:
    case WidgetType::MenuRight:
      u.menu_offset = layout.scrolled(u.menu_offset, w.type == WidgetType::MenuRight);
      emit_menu(out, t, u);
      break;
    case WidgetType::MenuTab:
      u.open_menu = u.open_menu == w.menu ? std::nullopt : w.menu;
      emit_menu(out, t, u);
      break;
    case WidgetType::OpButton:
      press_op(out, t, u, w);
      break;
    case WidgetType::SystemButton:
      press_system(out, t, u, *w.system);
      break;
    case WidgetType::ToolDefine:
      press_tool_define(out, t, u, *w.tool_define);
      break;
    case WidgetType::Slider:
      u.press = UserState::Press::Slider;
      u.slider = w.slider;
      u.last_slider = w.slider->field;
      slider_to(out, t, u, panel);
      break;
  }
}

void InteractionLayer::Impl::press_op(LayerOutput& out, double t, UserState& u, const Widget& w) {
  const MappingResult m = map_selection(*w.op, mapping_input(u, w.choice, w.alternative));
  if (!m.command) {
    set_status(out, t, u, m.error, true);
    return;
  }
  ordered_json cmd = *m.command;
  add_attributes(u, cmd);
  if (auto o = apply(out, t, u, std::move(cmd))) {
    clear_selection(out, t, u);
    set_status(out, t, u, describe_created(*o), false);
  }
}

void InteractionLayer::Impl::slider_to(LayerOutput& out, double t, UserState& u,
                                       const Vec3& panel) {
  if (!u.slider) return;
  const SliderSpec& s = *u.slider;
  Rect track{};
  bool found = false;
  for (const Widget& w : widgets_of(u))
    if (w.type == WidgetType::Slider && w.slider == u.slider) {
      track = w.rect;
      found = true;
    }
  if (!found) return;
  const double f = std::clamp((panel.x() - track.x0) / (track.x1 - track.x0), 0.0, 1.0);
  const int64_t step =
      s.min_step + static_cast<int64_t>(std::llround(f * double(s.max_step - s.min_step)));
  const double value = s.value(step);
  if (u.slider_steps[s.field] == step && u.slider_values[s.field] == value) return;
  u.slider_steps[s.field] = step;
  u.slider_values[s.field] = value;
  emit(out, t, "slider", {{"user", u.user}, {"field", s.field}, {"value", value}});
  // Live: the first selected object with this field follows.
  for (const auto& id : u.selection) {
    auto o = c.find(id);
    if (!o) continue;
    const int i = o->definition.op->field_index(s.field);
    if (i < 0 || !o->definition.op->fields[i].settable) continue;
    ordered_json cmd = {{"op", "set"}, {"id", id}};
    if (o->definition.op->fields[i].type == FieldType::Integer)
      cmd[s.field] = static_cast<int64_t>(std::llround(value));
    else cmd[s.field] = value;
    if (apply(out, t, u, std::move(cmd)))
      set_status(out, t, u, id + ": " + s.field + " = " + number_text(value), false);
    return;
  }
  set_status(out, t, u, s.field + " = " + number_text(value) + " for new objects", false);
}

void InteractionLayer::Impl::press_system(LayerOutput& out, double t, UserState& u,
                                          SystemButton b) {
  switch (b) {
    case SystemButton::Point:
      u.point_mode = !u.point_mode;
      emit(out, t, "mode", {{"user", u.user}, {"point_mode", u.point_mode}});
      set_status(out, t, u, u.point_mode ? "point mode on" : "point mode off", false);
      return;
    case SystemButton::Frenet:
      press_frenet(out, t, u);
      return;
    case SystemButton::Undo:
    case SystemButton::Redo: {
      const bool undo = b == SystemButton::Undo;
      if (undo ? !c.can_undo() : !c.can_redo()) {
        set_status(out, t, u, undo ? "nothing to undo" : "nothing to redo", true);
        return;
      }
      if (apply(out, t, u, {{"op", undo ? "undo" : "redo"}}))
        set_status(out, t, u, undo ? "undone" : "redone", false);
      return;
    }
    case SystemButton::Delete: {
      if (u.selection.empty()) {
        set_status(out, t, u, "Delete: select the objects to delete first", true);
        return;
      }
      const std::vector<std::string> doomed = u.selection;
      std::size_t removed = 0;
      for (const auto& id : doomed) {
        if (!c.find(id)) continue;  // already gone with an earlier one
        if (auto o = apply(out, t, u, {{"op", "delete"}, {"id", id}})) removed += o->ids.size();
      }
      clear_selection(out, t, u);
      set_status(out, t, u, "deleted " + std::to_string(removed) + " object" + (removed == 1 ? "" : "s"),
                 false);
      return;
    }
    case SystemButton::Deselect:
      clear_selection(out, t, u);
      set_status(out, t, u, "selection cleared", false);
      return;
    case SystemButton::Row: {
      if (u.selection.empty()) {
        set_status(out, t, u, "Row: select the points of a row first", true);
        return;
      }
      if (u.row_ends.empty() || u.row_ends.back() != u.selection.size())
        u.row_ends.push_back(u.selection.size());
      emit_selection(out, t, u);
      set_status(out, t, u, "row " + std::to_string(u.row_ends.size()) + " ends", false);
      return;
    }
    case SystemButton::NextPart: {
      for (const auto& id : u.selection) {
        auto o = c.find(id);
        if (!o) continue;
        const OperationSpec& op = *o->definition.op;
        const int i = op.field_index("index");
        if (i < 0 || !op.fields[i].settable || op.fields[i].type != FieldType::Integer) continue;
        const int64_t* cur = std::get_if<int64_t>(&o->definition.fields[i]);
        const int64_t size = static_cast<int64_t>(op.fields[i].max) + 1;
        const int64_t next = ((cur ? *cur : 0) + 1) % size;
        if (apply(out, t, u, {{"op", "set"}, {"id", id}, {"index", next}}))
          set_status(out, t, u, id + ": part " + std::to_string(next), false);
        return;
      }
      set_status(out, t, u, "Next: select an intersection or a common tangent first", true);
      return;
    }
    case SystemButton::LayerPrev:
    case SystemButton::LayerNext: {
      const int64_t n = opt.max_layer + 1;
      u.active_layer = ((u.active_layer + (b == SystemButton::LayerNext ? 1 : -1)) % n + n) % n;
      break;
    }
    case SystemButton::LayerHide: {
      auto it = std::lower_bound(u.hidden_layers.begin(), u.hidden_layers.end(), u.active_layer);
      if (it != u.hidden_layers.end() && *it == u.active_layer) u.hidden_layers.erase(it);
      else u.hidden_layers.insert(it, u.active_layer);
      set_highlight(out, t, u, std::nullopt);
      break;
    }
    case SystemButton::Animate:
    case SystemButton::AnimateOnce:
      press_animate(out, t, u, b == SystemButton::Animate ? AnimationMode::Bounce : AnimationMode::Once);
      return;
    case SystemButton::Check:
      press_check(out, t, u);
      return;
    case SystemButton::Slower:
    case SystemButton::Faster:
      press_speed(out, t, u, b == SystemButton::Faster ? 1 : -1);
      return;
    case SystemButton::LayerAssign: {
      if (u.selection.empty()) {
        set_status(out, t, u, "To layer: select the objects to move first", true);
        return;
      }
      for (const auto& id : std::vector<std::string>(u.selection))
        if (c.find(id)) apply(out, t, u, {{"op", "set"}, {"id", id}, {"layer", u.active_layer}});
      set_status(out, t, u, "moved to layer " + std::to_string(u.active_layer), false);
      return;
    }
  }
  // Layer changes.
  ordered_json hidden = ordered_json::array();
  for (int64_t l : u.hidden_layers) hidden.push_back(l);
  emit(out, t, "layer", {{"user", u.user}, {"active", u.active_layer}, {"hidden", hidden}});
  const bool shown = !std::binary_search(u.hidden_layers.begin(), u.hidden_layers.end(), u.active_layer);
  set_status(out, t, u,
             "active layer " + std::to_string(u.active_layer) + (shown ? "" : " (hidden)"), false);
}

void InteractionLayer::Impl::press_frenet(LayerOutput& out, double t, UserState& u) {
  const OperationSpec* ff = c.registry().find("frenet_frame");
  if (!ff) {
    set_status(out, t, u, "Frenet: no frenet_frame operation", true);
    return;
  }
  auto toggle = [&](const ObjectView& o) {
    const bool visible = !o.definition.attributes.visible;
    const std::string id = o.definition.id;
    if (apply(out, t, u, {{"op", "set"}, {"id", id}, {"visible", visible}})) {
      emit(out, t, "frenet", {{"user", u.user}, {"id", id}, {"visible", visible}});
      set_status(out, t, u, "Frenet frame " + id + (visible ? " shown" : " hidden"), false);
    }
  };
  // A selected frame: show or hide it.
  for (const auto& id : u.selection)
    if (auto o = c.find(id); o && o->definition.op == ff) return toggle(*o);
  const MappingResult m = map_selection(*ff, mapping_input(u, std::nullopt));
  if (!m.command) {
    set_status(out, t, u, "Frenet: select a curve and a point on it (or a frame); " + m.error,
               true);
    return;
  }
  // The frame of this curve and point, if there is one already.
  const std::string curve = (*m.command)["curve"], point = (*m.command)["point"];
  const int cs = c.find(curve)->slot, ps = c.find(point)->slot;
  const int ci = ff->field_index("curve"), pi = ff->field_index("point");
  for (const ObjectView& o : c.objects()) {
    if (o.definition.op != ff) continue;
    const Ref* a = std::get_if<Ref>(&o.definition.fields[ci]);
    const Ref* b = std::get_if<Ref>(&o.definition.fields[pi]);
    if (a && b && a->slot == cs && b->slot == ps) return toggle(o);
  }
  ordered_json cmd = *m.command;
  add_attributes(u, cmd);
  if (auto o = apply(out, t, u, std::move(cmd))) {
    emit(out, t, "frenet", {{"user", u.user}, {"id", o->id}, {"visible", true}});
    set_status(out, t, u, describe_created(*o), false);
  }
}

}  // namespace c3d::interaction
