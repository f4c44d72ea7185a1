#pragma once
// Internal: the PIP's face as a texture (drawn on a quad at the PIP's pose):
// help note, menu bar with the visible tabs, the open menu's buttons (and the
// Transform sliders), the system buttons with point mode lit, the status
// line; the widget under the pen is outlined.
#include <memory>
#include <string>

#include "c3d/core/interaction/interaction_layer.h"
#include "c3d/sim/render/image.h"
#include "font_rasterizer.h"

namespace c3d::sim::render::detail {

/// Pixels per metre of the panel texture (1020 x 720 for 34 x 24 cm).
inline constexpr double kPanelPixelsPerMetre = 3000.0;

/// A key that changes whenever the panel's look does (the texture cache).
std::string panel_key(const interaction::UserView& view);

/// The panel of a user (RGBA: slightly transparent background).
Image render_pip_panel(const interaction::UserView& view, const interaction::PipLayout& layout,
                       FontRasterizer& font);

}  // namespace c3d::sim::render::detail
