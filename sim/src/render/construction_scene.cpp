#include "c3d/sim/render/construction_scene.h"

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "c3d/core/errors.h"
#include "c3d/core/interaction/user_colors.h"
#include "c3d/sim/render/renderer.h"
#include "mesh_primitives.h"
#include "object_geometry.h"
#include "pip_panel.h"

namespace c3d::sim::render {

using detail::ObjectGeometry;
using detail::Segments;

namespace {

const Color kHighlight = Color::from_hex(interaction::kHighlightColor);
const Color kSelection = Color::from_hex(interaction::kSelectionColor);

Color object_color(const Attributes& a) {
  try {
    return Color::from_hex(interaction::display_color(a));
  } catch (const Error&) {
    return Color::from_hex(interaction::user_color(a.user));
  }
}

Color user_color_of(int64_t user) { return Color::from_hex(interaction::user_color(user)); }

/// Everything that changes meshes (not colours): a different key clears the cache.
std::string geometry_options_key(const DisplayOptions& o) {
  std::ostringstream s;
  s.precision(17);
  s << o.point_radius << ' ' << o.tube_radius << ' ' << o.arrow_length << ' ' << o.plane_radius << ' '
    << o.line_half_length << ' ' << o.relative_deflection << ' ' << o.min_deflection << ' '
    << o.curvature_comb << ' ' << o.comb_length << ' ' << static_cast<int>(o.surface_coloring) << ' '
    << o.size_scale << ' ' << o.surface_opacity;
  return s.str();
}

struct CacheEntry {
  Value value;  // holds the geometry objects: their identity cannot be reused while cached
  std::string op;
  std::optional<ObjectGeometry> geometry;
  uint64_t used = 0;
};

Segments share(std::vector<Eigen::Vector3f> s) {
  return std::make_shared<const std::vector<Eigen::Vector3f>>(std::move(s));
}

}  // namespace

struct ConstructionSceneBuilder::Cache {
  std::string options_key;
  std::map<std::string, CacheEntry, std::less<>> objects;  // by "id" or "preview:..."
  uint64_t generation = 0;
  std::string grid_key;
  Segments grid, axis_x, axis_y, axis_z;
  std::unique_ptr<detail::FontRasterizer> font;
  std::optional<interaction::PipLayout> layout;
  std::map<int64_t, std::pair<std::string, std::shared_ptr<const Image>>> panels;
  std::map<std::string, RenderMeshPtr, std::less<>> device_meshes;  // unit-size devices by name

  const std::optional<ObjectGeometry>& geometry(const std::string& key, const Value& v,
                                                const std::string& op, const DisplayOptions& o,
                                                BuildStats& stats) {
    auto it = objects.find(key);
    if (it != objects.end() && it->second.op == op && detail::same_geometry(it->second.value, v)) {
      it->second.used = generation;
      ++stats.meshes_reused;
      return it->second.geometry;
    }
    ++stats.meshes_built;
    CacheEntry e{v, op, detail::build_object_geometry(v, op, o), generation};
    if (it != objects.end()) {
      it->second = std::move(e);
      return it->second.geometry;
    }
    return objects.emplace(key, std::move(e)).first->second.geometry;
  }

  void build_grid(const DisplayOptions& o) {
    std::ostringstream k;
    k.precision(17);
    k << o.grid_extent << ' ' << o.grid_step;
    if (k.str() == grid_key && grid) return;
    grid_key = k.str();
    std::vector<Eigen::Vector3f> g;
    const int n = std::max(1, static_cast<int>(std::lround(o.grid_extent / o.grid_step)));
    const auto e = static_cast<float>(n * o.grid_step);
    for (int i = -n; i <= n; ++i) {
      const auto c = static_cast<float>(i * o.grid_step);
      g.push_back({c, -e, 0});
      g.push_back({c, e, 0});
      g.push_back({-e, c, 0});
      g.push_back({e, c, 0});
    }
    grid = share(std::move(g));
    const float a = e * 0.3f;
    axis_x = share({{0, 0, 0}, {a, 0, 0}});
    axis_y = share({{0, 0, 0}, {0, a, 0}});
    axis_z = share({{0, 0, 0}, {0, 0, a}});
  }

