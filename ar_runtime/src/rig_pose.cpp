#include "c3d/ar_runtime/rig_pose.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

#include "c3d/ar_runtime/weighted_pose_refinement.h"
#include "camera_projector.h"

namespace c3d::ar {

namespace {

/// The visible tags' corners with their weights (built once per frame: every
/// refinement and error check reads them), and which tags they are.
struct Correspondences {
  WeightedCorners corners;  // object points in the rig frame, four per tag
  std::vector<int> ids;
  std::vector<const RigTag*> tags;
  std::vector<const TagDetection*> detections;
};

// A tag that crosses the image border is detected on its clipped blob: the
// detector extrapolates the missing corner, biased by pixels (the closed
// loop's worst frame had a corner 32 px below the image and 2.7 px RMS at
// the true pose). Such a tag is no evidence.
bool inside(const TagDetection& d, const CameraModel& camera, double margin) {
  for (const auto& p : d.corners)
    if (p.x < margin || p.y < margin || p.x > camera.width - 1 - margin || p.y > camera.height - 1 - margin)
      return false;
  return true;
}

Correspondences match(const std::vector<RigTag>& tags, const std::vector<TagDetection>& detections,
                      const CameraModel& camera, double margin) {
  std::map<int, int> count;
  for (const auto& d : detections) ++count[d.id];
  Correspondences c;
  for (const auto& t : tags) {
    if (count[t.id] != 1) continue;
    for (const auto& d : detections) {
      if (d.id != t.id) continue;
      if (!inside(d, camera, margin)) continue;
      const auto corners = t.corners();
      const auto information = corner_information(d.corners);
      for (int k = 0; k < 4; ++k) {
        c.corners.object.emplace_back(corners[k].x(), corners[k].y(), corners[k].z());
        c.corners.image.push_back(d.corners[k]);
        c.corners.information.push_back(information[k]);
      }
      c.ids.push_back(t.id);
      c.tags.push_back(&t);
      c.detections.push_back(&d);
    }
  }
  return c;
}

Eigen::Isometry3d to_isometry(const cv::Mat& rvec, const cv::Mat& tvec) {
  cv::Mat r;
  cv::Rodrigues(rvec, r);
  Eigen::Matrix3d R;
  cv::cv2eigen(r, R);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R;
  T.translation() = Eigen::Vector3d(tvec.at<double>(0), tvec.at<double>(1), tvec.at<double>(2));
  return T;
}

/// Squared reprojection error (pixels^2) of each corner at pose T.
std::vector<double> squared_errors(const Correspondences& c, const CameraModel& camera, const Eigen::Isometry3d& T) {
  const CameraProjector projector(camera);
  const auto& object = c.corners.object;
  const auto& image = c.corners.image;
  std::vector<double> out(object.size());
  for (std::size_t i = 0; i < object.size(); ++i) {
    const Eigen::Vector3d X(object[i].x, object[i].y, object[i].z);
    out[i] = (projector.project(T * X) - Eigen::Vector2d(image[i].x, image[i].y)).squaredNorm();
  }
  return out;
}

/// The RMS reprojection error (pixels) of all corners.
double rms_of(const std::vector<double>& squared) {
  double sum = 0;
  for (double e : squared) sum += e;
  return std::sqrt(sum / static_cast<double>(squared.size()));
}

double rms_of(const Correspondences& c, const CameraModel& camera, const Eigen::Isometry3d& T) {
  return rms_of(squared_errors(c, camera, T));
}

/// A fit's errors from one projection of every corner: RMS of each tag's
/// four corners, and of all of them.
struct FitErrors {
  std::vector<double> per_tag;
  double rms = 0;
};

FitErrors fit_errors(const Correspondences& c, const CameraModel& camera, const Eigen::Isometry3d& T) {
  const auto e = squared_errors(c, camera, T);
  FitErrors out{std::vector<double>(c.ids.size(), 0), rms_of(e)};
  for (std::size_t i = 0; i < e.size(); ++i) out.per_tag[i / 4] += e[i] / 4;
  for (double& v : out.per_tag) v = std::sqrt(v);
  return out;
}

void drop_tag(Correspondences& c, std::size_t k) {
  const auto at = static_cast<std::ptrdiff_t>(4 * k);
  auto erase4 = [at](auto& v) { v.erase(v.begin() + at, v.begin() + at + 4); };
  erase4(c.corners.object);
  erase4(c.corners.image);
  erase4(c.corners.information);
  c.ids.erase(c.ids.begin() + static_cast<std::ptrdiff_t>(k));
  c.tags.erase(c.tags.begin() + static_cast<std::ptrdiff_t>(k));
  c.detections.erase(c.detections.begin() + static_cast<std::ptrdiff_t>(k));
}


/// Whether the visible tags leave a planar target's two-fold flip no room:
/// tags in more than one plane, or three or more whose centres are not on
/// a line. One tag, or a strip of them (the PIP's two), is as ambiguous
/// across the strip as one tag: two poses may both fit, and a prior would
/// keep whichever won first where the candidates choose by error every frame.
bool pins_the_flip(const Correspondences& c) {
  if (c.tags.size() < 2) return false;
  const Vec3 n0 = c.tags[0]->owner_from_tag().linear().col(2);
  for (const RigTag* t : c.tags)
    if (n0.cross(Vec3(t->owner_from_tag().linear().col(2))).norm() > 1e-6) return true;  // not one plane
  if (c.tags.size() < 3) return false;
  const Vec3 a = c.tags[1]->center - c.tags[0]->center;
  for (std::size_t i = 2; i < c.tags.size(); ++i) {
    const Vec3 b = c.tags[i]->center - c.tags[0]->center;
    if (a.cross(b).norm() > 1e-6 * a.norm() * b.norm()) return true;
  }
  return false;
}

/// The prior refined, if every tag then fits (and its RMS error): the frame-to-frame path.
std::optional<std::pair<Eigen::Isometry3d, double>> refined_prior(const Correspondences& c, const CameraModel& camera,
                                                                  const RigPoseOptions& options, Eigen::Isometry3d T) {
  if (!options.use_prior || !options.refine || !T.matrix().allFinite() || !(T.translation().z() > 0) ||
      !pins_the_flip(c))
    return std::nullopt;
  // Frame after frame the prior is the last refinement's product: keep its
  // rotation a rotation (the candidates' Rodrigues conversion did that).
  T.linear() = Eigen::Quaterniond(T.linear()).normalized().toRotationMatrix();
  refine_pose_weighted(c.corners, camera, T);
  const FitErrors e = fit_errors(c, camera, T);
  for (double t : e.per_tag)
    if (!(t <= options.outlier_tag_rms_px)) return std::nullopt;
  return std::pair{T, e.rms};
}

}  // namespace

std::optional<RigPose> estimate_rig_pose(const std::vector<RigTag>& tags,
                                         const std::vector<TagDetection>& detections,
                                         const CameraModel& camera, const RigPoseOptions& options,
                                         const std::optional<Eigen::Isometry3d>& prior) {
  Correspondences c = match(tags, detections, camera, options.border_margin_px);
  if (c.ids.empty()) return std::nullopt;
  auto result = [&](const Eigen::Isometry3d& T, double rms, bool from_prior) -> std::optional<RigPose> {
    if (!(rms <= options.max_rms_px)) return std::nullopt;
    RigPose pose;
    pose.camera_from_rig = T;
    pose.tags = c.ids;
    std::sort(pose.tags.begin(), pose.tags.end());
    pose.rms_px = rms;
    pose.from_prior = from_prior;
    pose.information = pose_information(c.corners, camera, T);
    return pose;
  };
  if (prior)
    if (const auto fit = refined_prior(c, camera, options, *prior)) return result(fit->first, fit->second, true);
  const cv::Mat K(camera.camera_matrix());
  const cv::Mat dist = camera.distortion_mat();
  Eigen::Isometry3d best = Eigen::Isometry3d::Identity();
  double best_rms = std::numeric_limits<double>::infinity();
  // Candidates from the tags that look largest: their IPPE_SQUARE solutions
  // are the best determined, and an IPPE solve costs more than the rest of
  // the pose (the refinement then uses every tag).
  std::vector<std::size_t> order(c.tags.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  auto area = [&](std::size_t i) {
    const auto& q = c.detections[i]->corners;
    return std::abs((q[2] - q[0]).cross(q[3] - q[1]));
  };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return area(a) > area(b); });
  if (order.size() > static_cast<std::size_t>(options.candidate_tags)) order.resize(options.candidate_tags);
  for (const std::size_t i : order) {
    const RigTag& tag = *c.tags[i];
    const double h = 0.5 * tag.size;
    const std::vector<cv::Point3d> square{{-h, h, 0}, {h, h, 0}, {h, -h, 0}, {-h, -h, 0}};
    const std::vector<cv::Point2d> seen(c.detections[i]->corners.begin(), c.detections[i]->corners.end());
    std::vector<cv::Mat> rvecs, tvecs;
    try {
      cv::solvePnPGeneric(square, seen, K, dist, rvecs, tvecs, false, cv::SOLVEPNP_IPPE_SQUARE);
    } catch (const cv::Exception&) {
      continue;  // a degenerate quad: the other tags may still give the pose
    }
    const Eigen::Isometry3d rig_from_tag = tag.owner_from_tag();
    for (std::size_t k = 0; k < rvecs.size(); ++k) {
      const Eigen::Isometry3d candidate = to_isometry(rvecs[k], tvecs[k]) * rig_from_tag.inverse();
      if (candidate.translation().z() <= 0) continue;
      const double rms = rms_of(c, camera, candidate);
      if (rms < best_rms) {
        best_rms = rms;
        best = candidate;
      }
    }
  }
  if (!std::isfinite(best_rms)) return std::nullopt;
  if (options.refine) {
    refine_pose_weighted(c.corners, camera, best);
    // A tag the detector decoded with a wrong corner (half hidden by the PIP
    // or the pen, which then gives one of its edges) does not fit the others:
    // drop the worst such tag and fit again, while more than one is left.
    FitErrors e = fit_errors(c, camera, best);
    while (c.ids.size() > 1) {
      const auto worst = static_cast<std::size_t>(std::max_element(e.per_tag.begin(), e.per_tag.end()) - e.per_tag.begin());
      if (e.per_tag[worst] <= options.outlier_tag_rms_px) break;
      drop_tag(c, worst);
      refine_pose_weighted(c.corners, camera, best);
      e = fit_errors(c, camera, best);
    }
    best_rms = e.rms;
  }
  return result(best, best_rms, false);
}

}  // namespace c3d::ar
