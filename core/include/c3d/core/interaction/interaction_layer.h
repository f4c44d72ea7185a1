#pragma once
// The interaction layer: tracker samples (and, in desktop mode, key events)
// in, commands and user-interface events out. It is the one place where pen,
// PIP and HMD input becomes construction commands, shared by the simulator
// and the live AR runtime, so that replaying a session's samples reproduces
// its commands exactly. docs/interaction.md describes what a student does;
// this header what the layer does.
//
// Time comes only from the samples (no clock is read), nothing iterates an
// unordered container or depends on addresses, so the same samples give the
// same commands, events and state hashes on every run and in every process.
//
// Per user N (devices pen<N>, pip<N>, hmd<N>; other devices are ignored):
//   * pen, point mode on: a press creates `point` at the tip, or `point_on`
//     {object, near: tip} when the tip is within the pick radius of a selected
//     curve or surface (the nearest; ties: selection order);
//   * pen, point mode off: the object nearest the tip within the pick radius
//     is highlighted (PickIndex order); press and release without moving more
//     than drag_threshold toggles it in the selection (kept in input order);
//     press on a free or glued point and move drags it: `move` commands with
//     the drag token "pen<N>:<k>" (k counts the user's drags from 1), so that
//     one undo takes the drag back; release ends it;
//   * pen at the PIP (within the slab over the panel of pip<N>): hovering a
//     widget shows its help note ("hover") and, for an operation, the preview
//     of its result from the current selection ("preview"); a press acts on
//     the widget (PipLayout): creates the object from the selection (and
//     clears the selection), scrolls or opens menus, toggles modes, undo,
//     redo, delete, layers, sliders. Errors go to the status line ("status")
//     and give no command;
//   * HMD: its pose is the user's viewpoint; "gaze" events at most every
//     gaze_interval seconds of session time.
// Every creating command carries "user": N (and "layer" when the active
// layer is not 0); the object is shown in the user's colour (user_colors.h).
//
// UI events (EventRecord key: data): "highlight" {user, id|null},
// "selection" {user, ids, rows}, "menu" {user, visible, open, offset},
// "hover" {user, widget|null, help}, "preview" {user, widget, op, command,
// defined, kind, ...value fields | reason | error} (widget null: preview
// gone), "status" {user, text, error}, "mode" {user, point_mode},
// "frenet" {user, id, visible}, "drag" {user, id, token, phase},
// "slider" {user, field, value}, "layer" {user, active, hidden},
// "gaze" {user, position, direction, up}, "animation" {user, id, field,
// phase: "start" (mode, speed, from, to, token) | "speed" (speed, seconds, token?) |
// "stop" (reason, token)},
// "check_request" {user, n, left?}, "check" {user, n, graded, done, total, tasks, left?}.
//
// Animation (Animate / Run once): from the press on, every sample with a later
// time than the last issues `set` {id, t | parameter | angle: value, drag:
// "anim<N>:<k>"}, the value a closed form of the sample time (animation.h);
// any other command stops the run first, so a run is one undo step.
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "c3d/core/construction.h"
#include "c3d/core/interaction/desktop_rig.h"
#include "c3d/core/interaction/picking.h"
#include "c3d/core/interaction/pip_layout.h"
#include "c3d/core/interaction/pose.h"
#include "c3d/core/journal/records.h"

