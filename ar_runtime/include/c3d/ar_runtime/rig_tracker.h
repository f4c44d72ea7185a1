#pragma once
// Tracking of a rig frame by frame: detections -> the world board's pose
// (hence the camera's) and each device's pose in the world frame, smoothed
// on the frames' own times by a motion-model filter (motion_model_filter.h)
// or, as sessions recorded before it were, One Euro filters, with losing and
// regaining tracked and reported. A device seen in the last frames and missed
// in this one is searched for where its motion puts it (tag_search.h).
// Nothing reads a clock: the same frames give the same poses and events.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "c3d/ar_runtime/camera_model.h"
#include "c3d/ar_runtime/motion_model_filter.h"
#include "c3d/ar_runtime/one_euro_filter.h"
#include "c3d/ar_runtime/rig.h"
#include "c3d/ar_runtime/rig_pose.h"
#include "c3d/ar_runtime/tag_detector.h"

namespace c3d::ar {

enum class FilterModel {
  OneEuro,      // one_euro_filter.h: what sessions recorded before the motion model used
  MotionModel,  // motion_model_filter.h
};

struct TrackerOptions {
  DetectorOptions detector;
  RigPoseOptions pose;
  bool filter = true;
  FilterModel filter_model = FilterModel::MotionModel;
  MotionModelParams motion_filter;
  /// The corner noise (sigma^2 of pose_information.h) is measured per rig
  /// from its fits' residuals, pooled over about this many frames
  /// (exponentially forgotten): the motion model's measurement noise.
  double corner_noise_frames = 30;
  /// Search a device seen in the last frames and missing in this one where
  /// its last motion puts it, at full resolution (tag_search.h).
  bool search_missed = true;
  /// Position (metres) and rotation (radians) filters. At rest the cutoff is
  /// min_cutoff; beta raises it with speed so that motion is not delayed.
  OneEuroParams position_filter{1.5, 20.0, 1.0};
  OneEuroParams rotation_filter{1.5, 2.0, 1.0};
  /// A rig not seen for this many consecutive frames is lost (fewer misses
  /// are bridged: no sample, no event).
  int lost_after_frames = 3;
  /// A camera that does not move (on the table): its pose is the mean of the
  /// board's poses over the frames that saw the most board tags (a pen over
  /// the board hides some and must not shake the world), and is kept while
  /// the board is hidden.
  bool static_camera = false;
  /// Seconds from a frame's capture to its display: the overlay draws the
  /// poses predicted for then (display_prediction.h); the journal keeps the
  /// frame's. 0 for a video see-through display that shows the overlay over
  /// the frame it was tracked on (both are late alike, so they line up).
  double display_latency_s = 0;
};

/// A device with a pose in this frame.
struct DeviceTrack {
  std::string device;
  Eigen::Isometry3d world_from_device = Eigen::Isometry3d::Identity();  // filtered
  Eigen::Isometry3d raw_world_from_device = Eigen::Isometry3d::Identity();
  std::vector<int> tags;  // tag ids that gave the pose
  double rms_px = 0;
  /// The rig's button marker says pressed (false for a device without one).
  bool button = false;
  /// The raw pose's covariance over (position, rotation vector) in the world
  /// frame, from its corners and the measured corner noise, the camera's
  /// pose uncertainty (TrackedFrame::camera_covariance) included.
  Matrix6d covariance = Matrix6d::Zero();
};

/// A change of a rig's tracking state.
struct TrackingEvent {
  std::string device;  // a rig device, or the camera device for the world board
  std::string state;   // "acquired" (first time), "lost", "regained"
  int missed_frames = 0;  // "lost": frames since last seen; "regained": frames it was gone
};

struct TrackedFrame {
  int64_t index = 0;
  double t = 0;
  std::vector<TagDetection> detections;  // sorted (TagDetector)
  /// The camera in the world (OpenCV camera frame: x right, y down, z forward),
  /// filtered; absent while the world board is not tracked.
  std::optional<Eigen::Isometry3d> world_from_camera;
  std::optional<Eigen::Isometry3d> raw_world_from_camera;
  bool world_visible = false;  // the board was seen in this frame (not held)
  /// The raw camera pose's covariance over (position, rotation vector) in the
  /// world frame: this frame's board fit for a moving camera; for a static
  /// camera the held mean's, the mean of its views' covariances (the views
  /// see the same board in the same pixels, so their errors are taken as
  /// correlated: the mean is no better than a view). Zero before the board
  /// was seen.
  Matrix6d camera_covariance = Matrix6d::Zero();
  std::vector<DeviceTrack> devices;  // in the rig's device order
  std::vector<TrackingEvent> events;
};

class RigTracker {
 public:
  RigTracker(Rig rig, CameraModel camera, TrackerOptions options = {});

