#pragma once
// Finding a rig's tags where its motion says they are, when the full-frame
// detection missed them: a pen in a fast stroke is blurred by several pixels,
// and the detector, which looks for quads on a decimated image, loses its
// edges. Searched again in a window around the predicted tags, at full
// resolution, a blurred tag is often found; it counts only if it decodes as
// one of the rig's ids (the tag's code confirms it, the prediction only says
// where to look), so a wrong prediction finds nothing rather than a wrong tag.
#include <optional>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "c3d/ar_runtime/camera_model.h"
#include "c3d/ar_runtime/rig.h"
#include "c3d/ar_runtime/tag_detector.h"

namespace c3d::ar {

/// The window of the image (pixels) around the rig's tags that
/// camera_from_rig puts in view facing the camera: their predicted corners'
/// bounding box grown by its own size on each side (the prediction is a
/// frame old), clipped to the image; nullopt when no tag is in view.
std::optional<cv::Rect> predicted_tag_window(const std::vector<RigTag>& tags, const CameraModel& camera,
                                             const Eigen::Isometry3d& camera_from_rig);

/// The detections of the rig's tags in `window` of `image` by `detector`
/// (in the whole image's pixels), sorted as TagDetector sorts them.
std::vector<TagDetection> search_tags(const cv::Mat& image, const cv::Rect& window, const std::vector<RigTag>& tags,
                                      TagDetector& detector);

}  // namespace c3d::ar
