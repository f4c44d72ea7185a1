#pragma once
// The Personal Interaction Panel: its geometry and widgets in panel
// coordinates (metres; the panel is the PIP device's xy plane, centred on the
// device origin, x to the right, y up, +z out of the writing side), the
// construction menu bar of the seed (figures 21-22) and one button per
// operation of the registry, in its menu.
//
//   y = +0.12  +-----------------------------------------------+
//              | help note                                     |
//       0.08   +--+--+--------+--------+--------+--------+-----+
//              |< |> | tab 1  | tab 2  | tab 3  | tab 4  |     |
//       0.05   +--+--+--------+--------+--------+--------+ sys |
//              | work area: the open menu's buttons,     | tem |
//              | 4 columns; the Transform menu's sliders | but |
//              | in its two bottom rows                  | tons|
//      -0.09   +-----------------------------------------+-----+
//              | status line           | - | + | Animate|Once|Check|
//      -0.12   +-----------------------+---+---+----------------+
//            x = -0.17              -0.04     0.02       0.11  0.17
//
// The system column keeps the twelve buttons it has always had where they
// were (recorded sessions press them there); the later ones (Animate, Run
// once, Check) sit at the status line's right end, and left of them the
// animation's Slower and Faster (- +), taken from the status line.
//
// Widget names (used in UI events and by tests): "menu_left", "menu_right",
// "tab:<menu>", "op:<operation>" (and "op:<operation>:<choice>" for a choice
// of a named field such as project's "xy", or for an alternative such as
// circle's "center"), "sys:<button>", "slider:<field>", "tool:inputs" and
// "tool:save" (the Tools menu's buttons that define a user tool).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "c3d/core/operation_registry.h"
#include "c3d/core/user_tool.h"
#include "c3d/core/vec.h"

namespace c3d::interaction {

struct Rect {
  double x0, y0, x1, y1;
  /// Half-open: [x0, x1) x [y0, y1).
  bool contains(double x, double y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
  Vec2 center() const { return {(x0 + x1) / 2, (y0 + y1) / 2}; }
};

/// Panel size and the slab above it in which the pen counts as being at the PIP.
struct PanelGeometry {
  static constexpr double kHalfWidth = 0.17, kHalfHeight = 0.12;  // metres
  static constexpr double kBelow = 0.01, kAbove = 0.03;  // slab: -kBelow <= z <= kAbove
  static constexpr Rect kHelp{-0.17, 0.08, 0.17, 0.12};
  static constexpr Rect kMenuBar{-0.17, 0.05, 0.11, 0.08};
  static constexpr Rect kWork{-0.17, -0.09, 0.11, 0.05};
  static constexpr Rect kSystem{0.11, -0.09, 0.17, 0.08};
  static constexpr Rect kStatus{-0.17, -0.12, -0.04, -0.09};
  static constexpr Rect kActions{0.02, -0.12, 0.17, -0.09};  // the system buttons after the column's twelve
  static constexpr Rect kSpeed{-0.04, -0.12, 0.02, -0.09};   // Slower, Faster: the animation's speed
  static constexpr int kColumnButtons = 12;
  static constexpr int kActionButtons = 3;  // Animate, Run once, Check
  static constexpr int kVisibleMenus = 4;
  static constexpr int kWorkColumns = 4, kWorkRows = 5;
  static constexpr int kSystemColumns = 2;
};

enum class WidgetType : uint8_t { MenuLeft, MenuRight, MenuTab, OpButton, SystemButton, Slider, ToolDefine };

/// The Tools menu's buttons that save part of the construction as a user
/// tool: Inputs takes the selection as the new tool's inputs, Save the
/// selection as its outputs and defines the tool (`define_tool`).
enum class ToolDefineButton : uint8_t { Inputs, Save };

/// The system buttons (right column), in layout order.
enum class SystemButton : uint8_t {
  Point,        // toggle point mode
  Frenet,       // toggle the Frenet frame of the selected curve and point
  Undo,
  Redo,
  Delete,       // delete the selected objects
  Deselect,     // clear the selection
  Row,          // end a row of the selection (grids of points)
  NextPart,     // set index + 1 of the selected object (intersection part, common tangent)
  LayerPrev,    // active layer - 1
  LayerNext,    // active layer + 1
  LayerHide,    // hide / show the active layer in this user's view
  LayerAssign,  // move the selected objects to the active layer
  Animate,      // start (back and forth) or stop the animation of the selected glued point or slider field
  AnimateOnce,  // start (once through the range) or stop it
  Check,        // self-check: ask the grader about the construction (exercises that allow it)
  Slower,       // halve the animation speed (of the running animation too)
  Faster,       // double it
};
inline constexpr int kSystemButtonCount = 17;

/// A slider of the Transform menu: it sets the field of its name of a
/// selected object that has one (`set`, live while dragged), and gives the
/// value of that field to new objects. Values are integer steps: value =
/// step * numerator / denominator, step in [min_step, max_step].
struct SliderSpec {
  std::string field;  // "parameter", "angle"
  int64_t min_step, max_step, initial_step;
  double numerator, denominator;
  std::string unit;
  /// Whether new objects take the slider's value (parameter, angle) and the
  /// slider opens with the menu holding such an operation. The scale slider
  /// does not: it only sets the scale of a selected Dupin indicatrix or
  /// osculating paraboloid (new ones keep the language's default), and sits
  /// in the Transform menu with the others.
  bool fills_new_objects = true;
  double value(int64_t step) const { return static_cast<double>(step) * numerator / denominator; }
  /// The step nearest to a value (clamped to the range).
  int64_t step_of(double value) const;
};
/// parameter: -0.100 .. 0.100 m/rad in steps of 0.001 (initial 0.020);
/// angle: 15 .. 1440 degrees in steps of 15 (initial 360);
/// scale: 0.01 .. 2.00 in steps of 0.01 (initial 1, the language's default).
const std::vector<SliderSpec>& slider_specs();

struct Widget {
  WidgetType type;
  std::string name;  // see above
  Rect rect;
  std::optional<Menu> menu;               // MenuTab
  const OperationSpec* op = nullptr;      // OpButton
  std::optional<std::string> choice;      // OpButton with a named choice ("xy")
  std::optional<std::string> alternative; // OpButton for one alternative ("center")
  std::optional<SystemButton> system;     // SystemButton
  const SliderSpec* slider = nullptr;     // Slider
  std::optional<ToolDefineButton> tool_define;  // ToolDefine
  std::string label;                      // text on the widget
};

/// One button of a menu: an operation, possibly with a choice of its named field.
struct OpButton {
  const OperationSpec* op;
  std::optional<std::string> choice;
  std::string name;  // "op:circle", "op:project:xy", "op:circle:center"
  std::optional<std::string> alternative;  // input_mapping.h alternative_buttons()
  std::string label;  // the text on the button: "circle center", "project xy"
};

class PipLayout {
 public:
  explicit PipLayout(const OperationRegistry& registry = OperationRegistry::builtin());