  /// Detects and tracks one frame (8-bit gray or BGR, the camera's size).
  TrackedFrame process(const cv::Mat& image, int64_t index, double t);
  /// Tracks from given detections (a journal's, to re-run an old session).
  TrackedFrame process_detections(std::vector<TagDetection> detections, int64_t index, double t);

  const Rig& rig() const { return rig_; }
  const CameraModel& camera() const { return camera_; }
  const TrackerOptions& options() const { return options_; }
  TagDetector& detector() { return detector_; }
  /// A device's filtered pose carried forward to time t by the motion model
  /// (for a frame shown later than it was taken; display_prediction.h); the
  /// camera device's for a moving camera. nullopt without the motion model or
  /// while the device is not tracked.
  std::optional<Eigen::Isometry3d> predict(const std::string& device, double t) const;

 private:
  struct RigState {
    enum class Phase { Unseen, Tracked, Missing, Lost } phase = Phase::Unseen;
    int missed = 0;
    PoseFilter filter{};
    /// The rig's raw pose in the camera in the previous frame, if it was seen
    /// there: the prior of this frame's pose (rig_pose.h).
    std::optional<Eigen::Isometry3d> last_camera_from_rig = std::nullopt;
    MotionModelFilter motion;
    /// The pooled fit residuals (chi2 and degrees of freedom, forgotten
    /// over corner_noise_frames): sigma^2 = chi2 / dof.
    double noise_chi2 = 0, noise_dof = 0;
    /// The last two raw poses in the camera and their times: where to search
    /// for the rig when a frame misses it.
    std::optional<std::pair<double, Eigen::Isometry3d>> seen, seen_before;
  };
  /// Advances a rig's state; returns the event it causes, if any.
  std::optional<TrackingEvent> update(const std::string& name, RigState& s, bool seen);
  Eigen::Isometry3d smooth(RigState& s, const Eigen::Isometry3d& raw, const Matrix6d& covariance, double t);
  /// The raw pose's covariance in the camera frame, with the rig's corner
  /// noise updated by this pose's fit.
  Matrix6d camera_covariance(RigState& s, const RigPose& pose);
  /// Adds to `detections` the tags of devices missed by the full-frame search.
  void search_missed(const cv::Mat& image, std::vector<TagDetection>& detections, double t);
  /// The rig's pose in this frame from the detections, with s's prior.
  std::optional<RigPose> estimate(RigState& s, const std::vector<RigTag>& tags,
                                  const std::vector<TagDetection>& detections, double t);

  Rig rig_;
  CameraModel camera_;
  TrackerOptions options_;
  TagDetector detector_;
  std::optional<TagDetector> search_detector_;  // full resolution, made on first use
  RigState world_;
  std::map<std::string, RigState> devices_;
  std::optional<Eigen::Isometry3d> held_world_from_camera_, held_raw_;
  // Static camera: the running mean of the best views of the board.
  std::size_t static_tags_ = 0;
  int64_t static_count_ = 0;
  Eigen::Vector3d static_position_sum_ = Eigen::Vector3d::Zero();
  Eigen::Vector4d static_rotation_sum_ = Eigen::Vector4d::Zero();
  Matrix6d static_covariance_sum_ = Matrix6d::Zero();
  Matrix6d held_covariance_ = Matrix6d::Zero();
};

}  // namespace c3d::ar
