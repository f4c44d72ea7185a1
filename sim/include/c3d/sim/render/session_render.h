#pragma once
// Rendering a recorded session frame by frame as one of its users' HMDs saw
// it (mono, or both eyes side by side), as a user's PIP showed it, or as an
// observer would have: the frame loop of `c3d-sim replay`, for every caller
// (the grader's report videos as well).
//
// The session is read once ahead: its final construction (from the commands,
// or from the samples through the interaction layer when there are no
// commands) frames the observer and sizes points and tubes, the same for
// every frame. Then a SessionPlayer (session_player.h) follows the session's
// time. Same session, options and times: the same image bytes.
//
//   SessionRenderer r(*reader, options);
//   for (double t : schedule.times()) video.write(r.render(t));
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "c3d/core/errors.h"
#include "c3d/core/journal/journal_store.h"
#include "c3d/core/journal/replay.h"
#include "c3d/sim/render/construction_scene.h"
#include "c3d/sim/render/image.h"
#include "c3d/sim/render/renderer.h"
#include "c3d/sim/render/session_player.h"

namespace c3d::sim::render {

/// Whose view a session is rendered from.
struct SessionView {
  enum class Type : uint8_t { Hmd, Stereo, Pip, Observer };
  Type type = Type::Observer;
  int64_t user = 0;  // the user of an HMD, stereo or PIP view
};
/// "hmdN", "stereoN", "pipN" (N: up to three digits, none meaning 0) or
/// "observer"; nullopt for anything else.
std::optional<SessionView> parse_session_view(const std::string& text);

struct SessionRenderOptions {
  SessionView view;
  int width = 1280, height = 720;         // pixels of a frame (stereo: both eyes)
  double fov_degrees = 60;                 // vertical field of view
  double eye_distance = 0.064;             // metres between the stereo eyes
  double orbit_degrees_per_second = 0;     // the observer's turn about the scene (0: fixed)
  bool hud = true;                         // time stamp and status lines over the picture
  Backend backend = Backend::OSMesa;
  RendererOptions renderer;
  UiSource ui = UiSource::Auto;            // session_player.h
  bool verify = false;                     // compare every recorded state hash
  // What is drawn, over display_options_for(the final construction's bounds).
  bool curvature_comb = false;
  SurfaceColoring surface_coloring = SurfaceColoring::Plain;
  bool grid = true, labels = true, devices = true;
  float surface_opacity = 1;
};

/// SessionRenderer::render's error when a verified replay diverges; what()
/// is the divergence's description (it names the first record that differs).
class ReplayDiverged : public Error {
 public:
  explicit ReplayDiverged(journal::Divergence d) : Error(d.describe()), divergence_(std::move(d)) {}
  const journal::Divergence& divergence() const { return divergence_; }

 private:
  journal::Divergence divergence_;
};

class SessionRenderer {
 public:
  /// The reader must outlive the renderer. Throws c3d::Error if the session
  /// cannot be read or replayed, RenderError if the backend cannot be made
  /// or the size is not one it draws.
  SessionRenderer(const journal::JournalReader& reader, const SessionRenderOptions& options);
  ~SessionRenderer();
  SessionRenderer(const SessionRenderer&) = delete;
  SessionRenderer& operator=(const SessionRenderer&) = delete;

  const SessionOverview& overview() const;
  /// The frame at session time t (seconds; never earlier than the previous
  /// frame's). An HMD or PIP view whose device has no sample yet shows the
  /// observer's view. Throws ReplayDiverged (verify), c3d::Error.
  Image render(double t);
  /// True once a frame of an HMD or PIP view showed the observer instead.
  bool showed_observer_instead() const;
  /// Where highlight, selection and PIP came from (Layer or Events).
  UiSource ui_source() const;
  /// Problems that did not stop the replay (session_player.h), in order.
  const std::vector<std::string>& warnings() const;

 private:
  struct State;
  std::unique_ptr<State> s_;
};

}  // namespace c3d::sim::render
