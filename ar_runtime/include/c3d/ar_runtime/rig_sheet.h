#pragma once
// Printable tags for a rig (`c3d-ar print-rig`): SVG pages at true scale
// (width and height in mm, viewBox in mm), deterministic (the same rig gives
// the same bytes). In order:
//   - the world board: the world tags that lie in the world's xy plane
//     facing up, placed exactly as the rig places them in board coordinates
//     (x right, y up on the page), with the origin and the x and y axes
//     marked and a 50 mm grid of crosses labelled with board coordinates;
//     so the printed board IS the world frame;
//   - each device's tags that lie in its own xy plane facing +z (a PIP's
//     panel), laid out the same way around the device origin (for a PIP with
//     the panel's outline, core's PanelGeometry);
//   - every other tag (a pen's, a cube's faces, button markers, world tags
//     off the board's plane) as a cut-out piece labelled with its owner, id,
//     role, centre in the owner frame (mm), the face it looks along and the
//     direction of its top edge.
// A layout larger than a page is tiled: cuts fall between tags where they
// can (never through one that fits a page), each tile names its range of
// board coordinates, and cut edges are dashed; empty tiles are left out.
// Every page has a 100 mm scale bar (to check the printer did not scale).
// A tag is drawn from its family's bitmap cells (TagFamily::bitmap), one
// path per tag, black cells on a white square total_width / width_at_border
// times `size` across (tag36h11: 10/8, its white border included).
#include <string>
#include <vector>

#include "c3d/ar_runtime/rig.h"

namespace c3d::ar {

struct SheetOptions {
  std::string page = "a4";  // "a4" (210 x 297 mm) or "letter" (215.9 x 279.4 mm), portrait
};

/// A tag as placed on a page (what a test checks the printed page against).
struct SheetTag {
  int id = 0;
  std::string owner;      // "world" or a device name
  std::string role;       // "board", "layout", "piece", "button"
  double x_mm = 0, y_mm = 0;   // centre on the page (SVG coordinates: from the top-left, y down)
  double black_mm = 0;         // edge of the black square (the rig's size)
};

struct SheetPage {
  double width_mm = 0, height_mm = 0;
  std::string title;
  std::vector<SheetTag> tags;
  std::string svg;
};

/// The pages; throws ArError for an unknown page size or a tag larger than a page.
std::vector<SheetPage> rig_sheet(const Rig& rig, const SheetOptions& options = {});
/// The files for `pages` pages: `path` itself for one; else path's stem
/// with -1, -2, ... (SHEET.svg -> SHEET-1.svg, SHEET-2.svg).
std::vector<std::string> sheet_file_names(const std::string& path, std::size_t pages);
/// Writes the pages; returns the files written. Throws ArError if one cannot be written.
std::vector<std::string> write_rig_sheet(const Rig& rig, const std::string& path, const SheetOptions& options = {});

}  // namespace c3d::ar
