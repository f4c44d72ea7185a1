#include "c3d/ar_runtime/tag_search.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "camera_projector.h"

namespace c3d::ar {

std::optional<cv::Rect> predicted_tag_window(const std::vector<RigTag>& tags, const CameraModel& camera,
                                             const Eigen::Isometry3d& camera_from_rig) {
  const CameraProjector projector(camera);
  double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  for (const auto& tag : tags) {
    const Eigen::Isometry3d camera_from_tag = camera_from_rig * tag.owner_from_tag();
    const Eigen::Vector3d centre = camera_from_tag.translation();
    const Eigen::Vector3d normal = camera_from_tag.linear().col(2);
    // Facing the camera at least at 80 degrees, and in front of it.
    if (!(centre.z() > 0.01) || !(normal.dot(-centre.normalized()) > std::cos(80.0 * M_PI / 180.0))) continue;
    for (const Vec3& corner : tag.corners()) {
      const Eigen::Vector3d P = camera_from_rig * corner;
      if (!(P.z() > 0.01)) continue;
      const Eigen::Vector2d px = projector.project(P);
      x0 = std::min(x0, px.x());
      y0 = std::min(y0, px.y());
      x1 = std::max(x1, px.x());
      y1 = std::max(y1, px.y());
    }
  }
  if (!(x1 >= x0) || !(y1 >= y0)) return std::nullopt;
  const double grow_x = std::max(x1 - x0, 16.0), grow_y = std::max(y1 - y0, 16.0);
  const double left = std::max(0.0, x0 - grow_x), top = std::max(0.0, y0 - grow_y);
  const double right = std::min<double>(camera.width, x1 + grow_x), bottom = std::min<double>(camera.height, y1 + grow_y);
  // Too small a window holds no tag the detector could decode.
  if (!(right - left >= 24) || !(bottom - top >= 24)) return std::nullopt;
  return cv::Rect(static_cast<int>(left), static_cast<int>(top), static_cast<int>(right - left),
                  static_cast<int>(bottom - top));
}

std::vector<TagDetection> search_tags(const cv::Mat& image, const cv::Rect& window, const std::vector<RigTag>& tags,
                                      TagDetector& detector) {
  const cv::Rect inside = window & cv::Rect(0, 0, image.cols, image.rows);
  std::vector<TagDetection> out;
  if (inside.width < 8 || inside.height < 8) return out;
  for (TagDetection d : detector.detect(image(inside))) {
    if (std::none_of(tags.begin(), tags.end(), [&](const RigTag& t) { return t.id == d.id; })) continue;
    for (auto& p : d.corners) p += cv::Point2d(inside.x, inside.y);
    d.center += cv::Point2d(inside.x, inside.y);
    out.push_back(d);
  }
  return out;
}

}  // namespace c3d::ar