namespace c3d::interaction {

struct InteractionOptions {
  double pick_radius = 0.025;     // metres
  double drag_threshold = 0.004;  // metres the tip travels before a press on a point drags it
  double gaze_interval = 0.1;     // seconds of session time between gaze events of a user
  int max_layer = 9;              // layers 0..max_layer
  /// Point mode glues to any curve or surface near the tip, not only to selected ones.
  bool glue_to_unselected = false;
  /// Put the state hash after each command into its CommandRecord.
  bool record_hashes = true;
  /// ... including the moves of drags (one per pen sample). The hash of a
  /// large construction costs milliseconds (docs/benchmarks.md "Interaction");
  /// without it a drag's moves carry no hash and the next other command
  /// verifies the state after the drag.
  bool hash_drag_moves = true;
  /// seq of the first command the layer issues (later ones count up).
  int64_t first_seq = 1;
  /// The session's exercise allows the self-check (Check on the PIP asks; a
  /// front end that can grade answers with answer_check).
  bool self_check = false;
  /// Checks each user may ask (0: no limit).
  int64_t max_checks = 0;
  /// Operations and user tools the session's exercise forbids ("forbid"):
  /// their buttons are not on the PIP (the other buttons move up, so the
  /// header must record the list for a replay of the samples), and a command
  /// of one (point mode's point, Frenet's frame) is refused on the status line.
  std::vector<std::string> forbidden;
};

/// What one input did.
struct LayerOutput {
  std::vector<journal::Sample> samples;          // desktop mode: the samples the keys produced
  std::vector<journal::CommandRecord> commands;  // applied, in order, with t, seq, user, hash
  std::vector<CommandOutcome> outcomes;          // what each of `commands` did, same order
  std::vector<journal::EventRecord> events;      // UI events, in order
  void append(LayerOutput&& other);
};

/// A user's interaction state, for displays and tests.
struct UserView {
  int64_t user = 0;
  bool point_mode = false;
  std::vector<std::string> selection;
  std::vector<std::size_t> row_ends;
  std::optional<std::string> highlight;
  int menu_offset = 0;
  std::optional<Menu> open_menu;
  std::vector<Menu> visible_menus;
  std::string hovered;            // widget name, "" if none
  std::string help;               // help note shown
  std::string status;             // status line
  bool status_error = false;
  std::optional<Pose> pen, pip, viewpoint;
  bool pen_at_pip = false;
  std::optional<std::string> dragging;  // id of the point being dragged
  int64_t active_layer = 0;
  std::vector<int64_t> hidden_layers;
  std::map<std::string, double, std::less<>> slider_values;
  std::string color;              // user_color(user)
  std::optional<std::string> animating;  // id of the object the user's animation runs
  double animation_seconds = 4;   // a run covers its range in this time (Slower, Faster: 0.5 ... 32)
  int64_t checks = 0;             // self-checks asked
};

class InteractionLayer {
 public:
  explicit InteractionLayer(Construction& construction, InteractionOptions options = {});
  ~InteractionLayer();
  InteractionLayer(const InteractionLayer&) = delete;
  InteractionLayer& operator=(const InteractionLayer&) = delete;

  /// Processes one sample. Samples must come in time order (equal times are
  /// fine); throws c3d::Error for an earlier t. Samples with non-finite
  /// numbers, and samples of devices other than pen<N>, pip<N>, hmd<N>, are
  /// skipped.
  LayerOutput feed(const journal::Sample& sample);
  /// Desktop mode: applies a key to user k.user's virtual devices (created at
  /// their home poses by the user's first key, whose output then starts with
  /// their home samples) and feeds the samples it produces, which are
  /// returned in LayerOutput::samples for the recorder.
  LayerOutput feed_key(const KeyEvent& key);

  /// A front end's answer to user's check request (a "check_request" event):
  /// {"n", "graded", "error"?, "tasks": [{"name", "done", "note"}]}. Shows it
  /// on the user's PIP (status line: tasks done; help area: a hint per task
  /// not yet done) and returns the "check" event to journal
  /// {user, n, graded, done, total, tasks, left?} with the "status" and "hover" events.
  LayerOutput answer_check(int64_t user, double t, const nlohmann::ordered_json& answer);

  /// Users seen so far, ascending.
  std::vector<int64_t> users() const;
  /// A user's state (a default view for a user not seen yet).
  UserView view(int64_t user) const;

  /// The object the user's pen would highlight at `tip` (the index is
  /// brought up to date first).
  std::optional<PickHit> pick(int64_t user, const Vec3& tip);
  /// The user's PIP widgets now, with their rectangles in panel coordinates.
  std::vector<Widget> widgets(int64_t user) const;
  /// A point of the user's panel (panel coordinates, z above the writing side) in the world.
  std::optional<Vec3> panel_to_world(int64_t user, const Vec3& panel) const;

  const PipLayout& layout() const;
  const InteractionOptions& options() const;
  Construction& construction();
  /// Commands issued so far.
  int64_t command_count() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace c3d::interaction