  /// The menu bar's cycle: the seed's 2D, 3D, Construct, Intersect, Transform,
  /// Diffgeo, then every other menu of the registry that has operations
  /// (Measure), in enum order, and last Tools (the user tools). Points (built
  /// in point mode) and Edit (the system buttons) are not on the bar.
  const std::vector<Menu>& bar() const { return bar_; }
  /// The four menus visible at scroll offset k: bar[(k + i) mod n], i = 0..3.
  std::vector<Menu> visible_menus(int offset) const;
  /// Offset after the left (items shift right) or right (items shift left) arrow.
  int scrolled(int offset, bool right_arrow) const;
  /// The buttons of a menu: its operations in registry order, each followed
  /// by one button per choice of a named field (RefOrName with choices) and
  /// one per further alternative that one selection could also fill
  /// (circle:center: centre, point, plane point rather than three points).
  const std::vector<OpButton>& buttons(Menu m) const;
  /// Whether the menu shows the sliders (the menu holds an operation with a
  /// settable field named like a slider: Transform).
  bool shows_sliders(Menu m) const;
  /// The Tools menu's buttons: one per user tool ("op:<name>"), in definition
  /// order, after its two define buttons. The tools must outlive the layout's use.
  void set_tools(const std::vector<const UserTool*>& tools);
  /// Operations and user tools whose buttons the layout leaves out (an
  /// exercise's "forbid": the PIP offers only the others). The menu bar
  /// stays; the remaining buttons of a menu close up in their order.
  void set_forbidden(const std::vector<std::string>& names);
  bool is_forbidden(std::string_view name) const;

  /// Every widget on the panel at this scroll offset with this menu open.
  std::vector<Widget> widgets(int offset, std::optional<Menu> open) const;

  const OperationRegistry& registry() const { return registry_; }

 private:
  const OperationRegistry& registry_;
  std::vector<Menu> bar_;
  std::vector<std::vector<OpButton>> buttons_;  // by Menu
  std::vector<OpButton> tool_buttons_;          // Menu::Tools
  std::vector<std::string> forbidden_;          // sorted
};

/// Help note of a widget (the text shown at the top of the PIP while the pen
/// is over it): for an operation its name, its help and the inputs to select.
std::string help_note(const Widget& w);

}  // namespace c3d::interaction
