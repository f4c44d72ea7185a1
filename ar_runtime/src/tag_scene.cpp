#include "c3d/ar_runtime/tag_scene.h"

namespace c3d::ar {

TagScene::TagScene(const Rig& rig) : rig_(rig), family_(std::make_unique<TagFamily>(rig.family)) {
  auto add = [&](const RigTag& t) { bitmaps_[t.id] = family_->bitmap(t.id); };
  for (const auto& t : rig_.world) add(t);
  for (const auto& d : rig_.devices) {
    for (const auto& t : d.tags) add(t);
    if (d.button_placement) add(*d.button_placement);
  }
}

TexturedQuad TagScene::quad(const RigTag& tag, const Eigen::Isometry3d& world_from_owner) const {
  TexturedQuad q;
  q.texture = bitmaps_.at(tag.id);
  // The image spans total_width cells; the black square (size) width_at_border.
  const double h = 0.5 * tag.size * family_->total_width() / family_->width_at_border();
  const Vec3 c = tag.center, x = tag.x, y = tag.y;
  q.corners = {world_from_owner * (c - h * x + h * y), world_from_owner * (c + h * x + h * y),
               world_from_owner * (c + h * x - h * y), world_from_owner * (c - h * x - h * y)};
  return q;
}

std::vector<TexturedQuad> TagScene::quads(const std::map<std::string, Eigen::Isometry3d>& world_from_device,
                                          const std::set<std::string>& pressed) const {
  std::vector<TexturedQuad> out;
  for (const auto& t : rig_.world) out.push_back(quad(t, Eigen::Isometry3d::Identity()));
  for (const auto& d : rig_.devices) {
    const auto it = world_from_device.find(d.name);
    if (it == world_from_device.end()) continue;
    for (const auto& t : d.tags) out.push_back(quad(t, it->second));
    if (d.button_placement && (pressed.count(d.name) > 0) != d.button_when_hidden)
      out.push_back(quad(*d.button_placement, it->second));
  }
  return out;
}

}  // namespace c3d::ar
