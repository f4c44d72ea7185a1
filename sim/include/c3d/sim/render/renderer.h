#pragma once
// The renderer interface and its two backends: OSMesa (OpenGL 4.5 core
// profile on Mesa's llvmpipe, no window, no display, no GPU) and a null
// backend for CI and tests that need no pixels. A renderer draws a Scene
// (scene.h) as seen by one or more cameras (a View: mono, stereo side by
// side) into an RGB image, top row first.
//
// Determinism: the same scene, view and options give byte-identical images on
// every run and in every process (llvmpipe rasterizes deterministically; the
// backend reads no clock and uses a fixed multisampling pattern).
//
// Typical use (the grader's picture of a construction, the AR overlay):
//   auto r = c3d::sim::render::make_renderer(Backend::OSMesa);
//   ConstructionSceneBuilder builder;                        // construction_scene.h; keep it (mesh cache)
//   DisplayState display;
//   display.options = display_options_for(construction_bounds(construction));  // sizes for the scene
//   display.highlight = {"k"};                                // white wireframe overlay on k
//   Scene scene = builder.build(construction, display);
//   Camera cam = frame_construction(construction, Intrinsics::from_vertical_fov(45, 800, 600));
//   write_png(r->render(scene, View::single(cam)), "k.png");
// AR: cam = Camera{intrinsics (fx, fy, cx, cy, w, h), rotation, translation (world -> camera)};
// scene.background = camera frame (opencv_image.h converts cv::Mat); scene.quads = AprilTag
// boards (TexturedQuad, nearest filtering); display.options.grid = false for an overlay.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "c3d/core/errors.h"
#include "c3d/sim/render/camera.h"
#include "c3d/sim/render/image.h"
#include "c3d/sim/render/scene.h"

namespace c3d::sim::render {

/// A camera drawn into a rectangle of the output image; the camera's
/// intrinsics give the rectangle's size, (x, y) its top-left pixel.
struct Viewport {
  int x = 0, y = 0;
  Camera camera;
};

/// The output image and the viewports drawn into it.
struct View {
  int width = 0, height = 0;
  std::vector<Viewport> viewports;
  /// One camera filling the image.
  static View single(const Camera& camera);
  /// Left and right cameras side by side (each with its own intrinsics of
  /// equal size; the image is twice as wide).
  static View side_by_side(const Camera& left, const Camera& right);
};

struct RendererOptions {
  /// Multisample antialiasing samples (1 = off; 4 default). llvmpipe's
  /// sample pattern is fixed, so antialiased frames are deterministic too.
  int msaa_samples = 4;
  /// Font for labels and overlays (FreeType).
  std::string font_path = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
};

/// Counts of the last render (tests, benchmarks).
struct RenderStats {
  std::size_t meshes = 0, triangles = 0, lines = 0, quads = 0, labels = 0;
  std::size_t mesh_uploads = 0;  // meshes sent to the GPU this frame (not cached)
};

/// A backend failed (no OSMesa context, framebuffer incomplete, bad view).
class RenderError : public Error {
 public:
  using Error::Error;
};

class Renderer {
 public:
  virtual ~Renderer() = default;
  /// Draws the scene into a view.width x view.height RGB image. Throws
  /// RenderError for an empty view or a viewport outside the image.
  virtual Image render(const Scene& scene, const View& view) = 0;
  Image render(const Scene& scene, const Camera& camera) { return render(scene, View::single(camera)); }
  virtual const RenderStats& last_stats() const = 0;
  /// "osmesa" or "null".
  virtual std::string backend_name() const = 0;
};

enum class Backend : uint8_t { OSMesa, Null };

/// Throws RenderError if the backend cannot be created (OSMesa: no 4.5 core
/// context, the font missing).
std::unique_ptr<Renderer> make_renderer(Backend backend, const RendererOptions& options = {});
/// The OSMesa backend (OpenGL 4.5 core, offscreen).
std::unique_ptr<Renderer> make_osmesa_renderer(const RendererOptions& options = {});
/// The null backend: checks the view like the OSMesa backend, counts what it
/// would draw, and returns the image cleared to the scene's clear colour (or
/// its background) without drawing anything.
std::unique_ptr<Renderer> make_null_renderer(const RendererOptions& options = {});

}  // namespace c3d::sim::render
