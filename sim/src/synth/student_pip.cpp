// The student on the PIP: showing and pressing buttons, point mode,
// selecting by pointing, sliders and layers.
#include <algorithm>
#include <cmath>

#include "c3d/core/errors.h"
#include "c3d/core/interaction/desktop_rig.h"
#include "c3d/core/interaction/input_mapping.h"
#include "synth/pointing.h"
#include "synth/student.h"
#include "synth/student_gestures.h"

namespace c3d::sim::synth::detail {

using interaction::SliderSpec;
using nlohmann::ordered_json;

void Student::show_button(int64_t user, const std::string& widget) {
  if (p_.widget(user, widget)) return;
  const interaction::PipLayout& layout = layer().layout();
  std::optional<Menu> menu;
  for (Menu m : layout.bar())
    for (const auto& b : layout.buttons(m))
      if (b.name == widget) menu = m;
  if (!menu && widget.starts_with("slider:")) menu = Menu::Transform;
  if (!menu && widget.starts_with("tool:")) menu = Menu::Tools;
  if (!menu) throw ScriptError(0, "internal: no menu holds '" + widget + "'");
  const std::string tab = "tab:" + std::string(menu_name(*menu));
  const auto& bar = layout.bar();
  const int n = static_cast<int>(bar.size());
  const int index = static_cast<int>(std::find(bar.begin(), bar.end(), *menu) - bar.begin());
  for (int attempt = 0; attempt < 2 * n && !p_.widget(user, tab); ++attempt) {
    // Scroll the shorter way round.
    const int offset = layer().view(user).menu_offset;
    int right = 0, left = 0;
    while (((index - (offset + right)) % n + n) % n >= interaction::PanelGeometry::kVisibleMenus)
      ++right;
    while (((index - (offset - left)) % n + n) % n >= interaction::PanelGeometry::kVisibleMenus)
      ++left;
    p_.press_widget(user, right <= left ? "menu_right" : "menu_left");
  }
  for (int attempt = 0; attempt < kAttempts && !p_.widget(user, widget); ++attempt)
    p_.press_widget(user, tab);
  if (!p_.widget(user, widget))
    throw ScriptError(0, "the student could not open the menu of '" + widget + "'");
}

void Student::press(int64_t user, const std::string& widget) {
  show_button(user, widget);
  p_.press_widget(user, widget);
}

void Student::set_point_mode(int64_t user, bool on) {
  for (int a = 0; a < kAttempts && layer().view(user).point_mode != on; ++a)
    p_.press_widget(user, "sys:point");
}

void Student::deselect(int64_t user) {
  for (int a = 0; a < kAttempts; ++a) {
    const auto v = layer().view(user);
    if (v.selection.empty() && v.row_ends.empty()) return;
    p_.press_widget(user, "sys:deselect");
  }
}

void Student::click_object(std::size_t line, int64_t user, const std::string& id) {
  const auto tip = tip_for(p_, user, id);
  if (!tip) {
    std::string name = id;
    for (const auto& [script_id, session_id] : ids_)
      if (session_id == id) name = script_id;
    fail(line, "the pen cannot point at '" + name +
                   "': other objects are always nearer (a point at the same place?)");
  }
  p_.click(user, *tip);
}

void Student::select(std::size_t line, int64_t user, const std::vector<std::string>& ids,
                     const std::vector<std::size_t>& rows) {
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    auto v = layer().view(user);
    if (v.selection == ids && v.row_ends == rows) return;
    const bool prefix = v.selection.size() <= ids.size() &&
                        std::equal(v.selection.begin(), v.selection.end(), ids.begin()) &&
                        v.row_ends.empty();
    if (!prefix) deselect(user);
    set_point_mode(user, false);
    for (std::size_t i = layer().view(user).selection.size(); i < ids.size(); ++i) {
      click_object(line, user, ids[i]);
      if (std::find(rows.begin(), rows.end(), i + 1) != rows.end()) p_.press_widget(user, "sys:row");
    }
  }
  const auto v = layer().view(user);
  if (v.selection != ids || v.row_ends != rows) {
    std::string got;
    for (const auto& s : v.selection) got += (got.empty() ? "" : ", ") + s;
    fail(line, "selecting the inputs by pointing failed (selected: " + got + ")");
  }
}

void Student::set_slider(std::size_t line, int64_t user, const std::string& field, double value) {
  const SliderSpec* s = slider_of(field);
  if (!s) fail(line, "internal: no slider '" + field + "'");
  const int64_t step = s->step_of(value);
  if (!p_.desktop() && s->value(step) != value)
    fail(line, "the " + field + " slider cannot give " + ordered_json(value).dump() + " (steps of " +
                   ordered_json(s->value(1) - s->value(0)).dump() + " " + s->unit + " from " +
                   ordered_json(s->value(s->min_step)).dump() + " to " +
                   ordered_json(s->value(s->max_step)).dump() + ")");
  const double fraction = double(step - s->min_step) / double(s->max_step - s->min_step);
  for (int a = 0; a < kAttempts; ++a) {
    const auto v = layer().view(user);
    auto it = v.slider_values.find(field);
    if (it != v.slider_values.end() && (it->second == s->value(step) || (p_.desktop() && a > 0)))
      return;
    show_button(user, "slider:" + field);
    p_.press_slider(user, "slider:" + field, fraction);
  }
  if (layer().view(user).slider_values.at(field) != s->value(step))
    approximate(line, field + " slider set to " +
                          ordered_json(layer().view(user).slider_values.at(field)).dump());
}

void Student::set_active_layer(int64_t user, int64_t target) {
  const int64_t n = layer().options().max_layer + 1;
  for (int a = 0; a < 2 * n && layer().view(user).active_layer != target; ++a) {
    const int64_t cur = layer().view(user).active_layer;
    const int64_t up = ((target - cur) % n + n) % n;
    p_.press_widget(user, up <= n - up ? "sys:layer_next" : "sys:layer_prev");
  }
}

}  // namespace c3d::sim::synth::detail
