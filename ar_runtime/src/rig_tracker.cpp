#include "c3d/ar_runtime/rig_tracker.h"

#include "c3d/ar_runtime/ar_error.h"

namespace c3d::ar {

RigTracker::RigTracker(Rig rig, CameraModel camera, TrackerOptions options)
    : rig_(std::move(rig)), camera_(camera), options_(options), detector_([&] {
        DetectorOptions d = options.detector;
        d.family = rig_.family;
        return d;
      }()) {
  if (options_.lost_after_frames < 1) throw ArError("lost_after_frames must be at least 1");
  for (const auto& d : rig_.devices)
    devices_.emplace(d.name, RigState{RigState::Phase::Unseen, 0,
                                      PoseFilter(options_.position_filter, options_.rotation_filter)});
  world_.filter = PoseFilter(options_.position_filter, options_.rotation_filter);
}

TrackedFrame RigTracker::process(const cv::Mat& image, int64_t index, double t) {
  if (image.cols != camera_.width || image.rows != camera_.height)
    throw ArError("frame " + std::to_string(index) + " is " + std::to_string(image.cols) + "x" +
                  std::to_string(image.rows) + ", the camera file says " + std::to_string(camera_.width) +
                  "x" + std::to_string(camera_.height) + " (calibrate at the size the camera delivers)");
  return process_detections(detector_.detect(image), index, t);
}

std::optional<TrackingEvent> RigTracker::update(const std::string& name, RigState& s, bool seen) {
  using P = RigState::Phase;
  if (seen) {
    std::optional<TrackingEvent> e;
    if (s.phase == P::Unseen) e = TrackingEvent{name, "acquired", 0};
    if (s.phase == P::Lost) {
      e = TrackingEvent{name, "regained", s.missed};
      s.filter.reset();  // the old pose says nothing about the new one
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

Eigen::Isometry3d RigTracker::smooth(RigState& s, const Eigen::Isometry3d& raw, double t) {
  return options_.filter ? s.filter.filter(raw, t) : raw;
}

std::optional<RigPose> RigTracker::estimate(RigState& s, const std::vector<RigTag>& tags,
                                            const std::vector<TagDetection>& detections) {
  auto pose = estimate_rig_pose(tags, detections, camera_, options_.pose, s.last_camera_from_rig);
  s.last_camera_from_rig = pose ? std::optional(pose->camera_from_rig) : std::nullopt;
  return pose;
}

TrackedFrame RigTracker::process_detections(std::vector<TagDetection> detections, int64_t index, double t) {
  TrackedFrame out;
  out.index = index;
  out.t = t;
  out.detections = std::move(detections);

  const auto world = estimate(world_, rig_.world, out.detections);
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
    }
    if (world->tags.size() == static_tags_) {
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
    }
    out.world_from_camera = held_world_from_camera_;
    out.raw_world_from_camera = held_raw_;
  } else if (world) {
    const Eigen::Isometry3d raw = world->camera_from_rig.inverse();
    out.raw_world_from_camera = raw;
    out.world_from_camera = smooth(world_, raw, t);
    held_world_from_camera_ = out.world_from_camera;
    held_raw_ = raw;
  } else if (options_.static_camera && held_world_from_camera_) {
    out.world_from_camera = held_world_from_camera_;
    out.raw_world_from_camera = held_raw_;
  }

  for (const auto& d : rig_.devices) {
    RigState& s = devices_.at(d.name);
    std::optional<RigPose> p;
    if (out.world_from_camera) p = estimate(s, d.tags, out.detections);
    else s.last_camera_from_rig.reset();
    if (auto e = update(d.name, s, p.has_value())) out.events.push_back(*e);
    if (!p) continue;
    DeviceTrack track;
    track.device = d.name;
    // The device's own filter smooths its raw world pose. (Smoothing the
    // filtered camera pose times the device's would make a device at rest
    // follow the camera filter's lag whenever the head turns: 2-3 cm.)
    track.raw_world_from_device = *out.raw_world_from_camera * p->camera_from_rig;
    track.world_from_device = smooth(s, track.raw_world_from_device, t);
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
