#include "c3d/core/interaction/pip_layout.h"

#include <algorithm>
#include <cmath>

#include "c3d/core/interaction/input_mapping.h"
#include "c3d/core/number_text.h"

namespace c3d::interaction {

namespace {

constexpr Menu kSeedBar[] = {Menu::TwoD,      Menu::ThreeD,    Menu::Construct,
                             Menu::Intersect, Menu::Transform, Menu::Diffgeo};
constexpr Menu kAllMenus[] = {Menu::Points,    Menu::TwoD,      Menu::ThreeD,
                              Menu::Construct, Menu::Intersect, Menu::Transform,
                              Menu::Diffgeo,   Menu::Measure,   Menu::Edit};
constexpr int kMenuCount = 9;  // the registry's menus (not Tools: its buttons are tool_buttons_)

struct SystemInfo {
  SystemButton button;
  const char* name;
  const char* label;
  const char* help;
};

constexpr SystemInfo kSystem[kSystemButtonCount] = {
    {SystemButton::Point, "point", "Point",
     "Point mode on/off. On: a click creates a point at the pen tip, glued to a selected curve "
     "or surface when the tip is near it. Off: the object nearest the pen is highlighted and a "
     "click selects or deselects it; pressing on a point and moving drags it."},
    {SystemButton::Frenet, "frenet", "Frenet",
     "Shows or hides the Frenet frame at the selected point of the selected curve (select a "
     "curve and a point on it, or a frame)."},
    {SystemButton::Undo, "undo", "Undo", "Takes the last step back (a whole drag is one step)."},
    {SystemButton::Redo, "redo", "Redo", "Does the step undone last again."},
    {SystemButton::Delete, "delete", "Delete",
     "Deletes the selected objects and everything that depends on them."},
    {SystemButton::Deselect, "deselect", "Deselect", "Clears the selection."},
    {SystemButton::Row, "row", "Row",
     "Ends a row of selected points: grids of points (NURBS and interpolated surfaces) are "
     "selected row by row."},
    {SystemButton::NextPart, "next", "Next",
     "Switches the selected intersection or common tangent to its next part (index + 1)."},
    {SystemButton::LayerPrev, "layer_prev", "Layer -", "Makes the previous layer active."},
    {SystemButton::LayerNext, "layer_next", "Layer +",
     "Makes the next layer active: new objects are created in the active layer."},
    {SystemButton::LayerHide, "layer_hide", "Hide layer",
     "Hides or shows the active layer in your view (hidden objects cannot be picked)."},
    {SystemButton::LayerAssign, "layer_assign", "To layer",
     "Moves the selected objects to the active layer."},
    {SystemButton::Animate, "animate", "Animate",
     "Starts or stops an animation: the selected point glued to a curve runs along it (or the "
     "selected helix or sweep runs its last-used slider's range), back and forth, the whole range "
     "in 4 seconds (Slower and Faster change that). A whole run is one step for Undo."},
    {SystemButton::AnimateOnce, "animate_once", "Run once",
     "Like Animate, but runs once from the start of the range to its end, then stops."},
    {SystemButton::Check, "check", "Check",
     "Asks whether your construction solves the exercise's tasks: per task done or not yet, "
     "with a hint (only in exercises that allow checks; they may limit how many)."},
    {SystemButton::Slower, "slower", "Slower",
     "Halves the animation speed, also of the animation running now (down to a whole range in 32 seconds)."},
    {SystemButton::Faster, "faster", "Faster",
     "Doubles the animation speed, also of the animation running now (up to a whole range in half a second)."},
};

std::string label_of(const std::string& op, const std::optional<std::string>& choice) {
  std::string s = op;
  std::replace(s.begin(), s.end(), '_', ' ');
  if (choice) s += " " + *choice;
  return s;
}

}  // namespace

int64_t SliderSpec::step_of(double v) const {
  const double s = std::round(v * denominator / numerator);
  if (!(s == s)) return initial_step;
  return std::clamp(static_cast<int64_t>(std::clamp(s, -1e15, 1e15)), min_step, max_step);
}

const std::vector<SliderSpec>& slider_specs() {
  static const std::vector<SliderSpec> specs = {
      {"parameter", -100, 100, 20, 1, 1000, "m/rad"},
      {"angle", 1, 96, 24, 15, 1, "°"},
      {"scale", 1, 200, 100, 1, 100, "", false},
  };
  return specs;
}

PipLayout::PipLayout(const OperationRegistry& registry) : registry_(registry), buttons_(kMenuCount) {
  for (const auto& op : registry.all()) {
    auto& list = buttons_[static_cast<int>(op->menu)];
    list.push_back({op.get(), std::nullopt, "op:" + op->name, std::nullopt, label_of(op->name, std::nullopt)});
    for (const FieldSpec& f : op->fields)
      if (f.type == FieldType::RefOrName && f.required)
        for (const std::string& c : f.choices)
          list.push_back({op.get(), c, "op:" + op->name + ":" + c, std::nullopt, label_of(op->name, c)});
    for (const std::string& a : alternative_buttons(*op))
      list.push_back({op.get(), std::nullopt, "op:" + op->name + ":" + a, a, label_of(op->name, a)});
  }
  for (Menu m : kSeedBar) bar_.push_back(m);
  for (Menu m : kAllMenus)
    if (m != Menu::Points && m != Menu::Edit &&
        std::find(bar_.begin(), bar_.end(), m) == bar_.end() && !buttons(m).empty())
      bar_.push_back(m);
  bar_.push_back(Menu::Tools);  // always: its define buttons make the first tool
}

void PipLayout::set_tools(const std::vector<const UserTool*>& tools) {
  auto& list = tool_buttons_;
  list.clear();
  for (const UserTool* t : tools)
    if (!is_forbidden(t->name)) list.push_back({t->op.get(), std::nullopt, "op:" + t->name, std::nullopt, label_of(t->name, std::nullopt)});
}

void PipLayout::set_forbidden(const std::vector<std::string>& names) {
  forbidden_ = names;
  std::sort(forbidden_.begin(), forbidden_.end());
  for (auto& list : buttons_)
    std::erase_if(list, [&](const OpButton& b) { return is_forbidden(b.op->name); });
  std::erase_if(tool_buttons_, [&](const OpButton& b) { return is_forbidden(b.op->name); });
}

bool PipLayout::is_forbidden(std::string_view name) const {
  return std::binary_search(forbidden_.begin(), forbidden_.end(), name, std::less<>());
}

const std::vector<OpButton>& PipLayout::buttons(Menu m) const {
  if (m == Menu::Tools) return tool_buttons_;
  return buttons_[static_cast<int>(m)];
}

std::vector<Menu> PipLayout::visible_menus(int offset) const {
  std::vector<Menu> out;
  const int n = static_cast<int>(bar_.size());
  for (int i = 0; i < std::min(n, PanelGeometry::kVisibleMenus); ++i)
    out.push_back(bar_[((offset + i) % n + n) % n]);
  return out;
}

int PipLayout::scrolled(int offset, bool right_arrow) const {
  const int n = static_cast<int>(bar_.size());
  return ((offset + (right_arrow ? 1 : -1)) % n + n) % n;
}

bool PipLayout::shows_sliders(Menu m) const {
  for (const OpButton& b : buttons(m))
    for (const FieldSpec& f : b.op->fields)
      for (const SliderSpec& s : slider_specs())
        if (s.fills_new_objects && f.settable && f.name == s.field) return true;
  return false;
}

std::vector<Widget> PipLayout::widgets(int offset, std::optional<Menu> open) const {
  using G = PanelGeometry;
  std::vector<Widget> out;
  const Rect bar = G::kMenuBar;
  const double arrow = 0.02;
  out.push_back({WidgetType::MenuLeft, "menu_left", {bar.x0, bar.y0, bar.x0 + arrow, bar.y1}});
  out.back().label = "<";
  out.push_back(
      {WidgetType::MenuRight, "menu_right", {bar.x0 + arrow, bar.y0, bar.x0 + 2 * arrow, bar.y1}});
  out.back().label = ">";
  const std::vector<Menu> visible = visible_menus(offset);
  const double tab_w = (bar.x1 - bar.x0 - 2 * arrow) / G::kVisibleMenus;
  for (std::size_t i = 0; i < visible.size(); ++i) {
    const double x0 = bar.x0 + 2 * arrow + tab_w * static_cast<double>(i);
    Widget w{WidgetType::MenuTab, "tab:" + std::string(menu_name(visible[i])),
             {x0, bar.y0, x0 + tab_w, bar.y1}};
    w.menu = visible[i];
    w.label = std::string(menu_name(visible[i]));
    out.push_back(std::move(w));
  }
  // System buttons: the first twelve in two columns, top to bottom, left to
  // right within a row; the others in a row at the status line's right end.
  const Rect sys = G::kSystem, act = G::kActions;
  const int sys_rows = (G::kColumnButtons + G::kSystemColumns - 1) / G::kSystemColumns;
  const double sw = (sys.x1 - sys.x0) / G::kSystemColumns, sh = (sys.y1 - sys.y0) / sys_rows;
  const double aw = (act.x1 - act.x0) / G::kActionButtons;
  const Rect spd = G::kSpeed;
  const double pw = (spd.x1 - spd.x0) / (kSystemButtonCount - G::kColumnButtons - G::kActionButtons);
  for (int i = 0; i < kSystemButtonCount; ++i) {
    const int r = i / G::kSystemColumns, c = i % G::kSystemColumns, k = i - G::kColumnButtons;
    const int p = k - G::kActionButtons;
    const Rect rect = i < G::kColumnButtons ? Rect{sys.x0 + c * sw, sys.y1 - (r + 1) * sh, sys.x0 + (c + 1) * sw, sys.y1 - r * sh}
                      : p < 0               ? Rect{act.x0 + k * aw, act.y0, act.x0 + (k + 1) * aw, act.y1}
                                            : Rect{spd.x0 + p * pw, spd.y0, spd.x0 + (p + 1) * pw, spd.y1};
    Widget w{WidgetType::SystemButton, std::string("sys:") + kSystem[i].name, rect};
    w.system = kSystem[i].button;
    w.label = kSystem[i].label;
    out.push_back(std::move(w));
  }
  if (!open) return out;
  // The open menu's buttons, 4 per row from the top; sliders in the bottom rows.
  const Rect work = G::kWork;
  std::vector<OpButton> list = buttons(*open);
  // The Tools menu starts with its define buttons (op == null here).
  const std::size_t defines = *open == Menu::Tools ? 2 : 0;
  if (defines)
    list.insert(list.begin(), {OpButton{nullptr, std::nullopt, "tool:inputs", std::nullopt, "tool inputs"},
                               OpButton{nullptr, std::nullopt, "tool:save", std::nullopt, "save tool"}});
  const bool sliders = shows_sliders(*open);
  const double row_h = (work.y1 - work.y0) / G::kWorkRows;
  const int slider_rows = sliders ? static_cast<int>(slider_specs().size()) : 0;
  const double button_top = work.y1, button_bottom = work.y0 + slider_rows * row_h;
  const int needed = static_cast<int>((list.size() + G::kWorkColumns - 1) / G::kWorkColumns);
  const double bh = needed * row_h <= button_top - button_bottom + 1e-12
                        ? row_h
                        : (button_top - button_bottom) / needed;
  const double bw = (work.x1 - work.x0) / G::kWorkColumns;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const int r = static_cast<int>(i) / G::kWorkColumns, c = static_cast<int>(i) % G::kWorkColumns;
    Widget w{i < defines ? WidgetType::ToolDefine : WidgetType::OpButton, list[i].name,
             {work.x0 + c * bw, button_top - (r + 1) * bh, work.x0 + (c + 1) * bw,
              button_top - r * bh}};
    if (i < defines) w.tool_define = i == 0 ? ToolDefineButton::Inputs : ToolDefineButton::Save;
    w.op = list[i].op;
    w.choice = list[i].choice;
    w.alternative = list[i].alternative;
    w.label = list[i].label;
    out.push_back(std::move(w));
  }
  // The first two sliders keep the bottom rows where recorded sessions press
  // them (their edges computed as they always were, to the bit); later ones sit above them.
  constexpr int kFirstSliders = 2;
  const double first_top = work.y0 + std::min(slider_rows, kFirstSliders) * row_h;
  for (int i = 0; i < slider_rows; ++i) {
    const SliderSpec& s = slider_specs()[i];
    const double y1 = i < kFirstSliders ? first_top - i * row_h : first_top + (i - kFirstSliders + 1) * row_h;
    Widget w{WidgetType::Slider, "slider:" + s.field, {work.x0, y1 - row_h, work.x1, y1}};
    w.slider = &s;
    w.label = s.field;
    out.push_back(std::move(w));
  }
  return out;
}