  RenderMeshPtr device_mesh(const std::string& name, const std::function<RenderMesh()>& make) {
    auto it = device_meshes.find(name);
    if (it != device_meshes.end()) return it->second;
    return device_meshes.emplace(name, std::make_shared<const RenderMesh>(make())).first->second;
  }
};

ConstructionSceneBuilder::ConstructionSceneBuilder() : cache_(std::make_unique<Cache>()) {}
ConstructionSceneBuilder::~ConstructionSceneBuilder() = default;

namespace {

/// A mesh moved by a pose (devices are meshed once in their own frame).
RenderMeshPtr posed(const RenderMesh& local, const interaction::Pose& pose) {
  auto m = std::make_shared<RenderMesh>(local);
  const Eigen::Matrix3f r = pose.rotation.normalized().toRotationMatrix().cast<float>();
  const Eigen::Vector3f t = pose.position.cast<float>();
  for (auto& p : m->positions) p = r * p + t;
  for (auto& n : m->normals) n = r * n;
  return m;
}

void emit_geometry(Scene& scene, const ObjectGeometry& g, const Color& object_color, const DisplayOptions&) {
  const bool transparent = g.opacity < 1.0f;
  const float w = g.lighter ? 0.35f : 0.0f;  // towards white
  const Color color{object_color.r + w * (1 - object_color.r), object_color.g + w * (1 - object_color.g),
                    object_color.b + w * (1 - object_color.b), object_color.a};
  for (const auto& b : g.bodies)
    scene.meshes.push_back({.mesh = b.mesh,
                            .color = (b.color ? *b.color : color).with_alpha(g.opacity),
                            .pass = transparent ? Pass::Transparent : Pass::Opaque});
  if (g.outline) scene.lines.push_back({.segments = g.outline, .color = color, .width = 1.5f});
  if (g.comb)
    scene.lines.push_back({.segments = g.comb,
                           .color = {0.5f + 0.5f * color.r, 0.5f + 0.5f * color.g, 0.5f + 0.5f * color.b, 1},
                           .width = 1.0f});
}

/// The overlay of a highlighted or selected object; with `xray` also a fainter
/// copy that is not depth tested, for where other objects hide it.
void emit_overlay(Scene& scene, const ObjectGeometry& g, const Color& color, bool xray = false) {
  if (xray) {
    if (g.overlay_mesh)
      scene.meshes.push_back({.mesh = g.overlay_mesh,
                              .color = color.with_alpha(0.55f),
                              .pass = Pass::XRay,
                              .style = MeshStyle::Wireframe,
                              .lit = false,
                              .line_width = 2.0f});
    if (g.overlay_lines)
      scene.lines.push_back({.segments = g.overlay_lines, .color = color.with_alpha(0.55f), .width = 2.5f, .pass = Pass::XRay});
  }
  if (g.overlay_mesh)
    scene.meshes.push_back({.mesh = g.overlay_mesh,
                            .color = color,
                            .pass = Pass::Overlay,
                            .style = MeshStyle::Wireframe,
                            .lit = false,
                            .line_width = 2.0f});
  if (g.overlay_lines)
    scene.lines.push_back({.segments = g.overlay_lines, .color = color, .width = 2.5f, .pass = Pass::Overlay});
}

void emit_preview(Scene& scene, const ObjectGeometry& g, const Color& color) {
  if (g.tubes) {
    for (const auto& b : g.bodies)
      scene.meshes.push_back({.mesh = b.mesh,
                              .color = (b.color ? *b.color : color).with_alpha(0.85f),
                              .pass = Pass::Transparent,
                              .style = MeshStyle::Dashed,
                              .dash_length = 0.008f});
    return;
  }
  if (g.overlay_lines)
    scene.lines.push_back({.segments = g.overlay_lines,
                           .color = color.with_alpha(0.9f),
                           .width = 1.5f,
                           .pass = Pass::Transparent,
                           .dashed = true,
                           .dash_length = 0.006f});
  else if (g.overlay_mesh)
    scene.meshes.push_back({.mesh = g.overlay_mesh,
                            .color = color.with_alpha(0.8f),
                            .pass = Pass::Transparent,
                            .style = MeshStyle::Wireframe,
                            .lit = false});
  else
    for (const auto& b : g.bodies)
      scene.meshes.push_back({.mesh = b.mesh,
                              .color = color.with_alpha(0.8f),
                              .pass = Pass::Transparent,
                              .style = MeshStyle::Wireframe,
                              .lit = false});
}

}  // namespace

Scene ConstructionSceneBuilder::build(const Construction& construction, const DisplayState& display) {
  Cache& c = *cache_;
  const DisplayOptions& o = display.options;
  const std::string key = geometry_options_key(o);
  if (key != c.options_key) {
    c.objects.clear();
    c.options_key = key;
  }
  ++c.generation;
  stats_ = {};
  Scene scene;

  if (o.grid) {
    c.build_grid(o);
    scene.lines.push_back({.segments = c.grid, .color = {0.5f, 0.55f, 0.6f, 0.35f}, .width = 1.0f,
                           .pass = Pass::Transparent});
    scene.lines.push_back({.segments = c.axis_x, .color = {0.9f, 0.2f, 0.2f, 1}, .width = 1.5f});
    scene.lines.push_back({.segments = c.axis_y, .color = {0.2f, 0.8f, 0.2f, 1}, .width = 1.5f});
    scene.lines.push_back({.segments = c.axis_z, .color = {0.25f, 0.45f, 1.0f, 1}, .width = 1.5f});
  }

  std::set<std::string, std::less<>> highlight(display.highlight.begin(), display.highlight.end());
  std::set<std::string, std::less<>> selection(display.selection.begin(), display.selection.end());
  for (const auto& u : display.users) {
    if (u.highlight) highlight.insert(*u.highlight);
    selection.insert(u.selection.begin(), u.selection.end());
  }
  const std::set<int64_t> hidden(display.hidden_layers.begin(), display.hidden_layers.end());

  std::vector<std::pair<const ObjectGeometry*, Color>> overlays_selected, overlays_highlighted;
  for (const ObjectView& obj : construction.objects()) {
    const Attributes& a = obj.definition.attributes;
    if (!a.visible || hidden.count(a.layer) || !obj.evaluation.defined()) continue;
    const std::string op = obj.definition.op ? obj.definition.op->name : "";
    const auto& g = c.geometry(obj.definition.id, *obj.evaluation.value, op, o, stats_);
    if (!g) continue;
    ++stats_.objects;
    emit_geometry(scene, *g, object_color(a), o);
    if (highlight.count(obj.definition.id)) overlays_highlighted.push_back({&*g, o.highlight_color.value_or(kHighlight)});
    else if (selection.count(obj.definition.id)) overlays_selected.push_back({&*g, kSelection});
    if (o.labels && g->label_anchor && obj.evaluation.kind == Kind::Point)
      scene.labels.push_back({.anchor = *g->label_anchor, .text = obj.definition.id, .pixel_size = 15});
  }
  for (const auto& [g, col] : overlays_selected) emit_overlay(scene, *g, col);
  for (const auto& [g, col] : overlays_highlighted) emit_overlay(scene, *g, col, o.highlight_xray);

  for (const auto& p : display.previews) {
    if (!p.evaluation || !p.evaluation->defined()) continue;
    const auto& g = c.geometry("preview:" + std::to_string(p.user) + ":" + p.key, *p.evaluation->value,
                               "preview", o, stats_);
    if (g) emit_preview(scene, *g, user_color_of(p.user));
  }

  // Devices: pens, PIPs, other users' HMDs.
  for (const auto& u : display.users) {
    const Color col = u.color.empty() ? user_color_of(u.user) : object_color(Attributes{.user = u.user, .color = u.color});
    if (o.pens && u.pen) {
      const RenderMeshPtr body = c.device_mesh("pen", [] {
        return detail::tube_mesh({Vec3(-0.015, 0, 0), Vec3(-0.15, 0, 0)}, 0.006, 12);
      });
      const RenderMeshPtr tip = c.device_mesh("pen_tip", [] {
        return detail::cone_mesh(Vec3(-0.015, 0, 0), Vec3(0, 0, 0), 0.006, 12);
      });
      scene.meshes.push_back({.mesh = posed(*body, *u.pen), .color = col});
      const bool active = u.dragging.has_value();
      scene.meshes.push_back({.mesh = posed(*tip, *u.pen),
                              .color = active ? Color{1, 0.85f, 0.1f, 1} : Color{0.85f, 0.85f, 0.85f, 1}});
    }
    if (o.pips && u.pip) {
      if (!c.font) c.font = std::make_unique<detail::FontRasterizer>(RendererOptions{}.font_path);
      if (!c.layout) c.layout.emplace(construction.registry());
      c.layout->set_tools(construction.tools());  // the Tools menu lists the construction's tools
      const std::string pk = detail::panel_key(u) + "|tools " + std::to_string(construction.tools().size());
      auto& slot = c.panels[u.user];
      if (slot.first != pk || !slot.second) {
        slot.first = pk;
        slot.second = std::make_shared<const Image>(detail::render_pip_panel(u, *c.layout, *c.font));
      }
      const double hw = interaction::PanelGeometry::kHalfWidth, hh = interaction::PanelGeometry::kHalfHeight;
      TexturedQuad q;
      q.corners = {u.pip->to_world(Vec3(-hw, hh, 0)), u.pip->to_world(Vec3(hw, hh, 0)),
                   u.pip->to_world(Vec3(hw, -hh, 0)), u.pip->to_world(Vec3(-hw, -hh, 0))};
      q.texture = slot.second;
      q.nearest = false;
      q.pass = Pass::Transparent;
      scene.quads.push_back(q);
      const RenderMeshPtr back = c.device_mesh("pip_back", [hw, hh] {
        return detail::box_mesh(Vec3(0, 0, -0.006), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1),
                                Vec3(hw + 0.004, hh + 0.004, 0.005));
      });
      scene.meshes.push_back({.mesh = posed(*back, *u.pip), .color = {0.25f, 0.25f, 0.28f, 1}});
    }
    if (o.hmds && u.viewpoint && (!display.viewer || *display.viewer != u.user)) {
      const RenderMeshPtr hmd = c.device_mesh("hmd", [] {
        RenderMesh m = detail::box_mesh(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1),
                                        Vec3(0.09, 0.05, 0.05));
        detail::append(m, detail::cone_mesh(Vec3(0, 0, -0.05), Vec3(0, 0, -0.11), 0.03, 12));
        return m;
      });
      scene.meshes.push_back({.mesh = posed(*hmd, *u.viewpoint), .color = col});
    }
  }

  // Objects gone (deleted, or not drawn this time) leave the cache.
  for (auto it = c.objects.begin(); it != c.objects.end();) {
    if (it->second.used != c.generation) it = c.objects.erase(it);
    else ++it;
  }
  return scene;
}

}  // namespace c3d::sim::render

