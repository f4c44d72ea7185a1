#pragma once
// Internal: the interaction layer's state and its handlers, shared by
// interaction_layer.cpp (routing, commands, events), pen_input.cpp (the pen
// in the scene) and pip_input.cpp (the pen at the PIP).
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "c3d/core/interaction/animation.h"
#include "c3d/core/interaction/input_mapping.h"
#include "c3d/core/interaction/interaction_layer.h"
#include "c3d/core/number_text.h"

namespace c3d::interaction::detail {

using nlohmann::ordered_json;

struct UserState {
  int64_t user = 0;
  std::optional<Pose> pen, pip, hmd;
  int64_t buttons = 0;
  bool point_mode = false;
  std::vector<std::string> selection;
  std::vector<std::size_t> row_ends;
  std::optional<std::string> highlight;

  enum class Press { None, Scene, Pip, Slider, Consumed };
  Press press = Press::None;
  Vec3 press_tip = Vec3::Zero();
  std::optional<std::string> press_target;
  bool press_movable = false;
  Vec3 press_point = Vec3::Zero();
  bool dragging = false;
  std::string drag_token;
  int64_t drags = 0;
  std::optional<Vec3> last_to;
  const SliderSpec* slider = nullptr;

  int menu_offset = 0;
  std::optional<Menu> open_menu;
  std::vector<Widget> widgets;
  bool widgets_valid = false;
  bool at_pip = false;
  std::string hovered;
  std::string help;
  std::string preview_key;
  bool preview_shown = false;

  std::map<std::string, double, std::less<>> slider_values;
  std::map<std::string, int64_t, std::less<>> slider_steps;
  int64_t active_layer = 0;
  std::vector<int64_t> hidden_layers;  // ascending
  double last_gaze = -std::numeric_limits<double>::infinity();
  std::string status;
  bool status_error = false;
  std::optional<DesktopRig> rig;
  std::vector<std::string> tool_inputs;  // taken by the Tools menu's "tool inputs"

  /// A running animation: `set` {id, field: run.value_at(t), drag: token} at each new sample time.
  struct Animation {
    std::string id, field;
    bool integer = false;  // an Integer field: the value is rounded
    AnimationRun run;
    std::string token;     // "anim<user>:<k>"
    double last_t = 0;     // time of the last set
  };
  std::optional<Animation> animation;
  int64_t animations = 0;   // runs started (numbers the tokens)
  int speed_exponent = 0;   // Slower/Faster: a run covers its range in 4 / 2^k s, k in [-3, 3]
  std::string last_slider;  // field of the slider pressed last ("" none)
  int64_t checks = 0;       // self-checks asked
};

/// Seconds a run takes over its whole range at speed exponent k: 4 / 2^k (exact, a power of two).
double run_seconds(int speed_exponent);
inline constexpr int kMinSpeedExponent = -3, kMaxSpeedExponent = 3;

ordered_json vec_json(const Vec3& v);

}  // namespace c3d::interaction::detail

namespace c3d::interaction {

struct InteractionLayer::Impl {
  using UserState = detail::UserState;
  using ordered_json = detail::ordered_json;

  Construction& c;
  InteractionOptions opt;
  PipLayout layout;
  PickIndex index;
  std::map<int64_t, UserState> users;  // ordered: deterministic iteration
  double last_t = -std::numeric_limits<double>::infinity();
  int64_t issued = 0;
  std::size_t tools_shown = 0;  // user tools the layout's Tools menu lists

  Impl(Construction& construction, InteractionOptions o);

  UserState& user(int64_t id);

