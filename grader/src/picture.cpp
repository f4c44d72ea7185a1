#include "picture.h"

#include <memory>
#include <mutex>

#include "c3d/sim/render/construction_scene.h"
#include "c3d/sim/render/image.h"
#include "c3d/sim/render/renderer.h"

namespace c3d::grader {

bool render_picture(const Construction& c, const std::string& highlight_id, const std::string& png_path, int width,
                    int height, std::string& error) {
  namespace r = c3d::sim::render;
  // One OSMesa context for all pictures of a run: creating one costs more
  // than a picture.
  static std::mutex mutex;
  static std::unique_ptr<r::Renderer> renderer;
  std::lock_guard lock(mutex);
  try {
    if (c.size() == 0) {
      error = "the construction is empty";
      return false;
    }
    if (!renderer) renderer = r::make_renderer(r::Backend::OSMesa);
    r::ConstructionSceneBuilder builder;
    r::DisplayState display;
    if (!highlight_id.empty()) display.highlight.push_back(highlight_id);
    display.options = r::display_options_for(r::construction_bounds(c));
    const r::Scene scene = builder.build(c, display);
    const r::Camera camera = r::frame_construction(c, r::Intrinsics::from_vertical_fov(45, width, height));
    r::write_png(renderer->render(scene, camera), png_path);
    return true;
  } catch (const std::exception& e) {
    error = std::string("the picture could not be rendered: ") + e.what();
    return false;
  }
}

}  // namespace c3d::grader
