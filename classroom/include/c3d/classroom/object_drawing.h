#pragma once
// One object as the browser client draws it (docs/classroom.md "What the
// server sends"): its description as JSON (op, kind, creator, colour, layer,
// whether defined, and a small `draw` for closed-form shapes: point, segment,
// disc, sphere, arrows) and, for curves, surfaces and solids, a binary
// geometry frame: polylines from the curve's exact evaluation, triangles
// from core's triangulation.
#include <cstdint>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "c3d/core/object.h"

namespace c3d::classroom {

struct ObjectDrawing {
  nlohmann::ordered_json meta;          // the "object" message
  std::optional<std::string> geometry;  // the binary frame, when meta's draw is {"binary": true}
};

/// How finely curves and surfaces are drawn.
struct DrawingOptions {
  double curve_tolerance = 2e-4;       // metres a chord may leave its curve
  double relative_deflection = 0.002;  // surfaces: of the box's diagonal
  double min_deflection = 2e-4;        // metres
  double line_half_length = 1.0;       // an unbounded line: this far either side of its point
  double plane_radius = 0.5;           // a plane's disc
  double arrow_length = 0.1;           // frame and curvature axes
};

/// The drawing of an object at revision `rev`. Never throws for degenerate
/// geometry: an object that cannot be drawn gets draw null and its reason.
ObjectDrawing draw_object(const ObjectView& object, uint32_t rev, const DrawingOptions& options = {});

/// Magic number that starts every binary geometry frame ("C3DG" in memory).
inline constexpr uint32_t kGeometryMagic = 0x47443343;

}  // namespace c3d::classroom
