#include "c3d/sim/render/session_render.h"

#include <regex>

#include "c3d/core/construction.h"
#include "c3d/core/interaction/sample_replay.h"
#include "c3d/sim/render/view_presets.h"

namespace c3d::sim::render {

std::optional<SessionView> parse_session_view(const std::string& text) {
  std::smatch m;
  static const std::regex re("^(hmd|stereo|pip)([0-9]{0,3})$");
  if (text == "observer") return SessionView{SessionView::Type::Observer};
  if (std::regex_match(text, m, re)) {
    const int64_t user = m[2].length() ? std::stoll(m[2]) : 0;
    const auto type = m[1] == "hmd"   ? SessionView::Type::Hmd
                      : m[1] == "pip" ? SessionView::Type::Pip
                                      : SessionView::Type::Stereo;
    return SessionView{type, user};
  }
  return std::nullopt;
}

namespace {

/// The bounds of the session's last construction: from its commands, or from
/// its samples through the interaction layer when it has no commands.
BBox final_bounds_of(const journal::JournalReader& reader, const interaction::InteractionOptions& recorded) {
  Construction c;
  const SessionOverview first_look = overview_of(reader);
  if (first_look.commands == 0 && first_look.samples > 0) {
    interaction::SampleReplayOptions derive;
    derive.interaction = recorded;
    derive.interaction.record_hashes = false;
    interaction::replay_samples(reader, c, derive);
  } else {
    journal::replay(reader, c);
  }
  return construction_bounds(c);
}

PlayerOptions player_options(const SessionRenderOptions& o, const interaction::InteractionOptions& recorded) {
  PlayerOptions po;
  po.ui = o.ui;
  po.verify = o.verify;
  po.interaction = recorded;
  return po;
}

}  // namespace

struct SessionRenderer::State {
  State(const journal::JournalReader& reader, const SessionRenderOptions& o,
        const interaction::InteractionOptions& recorded)
      : options(o),
        bounds(final_bounds_of(reader, recorded)),
        player(reader, player_options(o, recorded)),
        renderer(make_renderer(o.backend, o.renderer)) {
    display = display_options_for(bounds);
    display.curvature_comb = o.curvature_comb;
    display.surface_coloring = o.surface_coloring;
    display.grid = o.grid;
    display.labels = o.labels;
    display.pens = display.pips = display.hmds = o.devices;
    display.surface_opacity = o.surface_opacity;
  }

  SessionRenderOptions options;
  BBox bounds;
  DisplayOptions display;
  SessionPlayer player;
  std::unique_ptr<Renderer> renderer;
  ConstructionSceneBuilder builder;
  bool showed_observer = false;
};

SessionRenderer::SessionRenderer(const journal::JournalReader& reader, const SessionRenderOptions& options)
    : s_(std::make_unique<State>(reader, options, interaction::recorded_interaction_options(reader.header()))) {}

SessionRenderer::~SessionRenderer() = default;

const SessionOverview& SessionRenderer::overview() const { return s_->player.overview(); }
bool SessionRenderer::showed_observer_instead() const { return s_->showed_observer; }
UiSource SessionRenderer::ui_source() const { return s_->player.ui_source(); }
const std::vector<std::string>& SessionRenderer::warnings() const { return s_->player.warnings(); }

Image SessionRenderer::render(double t) {
  const SessionRenderOptions& o = s_->options;
  using Type = SessionView::Type;
  const journal::ReplayResult& r = s_->player.advance_to(t);
  if (r.divergence) throw ReplayDiverged(*r.divergence);
  const bool hmd_view = o.view.type == Type::Hmd || o.view.type == Type::Stereo;
  const auto hmd = hmd_view ? s_->player.hmd_pose(o.view.user) : std::nullopt;
  std::optional<interaction::Pose> pip;
  if (o.view.type == Type::Pip)
    for (const auto& u : s_->player.user_views())
      if (u.user == o.view.user) pip = u.pip;
  const std::optional<int64_t> viewer = hmd || pip ? std::optional<int64_t>(o.view.user) : std::nullopt;
  Scene scene = s_->builder.build(s_->player.construction(), s_->player.display_state(viewer, s_->display));
  const Intrinsics full = Intrinsics::from_vertical_fov(o.fov_degrees, o.width, o.height);
  View v;
  if (pip) {
    v = View::single(pip_camera(*pip, full));
  } else if (hmd && o.view.type == Type::Stereo) {
    v = hmd_stereo_view(*hmd, Intrinsics::from_vertical_fov(o.fov_degrees, o.width / 2, o.height), o.eye_distance);
  } else if (hmd) {
    v = View::single(hmd_camera(*hmd, full));
  } else {
    if (o.view.type != Type::Observer) s_->showed_observer = true;
    v = View::single(observer_camera(s_->bounds, full, t, o.orbit_degrees_per_second));
  }
  if (o.hud) add_status_overlay(scene, s_->player.user_views(), t, v.width, v.height);
  return s_->renderer->render(scene, v);
}

}  // namespace c3d::sim::render
