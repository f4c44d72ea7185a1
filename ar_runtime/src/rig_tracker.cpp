#include "c3d/ar_runtime/rig_tracker.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>

#include "c3d/ar_runtime/ar_error.h"
#include "c3d/ar_runtime/tag_search.h"

namespace c3d::ar {

RigTracker::RigTracker(Rig rig, CameraModel camera, TrackerOptions options)
    : rig_(std::move(rig)), camera_(camera), options_(options), detector_([&] {
        DetectorOptions d = options.detector;
        d.family = rig_.family;
        return d;
      }()) {
  if (options_.lost_after_frames < 1) throw ArError("lost_after_frames must be at least 1");
  if (!(options_.corner_noise_frames >= 1)) throw ArError("corner_noise_frames must be at least 1");
  auto fresh = [&] {
    RigState s;
    s.filter = PoseFilter(options_.position_filter, options_.rotation_filter);
    s.motion = MotionModelFilter(options_.motion_filter);
    return s;
  };
  for (const auto& d : rig_.devices) devices_.emplace(d.name, fresh());
  world_ = fresh();
}

namespace {

/// The pose at time t on the constant-velocity path through two earlier ones.
Eigen::Isometry3d extrapolate(const std::pair<double, Eigen::Isometry3d>& a, const std::pair<double, Eigen::Isometry3d>& b,
                              double t) {
  const double dt = b.first - a.first;
  if (!(dt > 0)) return b.second;
  const double s = (t - b.first) / dt;
  const Eigen::AngleAxisd turn(b.second.linear() * a.second.linear().transpose());
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = Eigen::AngleAxisd(s * turn.angle(), turn.axis()).toRotationMatrix() * b.second.linear();
  out.translation() = b.second.translation() + s * (b.second.translation() - a.second.translation());
  return out;
}

}  // namespace

void RigTracker::search_missed(const cv::Mat& image, std::vector<TagDetection>& detections, double t) {
  for (const auto& d : rig_.devices) {
    const RigState& s = devices_.at(d.name);
    // Seen in the last frames (not lost), and none of its tags found now.
    if (s.phase != RigState::Phase::Tracked && s.phase != RigState::Phase::Missing) continue;
    if (!s.seen) continue;
    const bool any = std::any_of(detections.begin(), detections.end(), [&](const TagDetection& det) {
      return std::any_of(d.tags.begin(), d.tags.end(), [&](const RigTag& tag) { return tag.id == det.id; });
    });
    if (any) continue;
    const Eigen::Isometry3d predicted = s.seen_before ? extrapolate(*s.seen_before, *s.seen, t) : s.seen->second;
    const auto window = predicted_tag_window(d.tags, camera_, predicted);
    if (!window) continue;
    if (!search_detector_) {
      DetectorOptions o = detector_.options();
      o.quad_decimate = 1.0f;
      search_detector_.emplace(o);
    }
    for (const auto& found : search_tags(image, *window, d.tags, *search_detector_)) detections.push_back(found);
  }
  std::sort(detections.begin(), detections.end(), [](const TagDetection& a, const TagDetection& b) {
    return std::tie(a.id, a.center.x, a.center.y) < std::tie(b.id, b.center.x, b.center.y);
  });
}

std::optional<Eigen::Isometry3d> RigTracker::predict(const std::string& device, double t) const {
  if (!options_.filter || options_.filter_model != FilterModel::MotionModel) return std::nullopt;
  const RigState* s = nullptr;
  if (device == rig_.camera_device) {
    if (options_.static_camera) return std::nullopt;
    s = &world_;
  } else if (const auto it = devices_.find(device); it != devices_.end()) {
    s = &it->second;
  }
  if (!s || (s->phase != RigState::Phase::Tracked && s->phase != RigState::Phase::Missing)) return std::nullopt;
  return s->motion.predict(t);
}

TrackedFrame RigTracker::process(const cv::Mat& image, int64_t index, double t) {
  if (image.cols != camera_.width || image.rows != camera_.height)
    throw ArError("frame " + std::to_string(index) + " is " + std::to_string(image.cols) + "x" +
                  std::to_string(image.rows) + ", the camera file says " + std::to_string(camera_.width) +
                  "x" + std::to_string(camera_.height) + " (calibrate at the size the camera delivers)");
  auto detections = detector_.detect(image);
  if (options_.search_missed) search_missed(image, detections, t);
  return process_detections(std::move(detections), index, t);
}

std::optional<TrackingEvent> RigTracker::update(const std::string& name, RigState& s, bool seen) {
  using P = RigState::Phase;
  if (seen) {
    std::optional<TrackingEvent> e;
    if (s.phase == P::Unseen) e = TrackingEvent{name, "acquired", 0};
    if (s.phase == P::Lost) {
      e = TrackingEvent{name, "regained", s.missed};
      s.filter.reset();  // the old pose says nothing about the new one
      s.motion.reset();
      s.seen_before.reset();  // its motion then says nothing about its motion now
    }
    s.phase = P::Tracked;
    s.missed = 0;
    return e;
  }
  if (s.phase == P::Tracked || s.phase == P::Missing) {
    ++s.missed;
    s.phase = P::Missing;
    if (s.missed >= options_.lost_after_frames) {
      s.phase = P::Lost;
      return TrackingEvent{name, "lost", s.missed};
    }
  } else if (s.phase == P::Lost) {
    ++s.missed;
  }
  return std::nullopt;
}

Eigen::Isometry3d RigTracker::smooth(RigState& s, const Eigen::Isometry3d& raw, const Matrix6d& covariance, double t) {
  if (!options_.filter) return raw;
  if (options_.filter_model == FilterModel::OneEuro) return s.filter.filter(raw, t);
  return s.motion.filter(raw, covariance, t);
}

Matrix6d RigTracker::camera_covariance(RigState& s, const RigPose& pose) {
  const double keep = 1.0 - 1.0 / options_.corner_noise_frames;
  s.noise_chi2 = keep * s.noise_chi2 + pose.information.chi2;
  s.noise_dof = keep * s.noise_dof + pose.information.dof;
  const double sigma2 = s.noise_dof > 0 ? s.noise_chi2 / s.noise_dof : 0.0;
  // The information is positive definite whenever the pose is determined
  // (a tag's four corners fix six parameters); a near-singular one (a tag
  // seen edge on) gives a large covariance, which is what it is.
  const Eigen::LDLT<Matrix6d> ldlt(pose.information.information);
  Matrix6d covariance = sigma2 * ldlt.solve(Matrix6d::Identity());
  if (!covariance.allFinite() || ldlt.info() != Eigen::Success) covariance = Matrix6d::Identity();
  return 0.5 * (covariance + covariance.transpose());
}

std::optional<RigPose> RigTracker::estimate(RigState& s, const std::vector<RigTag>& tags,
                                            const std::vector<TagDetection>& detections, double t) {
  auto pose = estimate_rig_pose(tags, detections, camera_, options_.pose, s.last_camera_from_rig);
  s.last_camera_from_rig = pose ? std::optional(pose->camera_from_rig) : std::nullopt;
  if (pose) {
    s.seen_before = s.seen;
    s.seen = std::pair{t, pose->camera_from_rig};
  }
  return pose;
}

TrackedFrame RigTracker::process_detections(std::vector<TagDetection> detections, int64_t index, double t) {
  TrackedFrame out;
  out.index = index;
  out.t = t;
  out.detections = std::move(detections);

  const auto world = estimate(world_, rig_.world, out.detections, t);
  out.world_visible = world.has_value();
  if (auto e = update(rig_.camera_device, world_, world.has_value())) out.events.push_back(*e);
  if (world && options_.static_camera) {
    // The mean over the views with the most tags; quaternions summed on one hemisphere.
    const Eigen::Isometry3d raw = world->camera_from_rig.inverse();
    if (world->tags.size() > static_tags_) {
      static_tags_ = world->tags.size();
      static_count_ = 0;
      static_position_sum_.setZero();
      static_rotation_sum_.setZero();
      static_covariance_sum_.setZero();
    }
    const Matrix6d covariance = covariance_of_inverse(camera_covariance(world_, *world), world->camera_from_rig);
    if (world->tags.size() == static_tags_) {
      static_covariance_sum_ += covariance;
      Eigen::Quaterniond q(raw.rotation());
      Eigen::Vector4d v(q.w(), q.x(), q.y(), q.z());
      if (static_count_ > 0 && v.dot(static_rotation_sum_) < 0) v = -v;
      static_rotation_sum_ += v;
      static_position_sum_ += raw.translation();
      ++static_count_;
      const Eigen::Vector4d m = static_rotation_sum_.normalized();
      Eigen::Isometry3d mean = Eigen::Isometry3d::Identity();
      mean.linear() = Eigen::Quaterniond(m[0], m[1], m[2], m[3]).toRotationMatrix();
      mean.translation() = static_position_sum_ / static_cast<double>(static_count_);
      held_world_from_camera_ = mean;
      held_raw_ = mean;
      held_covariance_ = static_covariance_sum_ / static_cast<double>(static_count_);
    }
    out.world_from_camera = held_world_from_camera_;
    out.raw_world_from_camera = held_raw_;
    out.camera_covariance = held_covariance_;
  } else if (world) {
    const Eigen::Isometry3d raw = world->camera_from_rig.inverse();
    out.raw_world_from_camera = raw;
    out.camera_covariance = covariance_of_inverse(camera_covariance(world_, *world), world->camera_from_rig);
    out.world_from_camera = smooth(world_, raw, out.camera_covariance, t);
    held_world_from_camera_ = out.world_from_camera;
    held_raw_ = raw;
  } else if (options_.static_camera && held_world_from_camera_) {
    out.world_from_camera = held_world_from_camera_;
    out.raw_world_from_camera = held_raw_;
    out.camera_covariance = held_covariance_;
  }

  for (const auto& d : rig_.devices) {
    RigState& s = devices_.at(d.name);
    std::optional<RigPose> p;
    if (out.world_from_camera) p = estimate(s, d.tags, out.detections, t);
    else s.last_camera_from_rig.reset();
    if (auto e = update(d.name, s, p.has_value())) out.events.push_back(*e);
    if (!p) continue;
    DeviceTrack track;
    track.device = d.name;
    // The device's own filter smooths its raw world pose. (Smoothing the
    // filtered camera pose times the device's would make a device at rest
    // follow the camera filter's lag whenever the head turns: 2-3 cm.)
    track.raw_world_from_device = *out.raw_world_from_camera * p->camera_from_rig;
    track.covariance = world_covariance_of_object(camera_covariance(s, *p), *out.raw_world_from_camera,
                                                  out.camera_covariance, p->camera_from_rig);
    track.world_from_device = smooth(s, track.raw_world_from_device, track.covariance, t);
    track.tags = p->tags;
    track.rms_px = p->rms_px;
    if (d.button_tag) {
      bool seen = false;
      for (const auto& det : out.detections) seen = seen || det.id == *d.button_tag;
      track.button = seen != d.button_when_hidden;
    }
    out.devices.push_back(std::move(track));
  }
  return out;
}

}  // namespace c3d::ar
