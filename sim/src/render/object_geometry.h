#pragma once
// Internal: the display geometry of one object's value, built once per
// version of the object and cached by the scene builder: bodies (meshes,
// possibly with fixed colours like a frame's axes), the overlay used for the
// highlight and the selection, outlines, the curvature comb, where its label
// goes.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "c3d/core/value.h"
#include "c3d/sim/render/construction_scene.h"
#include "c3d/sim/render/scene.h"

namespace c3d::sim::render::detail {

using Segments = std::shared_ptr<const std::vector<Eigen::Vector3f>>;

struct BodyMesh {
  RenderMeshPtr mesh;
  std::optional<Color> color;  // fixed colour (frame axes); else the object's
};

struct ObjectGeometry {
  std::vector<BodyMesh> bodies;
  bool tubes = false;        // bodies are tubes and spheres: previews dash them
  float opacity = 1.0f;      // < 1: drawn in the transparent pass (planes, osculating spheres)
  bool lighter = false;      // surfaces and solids: a lighter shade, so curves on them stand out
  Segments outline;          // drawn in the object's colour (a plane's rim)
  RenderMeshPtr overlay_mesh;  // wireframe of the highlight / selection
  Segments overlay_lines;      // or lines (iso-parameter curves, rims, axes)
  Segments comb;               // curvature comb (if asked for)
  std::optional<Vec3> label_anchor;
};

/// Builds the geometry of a value. `op` is the operation's name (a sphere of
/// the Diffgeo menu, such as the osculating sphere, is transparent). Returns nullopt for
/// values that are not drawn (scalars) or cannot be meshed (the reason is
/// dropped: undefined geometry is simply not shown).
std::optional<ObjectGeometry> build_object_geometry(const Value& value, const std::string& op,
                                                    const DisplayOptions& options);

/// Exactly the same geometry: the same curve, surface or solid object, or the
/// same numbers for closed-form values.
bool same_geometry(const Value& a, const Value& b);

}  // namespace c3d::sim::render::detail
