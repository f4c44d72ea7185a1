#include "c3d/classroom/view_messages.h"

namespace c3d::classroom {

namespace {

using nlohmann::ordered_json;

ordered_json pose_json(const std::optional<interaction::Pose>& p) {
  if (!p) return nullptr;
  const auto& q = p->rotation;
  return {{"pos", {p->position.x(), p->position.y(), p->position.z()}}, {"rot", {q.w(), q.x(), q.y(), q.z()}}};
}

const char* widget_type_name(interaction::WidgetType t) {
  switch (t) {
    case interaction::WidgetType::MenuLeft: return "menu_left";
    case interaction::WidgetType::MenuRight: return "menu_right";
    case interaction::WidgetType::MenuTab: return "tab";
    case interaction::WidgetType::OpButton: return "op";
    case interaction::WidgetType::SystemButton: return "system";
    case interaction::WidgetType::Slider: return "slider";
    case interaction::WidgetType::ToolDefine: return "tool";
  }
  return "";
}

/// Whether a widget shows as pressed: the open menu's tab, point mode's button.
bool widget_on(const interaction::Widget& w, const interaction::UserView& v) {
  if (w.type == interaction::WidgetType::MenuTab) return w.menu && v.open_menu && *w.menu == *v.open_menu;
  if (w.name == "sys:point") return v.point_mode;
  if (w.name == "sys:animate" || w.name == "sys:animate_once") return v.animating.has_value();
  return false;
}

}  // namespace

ordered_json user_view_json(const interaction::UserView& v, const UserExtras& extras) {
  ordered_json u;
  u["user"] = v.user;
  u["name"] = extras.name;
  u["color"] = v.color;
  u["connected"] = extras.connected;
  u["placement"] = extras.placement;
  u["buttons"] = extras.buttons;
  u["pen"] = pose_json(v.pen);
  u["pip"] = pose_json(v.pip);
  u["hmd"] = pose_json(v.viewpoint);
  u["pen_at_pip"] = v.pen_at_pip;
  u["point_mode"] = v.point_mode;
  u["selection"] = v.selection;
  u["highlight"] = v.highlight ? ordered_json(*v.highlight) : ordered_json(nullptr);
  u["dragging"] = v.dragging ? ordered_json(*v.dragging) : ordered_json(nullptr);
  u["hovered"] = v.hovered;
  u["help"] = v.help;
  u["status"] = v.status;
  u["status_error"] = v.status_error;
  u["open_menu"] = v.open_menu ? ordered_json(std::string(menu_name(*v.open_menu))) : ordered_json(nullptr);
  u["menu_offset"] = v.menu_offset;
  u["active_layer"] = v.active_layer;
  u["hidden_layers"] = v.hidden_layers;
  ordered_json sliders = ordered_json::object();
  for (const auto& [field, value] : v.slider_values) sliders[field] = value;
  u["sliders"] = std::move(sliders);
  return u;
}

ordered_json pip_json(int64_t user, const std::vector<interaction::Widget>& widgets,
                      const interaction::UserView& view) {
  ordered_json list = ordered_json::array();
  for (const auto& w : widgets)
    list.push_back({{"name", w.name},
                    {"type", widget_type_name(w.type)},
                    {"label", w.label},
                    {"rect", {w.rect.x0, w.rect.y0, w.rect.x1, w.rect.y1}},
                    {"on", widget_on(w, view)}});
  return {{"type", "pip"}, {"user", user}, {"widgets", std::move(list)}};
}

}  // namespace c3d::classroom
