#pragma once
// A picture of a construction with one object highlighted, through the
// simulator's headless renderer (sim/include/c3d/sim/render/renderer.h).
#include <string>

#include "c3d/core/construction.h"

namespace c3d::grader {

/// Writes a PNG; false with the reason when it cannot (no renderer in this
/// build, an empty construction, a write error).
bool render_picture(const Construction& c, const std::string& highlight_id, const std::string& png_path, int width,
                    int height, std::string& error);

}  // namespace c3d::grader
