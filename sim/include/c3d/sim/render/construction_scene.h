#pragma once
// From a construction and what its users see (highlight, selection, previews,
// pens, PIPs, HMDs) to a Scene (scene.h), with the looks of Construct3D:
// objects in their creator's colour (user_colors.h), points as small spheres,
// curves as thin tubes, planes as transparent discs, surfaces and solids from
// OpenCASCADE's mesher, the highlight as a white wireframe overlay, the
// selection as a gold one, previews dashed or as wireframes, Frenet frames
// and curvature frames as three coloured arrows (tangent red, normal green,
// binormal blue), curvature circles and osculating spheres, a ground grid and
// axes, labels. Options: curvature combs on curves, false-colour Gaussian or
// mean curvature on surfaces.
//
// The builder caches each object's meshes and rebuilds them only when the
// object's geometry changed: curves, surfaces and solids are compared by the
// identity of their immutable geometry objects (a construction's evaluations
// are immutable and shared; the cache holds them, so identity cannot be
// reused), other values by their numbers. So a drag remeshes only what moved.
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "c3d/core/bbox.h"
#include "c3d/core/construction.h"
#include "c3d/core/interaction/interaction_layer.h"
#include "c3d/sim/render/camera.h"
#include "c3d/sim/render/scene.h"

namespace c3d::sim::render {

enum class SurfaceColoring : uint8_t { Plain, Gaussian, Mean };

struct DisplayOptions {
  double point_radius = 0.006;    // metres
  double tube_radius = 0.0022;    // metres, curves and lines
  double arrow_length = 0.1;      // metres, frame axes (as picked: 10 cm)
  double plane_radius = 0.5;      // metres, plane discs (as picked)
  double line_half_length = 1.0;  // metres either side of an unbounded line's point
  float plane_opacity = 0.35f;
  float surface_opacity = 1.0f;   // surfaces and solids (< 1: see curves on them)
  /// Chordal deflection of the mesher relative to the object's box diagonal,
  /// never below min_deflection metres.
  double relative_deflection = 0.002;
  double min_deflection = 2e-4;
  bool grid = true;               // ground grid in z = 0 with x (red), y (green), z (blue) axes
  double grid_extent = 1.0;       // metres either side of the origin
  double grid_step = 0.1;         // metres
  bool labels = true;             // ids next to points
  bool curvature_comb = false;    // curvature "hair" along curves (Rhino's curvature graph)
  double comb_length = 0.08;      // metres: hair length at the largest curvature of a curve
  SurfaceColoring surface_coloring = SurfaceColoring::Plain;
  bool pens = true, pips = true, hmds = true;  // devices of the users
  /// Multiplies the sizes above (points, tubes, arrows) for large or small scenes.
  double size_scale = 1.0;
  /// The highlight overlay's colour (none: interaction::kHighlightColor, white).
  std::optional<Color> highlight_color;
  /// Also draw the highlight, fainter, where other objects hide it (Pass::XRay).
  bool highlight_xray = false;
};

/// A preview shown to a user (the PIP's hover preview): drawn dashed or as a
/// wireframe in the user's colour; never part of the construction.
struct PreviewDisplay {
  int64_t user = 0;
  std::string key;  // identifies the preview (e.g. its command's text), for the mesh cache
  std::shared_ptr<const Evaluation> evaluation;
};

/// What is shown besides the construction itself.
struct DisplayState {
  std::vector<std::string> highlight;  // ids drawn with the white wireframe overlay
  std::vector<std::string> selection;  // ids drawn with the gold overlay
  std::vector<PreviewDisplay> previews;
  /// Users whose pens, PIPs (with menus, help note, status line) and HMDs are
  /// drawn; their highlights and selections are added to the lists above.
  std::vector<interaction::UserView> users;
  /// The user whose HMD the view is from: that HMD is not drawn.
  std::optional<int64_t> viewer;
  /// Layers hidden in this view (objects on them are not drawn).
  std::vector<int64_t> hidden_layers;
  DisplayOptions options;
};

struct BuildStats {
  std::size_t objects = 0;        // objects drawn
  std::size_t meshes_built = 0;   // object meshes (re)built in this build
  std::size_t meshes_reused = 0;  // taken from the cache
};

class ConstructionSceneBuilder {
 public:
  ConstructionSceneBuilder();
  ~ConstructionSceneBuilder();
  ConstructionSceneBuilder(const ConstructionSceneBuilder&) = delete;
  ConstructionSceneBuilder& operator=(const ConstructionSceneBuilder&) = delete;

  /// The scene of the construction now. Objects that cannot be meshed are
  /// left out (and counted in no stats); nothing throws for degenerate
  /// geometry. Meshes of objects no longer present are dropped from the cache.
  Scene build(const Construction& construction, const DisplayState& display);
  const BuildStats& last_stats() const { return stats_; }

 private:
  struct Cache;
  std::unique_ptr<Cache> cache_;
  BuildStats stats_;
};

/// Box of the construction's visible, defined objects (points, bounded curves,
/// surfaces, solids; unbounded lines and planes by their points); empty if none.
BBox construction_bounds(const Construction& construction);
/// The same for the objects with these ids only (ids not found are skipped).
BBox construction_bounds(const Construction& construction, const std::vector<std::string>& ids);

/// Options whose sizes (points, tubes, arrows, combs) and grid suit a scene of
/// this box: size_scale grows with the box's diagonal (1 for 0.5 m), the
/// grid covers the box. The same box gives the same options.
DisplayOptions display_options_for(const BBox& box, DisplayOptions base = {});

/// The heads-up lines over a frame: the session time at the top left, and
/// each user's status line (in the user's colour, errors in red) at the
/// bottom, for a width x height image.
void add_status_overlay(Scene& scene, const std::vector<interaction::UserView>& users, double time,
                        int width, int height);

/// A camera that shows the whole construction from the front-left above
/// (looking along +y and down, as the desktop user standing at -y sees it),
/// `elevation` and `azimuth` in degrees turning the default view.
Camera frame_construction(const Construction& construction, const Intrinsics& intrinsics,
                          double azimuth_degrees = -30, double elevation_degrees = 25);
/// The same for any box (an empty box frames the unit cube at the origin).
Camera frame_bounds(const BBox& box, const Intrinsics& intrinsics, double azimuth_degrees = -30,
                    double elevation_degrees = 25);

}  // namespace c3d::sim::render
