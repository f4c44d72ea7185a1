// The null backend (Dear ImGui's imgui_impl_null): the same checks and counts
// as the OSMesa backend, the background and overlays, no 3D drawing. For CI
// paths that need frames of the right size and no GL.
#include <memory>

#include "c3d/sim/render/renderer.h"
#include "font_rasterizer.h"
#include "frame_compositing.h"

namespace c3d::sim::render {

namespace {

class NullRenderer final : public Renderer {
 public:
  explicit NullRenderer(const RendererOptions& options) : font_(options.font_path) {}

  Image render(const Scene& scene, const View& view) override {
    detail::validate_view(view);
    stats_ = detail::count_scene(scene, view);
    Image image = detail::background_image(scene, view.width, view.height);
    detail::draw_overlays(image, scene, view, font_);
    return image;
  }
  const RenderStats& last_stats() const override { return stats_; }
  std::string backend_name() const override { return "null"; }

 private:
  detail::FontRasterizer font_;
  RenderStats stats_;
};

}  // namespace

std::unique_ptr<Renderer> make_null_renderer(const RendererOptions& options) {
  return std::make_unique<NullRenderer>(options);
}

std::unique_ptr<Renderer> make_renderer(Backend backend, const RendererOptions& options) {
  return backend == Backend::Null ? make_null_renderer(options) : make_osmesa_renderer(options);
}

}  // namespace c3d::sim::render
