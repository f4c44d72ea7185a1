#include "c3d/ar_runtime/ar_session.h"

#include "c3d/ar_runtime/ar_error.h"
#include "c3d/ar_runtime/ar_records.h"
#include "c3d/core/state_hash.h"
#include "c3d/core/interaction/pose.h"

namespace c3d::ar {

journal::Sample device_sample(const std::string& device, const Eigen::Isometry3d& world_from_device, double t,
                              int64_t buttons) {
  journal::Sample s;
  s.t = t;
  s.device = device;
  s.pos = world_from_device.translation();
  Eigen::Quaterniond q(world_from_device.rotation());
  q.normalize();
  if (q.w() < 0) q.coeffs() = -q.coeffs();  // one sign for one rotation: deterministic records
  s.rot = {q.w(), q.x(), q.y(), q.z()};
  s.buttons = buttons;
  return s;
}

journal::Sample camera_sample(const std::string& device, const Eigen::Isometry3d& world_from_camera, double t) {
  // OpenCV camera (x right, y down, z forward) to the HMD's (x right, y up, looking along -z).
  Eigen::Isometry3d hmd = world_from_camera;
  hmd.linear() = world_from_camera.linear() * Eigen::Vector3d(1, -1, -1).asDiagonal();
  return device_sample(device, hmd, t);
}

namespace {

interaction::InteractionOptions after_given(interaction::InteractionOptions o, std::size_t given) {
  o.first_seq += static_cast<int64_t>(given);
  return o;
}

}  // namespace

ArSession::ArSession(RigTracker& tracker, Construction& construction, RecordSink sink, ArSessionOptions options)
    : tracker_(tracker),
      construction_(construction),
      sink_(std::move(sink)),
      options_(options),
      layer_(construction, after_given(options.interaction, options.given.size())) {
  int64_t seq = options_.interaction.first_seq;
  for (const auto& command : options_.given) {
    try {
      construction_.apply(nlohmann::json(command));
    } catch (const Error& e) {
      throw ArError("given command " + std::to_string(seq) + " " + command.dump() + ": " + e.what());
    }
    journal::CommandRecord r;
    r.seq = seq++;
    r.command = command;
    r.hash = state_hash(construction_);
    record(r);
  }
}

void ArSession::record(const journal::Record& r) {
  if (sink_) sink_(r);
}

void ArSession::journal_output(const interaction::LayerOutput& o) {
  for (const auto& c : o.commands) record(c);
  for (const auto& e : o.events) record(e);
}

void ArSession::feed(const journal::Sample& s, FrameOutcome& out) {
  record(s);
  auto o = layer_.feed(s);
  journal_output(o);
  out.samples.push_back(s);
  out.layer.append(std::move(o));
  last_[s.device] = s;
}

FrameOutcome ArSession::process_frame(const Frame& frame, const ButtonInput& buttons) {
  return finish(tracker_.process(frame.image, frame.index, frame.t), buttons);
}

FrameOutcome ArSession::process_detections(std::vector<TagDetection> detections, int64_t index, double t,
                                           const ButtonInput& buttons) {
  return finish(tracker_.process_detections(std::move(detections), index, t), buttons);
}

FrameOutcome ArSession::finish(TrackedFrame tracked, const ButtonInput& buttons) {
  FrameOutcome out;
  if (options_.journal_detections) record(frame_record(tracked));
  for (const auto& e : tracked.events) record(tracking_record(tracked, e));
  const double t = tracked.t;
  // A pen lost while pressed: release it where it was last seen.
  for (const auto& e : tracked.events) {
    if (e.state != "lost") continue;
    const auto it = last_.find(e.device);
    if (it == last_.end() || it->second.buttons == 0) continue;
    journal::Sample release = it->second;
    release.t = t;
    release.buttons = 0;
    feed(release, out);
  }
  if (tracked.world_from_camera && tracked.world_visible)
    feed(camera_sample(tracker_.rig().camera_device, *tracked.world_from_camera, t), out);
  for (const auto& d : tracked.devices) {
    int64_t b = 0;
    const auto name = interaction::parse_device_name(d.device);
    if (name && name->type == interaction::DeviceType::Pen) {
      if (d.button || (name->user == 0 && buttons.pressed())) b = 1;
    }
    feed(device_sample(d.device, d.world_from_device, t, b), out);
  }
  out.tracked = std::move(tracked);
  return out;
}

interaction::LayerOutput ArSession::process_key(const interaction::KeyEvent& key) {
  auto o = layer_.feed_key(key);
  // feed_key already fed its samples to the layer; journal them in order.
  for (const auto& s : o.samples) {
    record(s);
    last_[s.device] = s;
  }
  journal_output(o);
  return o;
}

}  // namespace c3d::ar