namespace c3d::sim::render {

void add_status_overlay(Scene& scene, const std::vector<interaction::UserView>& users, double time,
                        int width, int height) {
  char stamp[48];
  std::snprintf(stamp, sizeof stamp, "t = %.2f s", time);
  const float size = std::clamp(static_cast<float>(height) / 40.0f, 10.0f, 28.0f);
  scene.overlay_texts.push_back({.x = 0.6f * size, .y = 1.4f * size, .text = stamp, .pixel_size = size, .outline = true});
  float y = static_cast<float>(height) - 0.6f * size;
  for (auto it = users.rbegin(); it != users.rend(); ++it) {
    if (it->status.empty()) continue;
    Color c = it->status_error ? Color{1.0f, 0.35f, 0.3f, 1} : Color{0.95f, 0.95f, 0.95f, 1};
    scene.overlay_rects.push_back({0, y - 1.25f * size, static_cast<float>(width), y + 0.45f * size,
                                   {0, 0, 0, 0.45f}});
    Color tag = user_color_of(it->user);
    scene.overlay_rects.push_back({0, y - 1.25f * size, 0.4f * size, y + 0.45f * size, tag});
    scene.overlay_texts.push_back({.x = 0.9f * size, .y = y, .text = it->status, .color = c, .pixel_size = size});
    y -= 1.7f * size;
  }
}

}  // namespace c3d::sim::render
