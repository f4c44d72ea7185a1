#pragma once
// A contact sheet: thumbnails of frames in a grid, each with its session time.
#include <string>
#include <vector>

#include "c3d/sim/render/image.h"

namespace c3d::sim::render {

struct ContactFrame {
  double time;  // session seconds, printed under the thumbnail
  Image image;  // RGB
};

/// Thumbnails `thumb_width` wide (height keeping the aspect), `columns` per
/// row, in order. Throws c3d::Error for no frames or frames of different sizes.
Image make_contact_sheet(const std::vector<ContactFrame>& frames, int columns = 4, int thumb_width = 320,
                         const std::string& font_path = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf");

/// Which of n frames a sheet of at most `count` thumbnails shows: evenly
/// spread, first and last included, ascending, no repeats.
std::vector<std::size_t> contact_sheet_frames(std::size_t n, std::size_t count = 12);

}  // namespace c3d::sim::render
