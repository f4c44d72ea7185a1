#pragma once
// Internal: SVG text for the rig sheet (rig_sheet.cpp). Numbers in fixed
// notation with at most 4 decimals and no trailing zeros (deterministic,
// locale-free); a tag as one path of its family's black cells.
#include <string>

#include "c3d/ar_runtime/tag_family.h"

namespace c3d::ar::svg {

std::string num(double v);
std::string escape(const std::string& text);
/// The tag image (white square, black cells) centred at (cx, cy) mm, turned
/// `angle_deg` counter-clockwise as seen on the page, `black_mm` the edge of
/// its black square.
std::string tag(const TagFamily& family, int id, double black_mm, double cx, double cy, double angle_deg);

}  // namespace c3d::ar::svg
