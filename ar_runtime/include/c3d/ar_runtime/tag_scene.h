#pragma once
// The printed tags of a rig as textured quads in the world, for given device
// poses: what a camera would see of the desk board, the pen and the PIP. The
// quads carry the family's tag images (apriltag_to_image of the family's
// codes) with their white border; a tag's `size` is its black square.
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "c3d/ar_runtime/quad_painter.h"
#include "c3d/ar_runtime/rig.h"
#include "c3d/ar_runtime/tag_family.h"

namespace c3d::ar {

class TagScene {
 public:
  explicit TagScene(const Rig& rig);

  /// The world tags, and the tags of every device that has a pose in
  /// `world_from_device`; a device's button marker (with a placement) is
  /// drawn while the device is in `pressed` (or, for a "hidden" button,
  /// while it is not).
  std::vector<TexturedQuad> quads(const std::map<std::string, Eigen::Isometry3d>& world_from_device,
                                  const std::set<std::string>& pressed = {}) const;
  /// One tag's quad in its owner's frame mapped by `world_from_owner`.
  TexturedQuad quad(const RigTag& tag, const Eigen::Isometry3d& world_from_owner) const;

  const Rig& rig() const { return rig_; }

 private:
  Rig rig_;
  std::unique_ptr<TagFamily> family_;
  std::map<int, cv::Mat> bitmaps_;
};

}  // namespace c3d::ar
