#pragma once
// What a renderer draws: a list of primitives in world coordinates (metres,
// construction.md's frame) plus 2D overlays in image pixels. Renderer backends
// (renderer.h) know nothing of constructions; construction_scene.h turns a
// construction and its interaction state into a Scene.
//
// Geometry is shared and immutable (shared_ptr<const ...>): building a scene
// copies pointers, and a backend may keep GPU copies of meshes keyed by the
// mesh object (it holds a weak_ptr, so a new mesh is never mistaken for a
// freed one). Draw order within a pass is the order of the lists; transparent
// items are sorted back to front (ties: list order), so a scene draws the same
// on every run.
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "c3d/core/vec.h"
#include "c3d/sim/render/image.h"

namespace c3d::sim::render {

/// Linear 0..1 components; a is opacity.
struct Color {
  float r = 0, g = 0, b = 0, a = 1;
  /// "#rrggbb" (or "#rrggbbaa"); throws c3d::Error for anything else.
  static Color from_hex(std::string_view hex, float alpha = 1.0f);
  Color with_alpha(float alpha) const { return {r, g, b, alpha}; }
  bool operator==(const Color&) const = default;
};

/// Triangles for the GPU (single precision, world coordinates).
struct RenderMesh {
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Vector3f> normals;          // per vertex, unit (empty: flat, unlit)
  std::vector<std::array<uint32_t, 3>> triangles;
  std::vector<Color> colors;                     // per vertex (false colour); empty: the item's colour
  std::vector<float> arc_length;                 // per vertex, metres along a tube (dashes); may be empty
  std::size_t triangle_count() const { return triangles.size(); }
};
using RenderMeshPtr = std::shared_ptr<const RenderMesh>;

enum class Pass : uint8_t {
  Opaque,       // depth tested and written
  Transparent,  // after the opaque pass, blended, sorted back to front, depth not written
  Overlay,      // last: highlight and selection wireframes, depth tested with an offset
  XRay,         // after the transparent pass, before the overlay: blended, not depth tested,
                // so what it draws shows through what hides it
};

enum class MeshStyle : uint8_t {
  Filled,     // shaded triangles
  Wireframe,  // triangle edges as lines of line_width pixels
  Dashed,     // filled, with gaps every dash_length metres of arc_length (previews)
};

struct MeshItem {
  RenderMeshPtr mesh;
  Color color;
  Pass pass = Pass::Opaque;
  MeshStyle style = MeshStyle::Filled;
  bool lit = true;            // false: flat colour (arrows' heads may still be lit)
  float line_width = 1.0f;    // pixels, Wireframe
  float dash_length = 0.01f;  // metres, Dashed: dash and gap each this long
};

/// Line segments (pairs of points) of a width in pixels: grid, axes,
/// curvature combs, outlines. Not lit.
struct LineItem {
  std::shared_ptr<const std::vector<Eigen::Vector3f>> segments;  // 2 points per segment
  Color color;
  float width = 1.0f;  // pixels
  Pass pass = Pass::Opaque;
  bool dashed = false;        // dashes and gaps each dash_length metres long
  float dash_length = 0.01f;  // metres
};

/// A textured planar quad (the PIP panel, AprilTag boards in a synthetic
/// camera video). corners: the world points of the texture's top-left,
/// top-right, bottom-right and bottom-left pixels' outer corners, i.e. texture
/// coordinates (0,0), (1,0), (1,1), (0,1) with v down the image rows.
struct TexturedQuad {
  std::array<Vec3, 4> corners;
  std::shared_ptr<const Image> texture;  // 1, 3 or 4 channels
  bool nearest = true;                   // nearest filtering (tags); false: linear
  float opacity = 1.0f;                  // times the texture's own alpha
  Pass pass = Pass::Opaque;              // Transparent when blending is wanted
  bool two_sided = true;                 // false: culled when seen from behind (x × y side is the front)
};

/// Text anchored at a world point (labels), drawn over the frame, left
/// aligned with its baseline start offset from the projected point.
struct Label {
  Vec3 anchor;
  std::string text;  // UTF-8
  Color color{1, 1, 1, 1};
  float pixel_size = 16;
  Eigen::Vector2f offset{6, -6};  // pixels, right and up of the anchor
  bool outline = true;            // dark outline so text reads on any background
};

/// Image-space overlays, drawn last in list order (status line, HUD).
struct OverlayRect {
  float x0, y0, x1, y1;  // pixels, top-left origin
  Color color;
};
struct OverlayText {
  float x, y;  // pixels: left end of the baseline
  std::string text;
  Color color{1, 1, 1, 1};
  float pixel_size = 16;
  bool outline = false;
};

struct Scene {
  Color clear_color{0.08f, 0.09f, 0.11f, 1.0f};
  /// Drawn over the whole image before anything else (the camera frame for
  /// AR compositing), scaled to the image if its size differs. Depth is
  /// cleared after it, so the world draws over it.
  std::shared_ptr<const Image> background;
  /// Light direction in camera coordinates (a headlight, slightly above and
  /// left); lighting is Blinn-Phong with ambient, two-sided.
  Eigen::Vector3f light_direction{0.35f, 0.55f, 1.0f};
  std::vector<MeshItem> meshes;
  std::vector<LineItem> lines;
  std::vector<TexturedQuad> quads;
  std::vector<Label> labels;
  std::vector<OverlayRect> overlay_rects;
  std::vector<OverlayText> overlay_texts;

  /// Total triangles of the mesh items (benchmarks, stats).
  std::size_t triangle_count() const;
};

}  // namespace c3d::sim::render
