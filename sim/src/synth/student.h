#pragma once
// Internal: a student performing a script's commands with pen and PIP through
// the Performer's primitives: making points in point mode, selecting inputs by
// pointing, scrolling and opening menus, setting sliders, pressing buttons,
// dragging points. A reference construction evaluates the script alongside,
// so that every performed command can be checked against what the script
// asked for.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "c3d/core/construction.h"
#include "c3d/sim/synth/synthesize.h"
#include "synth/performer.h"

namespace c3d::sim::synth::detail {

class Student {
 public:
  Student(Performer& performer, const SynthOptions& options);

  /// Performs one command (not a move: see drag()) as `user`.
  void perform(const ScriptCommand& command, int64_t user);
  /// Performs consecutive moves of one point (one drag: the same "drag"
  /// token, or a single move) as `user`.
  void drag(const std::vector<ScriptCommand>& moves, int64_t user);

  const std::map<std::string, std::string>& ids() const { return ids_; }
  Construction& reference() { return reference_; }
  /// Whether the session still reproduces the script exactly.
  bool exact() const { return exact_; }
  /// Where and why the session differs from the script (approximations).
  const std::vector<std::string>& notes() const { return notes_; }
  /// Compares the whole session construction with the reference (exact mode).
  void check_all(std::size_t line) const;

 private:
  interaction::InteractionLayer& layer() { return p_.layer(); }
  Construction& session() { return p_.layer().construction(); }
  std::string session_id(std::size_t line, const std::string& script_id) const;
  void approximate(std::size_t line, const std::string& why);
  [[noreturn]] void fail(std::size_t line, const std::string& why) const;

  // What the student does on the PIP and in the scene.
  void set_point_mode(int64_t user, bool on);
  void deselect(int64_t user);
  void select(std::size_t line, int64_t user, const std::vector<std::string>& ids,
              const std::vector<std::size_t>& rows = {});
  void click_object(std::size_t line, int64_t user, const std::string& id);
  void show_button(int64_t user, const std::string& widget);
  void press(int64_t user, const std::string& widget);
  void set_slider(std::size_t line, int64_t user, const std::string& field, double value);
  void set_active_layer(int64_t user, int64_t layer);

  void create(const ScriptCommand& sc, int64_t user);
  /// define_tool by inputs and outputs: select the inputs, Tools > tool
  /// inputs, select the outputs, Tools > save tool (student_tools.cpp).
  void define_tool(const ScriptCommand& sc, int64_t user);
  /// An application of the script's tool: its inputs selected in order, the
  /// tool's button pressed (student_tools.cpp).
  void apply_tool(const ScriptCommand& sc, int64_t user, const UserTool& script_tool);
  /// The command without the optional fields pen and PIP cannot set whose
  /// value is what leaving them out gives (the same object, to the bit).
  nlohmann::ordered_json without_fields_the_pip_implies(const OperationSpec& op,
                                                        const nlohmann::ordered_json& cmd) const;
  void create_point(const ScriptCommand& sc, int64_t user);
  /// Desktop mode: the grid point to click for a point near `at` (glued to
  /// `object` if not empty).
  Vec3 desktop_point_place(std::size_t line, int64_t user, const Vec3& at,
                           const std::string& object);
  void set(const ScriptCommand& sc, int64_t user);
  /// A `set` with a drag token: an animation run once to the end of its range
  /// (Run once; student_animation.cpp).
  void animate(const ScriptCommand& sc, int64_t user);
  /// Presses Next until an intersection's part is the script's (inexact mode).
  void follow_reference_part(std::size_t line, int64_t user, const std::string& sid,
                             const std::string& script_id);
  void erase(const ScriptCommand& sc, int64_t user);
  void history(const ScriptCommand& sc, int64_t user, bool undo);

  /// After a command: the session holds what the reference holds.
  void check(std::size_t line, const std::string& script_id);
  /// The commands the layer issued since `before` (a count of command records).
  std::size_t issued_since(std::size_t before) const;

  Performer& p_;
  SynthOptions opt_;
  Construction reference_;
  std::map<std::string, std::string> ids_;  // script id -> session id
  std::map<std::string, std::string> tool_names_;  // script tool -> session tool (the PIP names them tool1, ...)
  bool exact_;
  std::vector<std::string> notes_;
};

}  // namespace c3d::sim::synth::detail