  // --- output (interaction_layer.cpp)
  void emit(LayerOutput& out, double t, const char* key, ordered_json data) const;
  void set_status(LayerOutput& out, double t, UserState& u, std::string text, bool error) const;
  /// Applies a command for user u; on rejection puts the kernel's message on
  /// u's status line and returns nullopt.
  std::optional<CommandOutcome> apply(LayerOutput& out, double t, UserState& u, ordered_json cmd);
  /// "user" and "layer" of a creating command.
  void add_attributes(const UserState& u, ordered_json& cmd) const;
  /// After a command: every user's selection, highlight and drag drop objects
  /// that are gone.
  void prune(LayerOutput& out, double t);
  void emit_selection(LayerOutput& out, double t, UserState& u);
  void set_highlight(LayerOutput& out, double t, UserState& u, std::optional<std::string> id);
  void clear_selection(LayerOutput& out, double t, UserState& u);
  std::vector<SelectedObject> selected_objects(const UserState& u) const;
  /// The sliders take the values of the first selected object that has their field.
  void sliders_from_selection(LayerOutput& out, double t, UserState& u);
  PickFilter filter(const UserState& u) const;
  /// What a point-mode click glues to: curves and surfaces (only the selected
  /// ones unless glue_to_unselected).
  PickFilter glue_filter(const UserState& u) const;
  std::string describe_created(const CommandOutcome& o) const;

  // --- the pen in the scene (pen_input.cpp)
  void on_pen(LayerOutput& out, double t, UserState& u, const Pose& pose, int64_t buttons);
  void scene_hover(LayerOutput& out, double t, UserState& u, const Vec3& tip);
  void scene_press(LayerOutput& out, double t, UserState& u, const Vec3& tip);
  void scene_hold(LayerOutput& out, double t, UserState& u, const Vec3& tip);
  void scene_release(LayerOutput& out, double t, UserState& u);
  void create_point(LayerOutput& out, double t, UserState& u, const Vec3& tip);
  void toggle_selection(LayerOutput& out, double t, UserState& u, const std::string& id);

  // --- the pen at the PIP (pip_input.cpp)
  /// The tip in panel coordinates if it is in the slab over u's panel.
  std::optional<Vec3> at_panel(const UserState& u, const Vec3& tip) const;
  const std::vector<Widget>& widgets_of(UserState& u) const;
  /// The Tools menu follows the construction's tools (a command may define one).
  void sync_tools();
  void press_tool_define(LayerOutput& out, double t, UserState& u, ToolDefineButton b);
  const Widget* widget_at(UserState& u, const Vec3& panel) const;
  void pip_hover(LayerOutput& out, double t, UserState& u, const Vec3& panel);
  void leave_pip(LayerOutput& out, double t, UserState& u);
  void pip_press(LayerOutput& out, double t, UserState& u, const Vec3& panel);
  void press_op(LayerOutput& out, double t, UserState& u, const Widget& w);
  void press_system(LayerOutput& out, double t, UserState& u, SystemButton b);
  void press_frenet(LayerOutput& out, double t, UserState& u);
  void slider_to(LayerOutput& out, double t, UserState& u, const Vec3& panel);
  void update_preview(LayerOutput& out, double t, UserState& u, const Widget* w);
  void clear_preview(LayerOutput& out, double t, UserState& u);
  void emit_menu(LayerOutput& out, double t, UserState& u);
  // --- animation and self-check (animation_input.cpp, check_input.cpp)
  void press_animate(LayerOutput& out, double t, UserState& u, AnimationMode mode);
  /// Issues every running animation's set for time t (once per new sample time).
  void animate(LayerOutput& out, double t);
  void stop_animation(LayerOutput& out, double t, UserState& u, const std::string& reason);
  /// Slower (-1) / Faster (+1): the user's animation speed, the running run's too.
  void press_speed(LayerOutput& out, double t, UserState& u, int step);
  /// Before a command: animations other than the one issuing it stop, so a run stays one undo step.
  void stop_animations_for(LayerOutput& out, double t, const ordered_json& cmd);
  void press_check(LayerOutput& out, double t, UserState& u);
  MappingInput mapping_input(const UserState& u, const std::optional<std::string>& choice,
                             const std::optional<std::string>& alternative = {}) const;
};

}  // namespace c3d::interaction
