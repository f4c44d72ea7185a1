#include "picture.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>

#include "c3d/sim/render/construction_scene.h"
#include "c3d/sim/render/image.h"
#include "c3d/sim/render/renderer.h"

namespace c3d::grader {

namespace r = c3d::sim::render;

PictureFocus picture_focus(const Construction& c, const std::string& id) {
  PictureFocus f;
  const auto o = c.find(id);
  if (!o) return f;
  std::map<int, std::string> id_of_slot;
  for (const ObjectView& v : c.objects()) id_of_slot[v.slot] = v.definition.id;
  std::vector<std::string> inputs;
  for (int slot : o->definition.inputs)
    if (auto it = id_of_slot.find(slot); it != id_of_slot.end()) inputs.push_back(it->second);
  f.framed = inputs;
  f.framed.push_back(id);
  // A number has nothing to draw: what it measures is shown instead.
  f.highlighted = o->evaluation.kind == Kind::Scalar ? inputs : std::vector<std::string>{id};
  return f;
}

bool render_picture(const Construction& c, const std::string& object_id, const PictureStyle& style,
                    const std::string& png_path, std::string& error) {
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
    const PictureFocus focus = picture_focus(c, object_id);
    const BBox whole = r::construction_bounds(c);
    BBox box = focus.framed.empty() ? BBox() : r::construction_bounds(c, focus.framed);
    if (box.is_empty()) box = whole;
    // A point without inputs framed alone would fill the picture with
    // nothing around it: the view spans at least a quarter of the whole.
    const double least = 0.25 * whole.diagonal();
    if (!whole.is_empty() && box.diagonal() < least) {
      const Vec3 center = 0.5 * (box.min + box.max);
      box.add(center + Vec3::Constant(least / (2 * std::sqrt(3.0))));
      box.add(center - Vec3::Constant(least / (2 * std::sqrt(3.0))));
    }
    r::ConstructionSceneBuilder builder;
    r::DisplayState display;
    display.highlight = focus.highlighted;
    display.options = r::display_options_for(box);
    // Surfaces and solids translucent, the graded object in a colour of its
    // own and drawn through whatever still hides it.
    display.options.surface_opacity = style.surface_opacity;
    display.options.highlight_color = r::Color::from_hex(style.highlight_color);
    display.options.highlight_xray = true;
    r::Scene scene = builder.build(c, display);
    // The highlight two and a half times as thick as in a view: a frame's
    // short axes, seen from afar, then still show.
    const r::Color highlight = *display.options.highlight_color;
    auto is_highlight = [&](const r::Color& col) {
      return col.r == highlight.r && col.g == highlight.g && col.b == highlight.b;
    };
    for (auto& m : scene.meshes)
      if ((m.pass == r::Pass::Overlay || m.pass == r::Pass::XRay) && is_highlight(m.color)) m.line_width *= 2.5f;
    for (auto& l : scene.lines)
      if ((l.pass == r::Pass::Overlay || l.pass == r::Pass::XRay) && is_highlight(l.color)) l.width *= 2.5f;
    // Hundreds of labels (a surface placed through a grid of points) hide
    // everything: then only the framed objects are named.
    if (scene.labels.size() > 30)
      std::erase_if(scene.labels, [&](const r::Label& label) {
        return std::find(focus.framed.begin(), focus.framed.end(), label.text) == focus.framed.end();
      });
    const r::Camera camera = r::frame_bounds(box, r::Intrinsics::from_vertical_fov(45, style.width, style.height));
    r::write_png(renderer->render(scene, camera), png_path);
    return true;
  } catch (const std::exception& e) {
    error = std::string("the picture could not be rendered: ") + e.what();
    return false;
  }
}

}  // namespace c3d::grader
