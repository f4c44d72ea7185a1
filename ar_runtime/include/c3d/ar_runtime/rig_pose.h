#pragma once
// The pose of a rig (the world board or a device) from all of its tags that a
// frame shows: the largest visible tags' SOLVEPNP_IPPE_SQUARE solutions (both
// of each one's two) are candidates for the whole rig; the candidate with the smallest
// reprojection error over all visible corners wins and is refined by
// Levenberg-Marquardt on all of them, each corner weighted by the lengths of
// its two edges in the image (weighted_pose_refinement.h): a tag seen at a
// grazing angle counts less across its short edges (docs/ar.md has the
// closed loop's pen pose errors with and without). A tag that still does not
// fit (outlier_tag_rms_px) is dropped and the rest fitted again.
//
// A tracker knows the rig's pose in the previous frame: refined from there, a
// rig usually fits at once, and the IPPE candidates (most of the pose's cost,
// through OpenCV) are computed only when it does not (some tag off by more
// than outlier_tag_rms_px). Only where the visible tags pin a flat target's
// two-fold flip: tags in more than one plane, or three or more not on a line.
// One tag, or a strip of them, keeps its candidates every frame: two poses may
// both fit, and the prior would keep whichever won first.
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "c3d/ar_runtime/camera_model.h"
#include "c3d/ar_runtime/pose_information.h"
#include "c3d/ar_runtime/rig.h"
#include "c3d/ar_runtime/tag_detector.h"

namespace c3d::ar {

struct RigPoseOptions {
  /// A pose whose RMS reprojection error (pixels) is larger is rejected.
  double max_rms_px = 2.0;
  bool refine = true;
  /// A tag with a corner closer than this to the image border (or outside
  /// it) is not used: it is cut by the border and its corners are biased.
  double border_margin_px = 2.0;
  /// After the refinement, a tag whose own corners' RMS error exceeds this
  /// (pixels) is dropped and the rest fitted again (the worst first, while
  /// more than one tag is left): a tag partly hidden is still decoded, on a
  /// wrong edge.
  double outlier_tag_rms_px = 1.0;
  /// The largest tags in the image (at most this many) give the candidate
  /// poses; every visible tag counts in choosing among them and in the
  /// refinement.
  int candidate_tags = 2;
  /// Start from the prior when one is given (false: candidates every frame,
  /// each frame's pose independent of the ones before).
  bool use_prior = true;
};

struct RigPose {
  Eigen::Isometry3d camera_from_rig = Eigen::Isometry3d::Identity();  // OpenCV camera frame
  std::vector<int> tags;   // ids used, ascending
  double rms_px = 0;       // RMS reprojection error over their corners
  bool from_prior = false;  // refined from the prior pose, no candidates computed
  /// How well the used corners pin camera_from_rig, and the fit's weighted
  /// residual (pose_information.h): the motion-model filter's measurement noise.
  PoseInformation information;
};

/// nullopt when none of `tags` is usable in `detections` (see
/// border_margin_px) or the best pose's error exceeds options.max_rms_px.
/// A tag id detected more than once is not used (an ambiguity a rig must
/// not have).
std::optional<RigPose> estimate_rig_pose(const std::vector<RigTag>& tags,
                                         const std::vector<TagDetection>& detections,
                                         const CameraModel& camera, const RigPoseOptions& options = {},
                                         const std::optional<Eigen::Isometry3d>& prior = std::nullopt);

}  // namespace c3d::ar