std::string help_note(const Widget& w) {
  switch (w.type) {
    case WidgetType::MenuLeft:
      return "Scrolls the menu bar: its menus shift one step to the right.";
    case WidgetType::MenuRight:
      return "Scrolls the menu bar: its menus shift one step to the left.";
    case WidgetType::MenuTab:
      return w.label + ": opens the " + w.label +
             " menu - actions in this menu require that objects be selected first.";
    case WidgetType::OpButton:
      return w.label + ": " + w.op->help + " Select: " +
             describe_inputs(*w.op, w.choice, w.alternative) + ".";
    case WidgetType::SystemButton:
      return w.label + ": " + kSystem[static_cast<int>(*w.system)].help;
    case WidgetType::ToolDefine:
      return *w.tool_define == ToolDefineButton::Inputs
                 ? "tool inputs: the selected objects become the inputs of a new tool; then select its "
                   "outputs and press save tool."
                 : "save tool: saves the selected objects, with everything they are made from down to the "
                   "tool's inputs, as a new tool in this menu; it is applied like an operation, to inputs "
                   "selected in the same order.";
    case WidgetType::Slider: {
      const SliderSpec& s = *w.slider;
      if (!s.fills_new_objects)
        return s.field + " (" + number_text(s.value(s.min_step)) + " to " + number_text(s.value(s.max_step)) +
               " in steps of " + number_text(s.value(s.min_step + 1) - s.value(s.min_step)) +
               "): sets the " + s.field + " of the selected Dupin indicatrix (the conics' size) or osculating "
               "paraboloid (the patch's half-size, m) while you drag; new ones start at 1.";
      return s.field + " (" + s.unit + ", " + number_text(s.value(s.min_step)) + " to " +
             number_text(s.value(s.max_step)) + " in steps of " +
             number_text(s.value(s.min_step + 1) - s.value(s.min_step)) +
             "): sets the " + s.field + " of the selected object that has one (helix, helical "
             "sweep, revolution) while you drag, and of the next one you create.";
    }
  }
  return {};
}

}  // namespace c3d::interaction
