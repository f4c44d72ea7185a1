#pragma once
// A picture of a construction that shows one object (a task's) and its
// inputs, through the simulator's headless renderer
// (sim/include/c3d/sim/render/renderer.h): the camera framed on them,
// surfaces and solids translucent, the object in the highlight colour and,
// where something still hides it, drawn through it fainter (an x-ray).
#include <string>
#include <vector>

#include "c3d/core/construction.h"

namespace c3d::grader {

struct PictureStyle {
  int width = 640, height = 480;
  std::string highlight_color = "#ff00ff";
  float surface_opacity = 0.3f;
};

/// What a picture of `id` shows: the framed objects (it and its inputs) and
/// the highlighted ones (it; for a number, its inputs). Empty when there is
/// no such object.
struct PictureFocus {
  std::vector<std::string> framed, highlighted;
};
PictureFocus picture_focus(const Construction& c, const std::string& id);

/// Writes a PNG of `object_id` (empty: the whole construction, nothing
/// highlighted); false with the reason when it cannot (no renderer in this
/// build, an empty construction, a write error).
bool render_picture(const Construction& c, const std::string& object_id, const PictureStyle& style,
                    const std::string& png_path, std::string& error);

}  // namespace c3d::grader
