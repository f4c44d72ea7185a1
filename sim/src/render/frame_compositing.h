#pragma once
// Internal: the parts of a frame both backends share, done on the CPU:
// checking a view, the background, and the 2D pass (labels at their
// projected anchors, overlay rectangles and texts).
#include "c3d/sim/render/renderer.h"
#include "font_rasterizer.h"

namespace c3d::sim::render::detail {

/// Throws RenderError for an empty view, a viewport of no size or one
/// reaching outside the image.
void validate_view(const View& view);

/// The image cleared to the scene's clear colour, with its background (if
/// any) scaled to the image size.
Image background_image(const Scene& scene, int width, int height);

/// The background scaled to width x height as RGB (nearest-free: linear).
Image scaled_rgb(const Image& source, int width, int height);

/// Labels (projected with each viewport's camera and clipped to it), then
/// the overlay rectangles and texts.
void draw_overlays(Image& image, const Scene& scene, const View& view, FontRasterizer& font);

/// Counts of what a scene holds (both backends' stats).
RenderStats count_scene(const Scene& scene, const View& view);

}  // namespace c3d::sim::render::detail
