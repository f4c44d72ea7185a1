#pragma once
// The closed loops on continuous motion: a script in which the pen and the
// PIP (and, for a head camera, the camera) keep moving, sinusoidally and in
// fast strokes, with rests between; frames drawn by warping the tags'
// bitmaps into an ideal pinhole image per sub-frame of the exposure and
// averaging them (motion blur as a real shutter makes it), then through a
// webcam's lens, blur, seeded noise and JPEG (webcam_effects.h); a hand that
// covers the pen for a moment. The runtime tracks the frames; each device's
// raw, filtered and journaled poses are compared with the script's at each
// frame's time, at rest and in motion.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Cholesky>
#include <opencv2/imgproc.hpp>

#include "ar_test_support.h"
#include "c3d/ar_runtime/ar_session.h"
#include "c3d/ar_runtime/webcam_effects.h"

namespace c3d::ar::test {

/// A 720p webcam with the barrel distortion of a cheap lens (as test_ar_closed_loop_webcam's).
inline CameraModel motion_loop_webcam() {
  CameraModel c = CameraModel::pinhole(1280, 720, 915, 913, 643.1, 357.2);
  c.distortion = {-0.10, 0.07, 0.0008, -0.0006, 0.0};
  return c;
}

enum class MotionPhase { Rest, Sine, Strokes };

/// One segment of the script: from `start` for `duration` seconds.
struct MotionSegment {
  MotionPhase phase;
  double start, duration;
};

/// Where everything is at time t. The pen is held pointing away from the
/// camera, its tip 0.5 m from it, tilted 20 degrees down; the PIP faces the
/// camera at 45 degrees. In a Sine segment the pen moves on a Lissajous path
/// (amplitudes 4, 3, 1.5 cm; 0.5 to 1.2 Hz: 5-30 cm/s) and wobbles by
/// 8 degrees, the PIP and the head camera sway by 2-3 cm; in a Strokes
/// segment the pen is swept left and right at 0.25 m/s (18 cm strokes,
/// reversing in 0.1 s).
class MotionScript {
 public:
  /// pen_yaw: the pen turned about the vertical from pointing straight
  /// away (radians): at 0 the camera sees its cube's back tag alone.
  MotionScript(std::vector<MotionSegment> segments, bool moving_camera, std::optional<std::pair<double, double>> hidden,
               double pen_yaw = 0)
      : segments_(std::move(segments)), moving_camera_(moving_camera), hidden_(hidden), yaw_(pen_yaw) {}

  double end_time() const { return segments_.back().start + segments_.back().duration; }
  MotionPhase phase(double t) const {
    for (const auto& s : segments_)
      if (t >= s.start && t < s.start + s.duration) return s.phase;
    return MotionPhase::Rest;
  }
  /// The hand covers the pen in [first, second).
  bool pen_hidden(double t) const { return hidden_ && t >= hidden_->first && t < hidden_->second; }

  Eigen::Isometry3d world_from_camera(double t) const {
    Vec3 eye(-0.04, -0.66, 0.5);
    if (moving_camera_) eye += Vec3(0.02 * std::sin(2 * M_PI * 0.4 * sine_time(t)), 0.015 * std::sin(2 * M_PI * 0.3 * sine_time(t)),
                                    0.01 * std::sin(2 * M_PI * 0.5 * sine_time(t)));
    return camera_looking_at(eye, {-0.1, -0.2, 0.06}, Vec3::UnitZ());
  }

  std::map<std::string, Eigen::Isometry3d> poses(double t) const {
    const double s = sine_time(t), k = stroke_offset(t);
    Eigen::Isometry3d pen = Eigen::Isometry3d::Identity();
    pen.translation() = Vec3(-0.1, -0.2, 0.06) +
                        Vec3(0.04 * std::sin(2 * M_PI * 0.7 * s) + k, 0.03 * std::sin(2 * M_PI * 0.5 * s + 1.0),
                             0.015 * std::sin(2 * M_PI * 1.2 * s));
    pen.linear() = (Eigen::AngleAxisd(M_PI / 2 + yaw_ + 0.14 * std::sin(2 * M_PI * 0.4 * s), Vec3::UnitZ()) *
                    Eigen::AngleAxisd(20 * M_PI / 180, Vec3::UnitY()))
                       .toRotationMatrix();
    Eigen::Isometry3d pip = Eigen::Isometry3d::Identity();
    pip.translation() = Vec3(0.16, -0.3, 0.1) + Vec3(0.03 * std::sin(2 * M_PI * 0.3 * s), 0, 0.02 * std::sin(2 * M_PI * 0.45 * s));
    pip.linear() = (Eigen::AngleAxisd(-0.35, Vec3::UnitZ()) * Eigen::AngleAxisd(45 * M_PI / 180, Vec3::UnitX())).toRotationMatrix();
    return {{"pen0", pen}, {"pip0", pip}};
  }

 private:
  /// Time spent in Sine segments up to t: the sinusoids pause while resting.
  double sine_time(double t) const {
    double s = 0;
    for (const auto& g : segments_)
      if (g.phase == MotionPhase::Sine) s += std::clamp(t - g.start, 0.0, g.duration);
    return s;
  }
  /// The pen's sideways offset from the strokes: 0 outside them, a smoothed
  /// triangle wave of 0.25 m/s and 18 cm peak to peak within them.
  double stroke_offset(double t) const {
    for (const auto& g : segments_) {
      if (g.phase != MotionPhase::Strokes || t < g.start || t >= g.start + g.duration) continue;
      const double speed = 0.25, half = 0.09, reversal = 0.1;  // reversal: seconds to turn round
      const double period = 4 * half / speed;
      auto triangle = [&](double u) {  // starts at 0, +half at period/4
        const double x = std::fmod(u, period);
        if (x < period / 4) return speed * x;
        if (x < 3 * period / 4) return 2 * half - speed * x;
        return speed * x - 4 * half;
      };
      // A moving average over the reversal time rounds the corners (a hand
      // decelerates at 2.5 m/s^2); starts and ends at rest.
      const int n = 20;
      double sum = 0;
      for (int i = 0; i < n; ++i) {
        const double u = t - g.start - reversal * (i + 0.5) / n;
        const double envelope = std::clamp(std::min(u, g.duration - reversal - u) / 0.2, 0.0, 1.0);
        sum += u < 0 ? 0.0 : envelope * triangle(u);
      }
      return sum / n;
    }
    return 0;
  }

  std::vector<MotionSegment> segments_;
  bool moving_camera_;
  std::optional<std::pair<double, double>> hidden_;
  double yaw_;
};

struct MotionLoopOptions {
  double fps = 30;
  double exposure_frames = 0.5;  // the shutter is open for this part of a frame
  int sub_frames = 5;            // exposure samples averaged (1: no motion blur)
  int supersample = 2;
  WebcamEffects effects{0.7, 2.0, 85, 1};
  CameraModel camera = motion_loop_webcam();  // the real camera (its lens)
};

/// Frame i of the script as the webcam films it (BGR).
class MotionFilm {
 public:
  MotionFilm(const Rig& rig, const MotionScript& script, MotionLoopOptions options = {})
      : script_(script), options_(options), scene_(rig), real_(options.camera),
        ideal_(WebcamSimulator::ideal_for(real_)), webcam_(real_, ideal_, options.effects) {}

  const CameraModel& camera() const { return real_; }

  cv::Mat frame(int64_t index) {
    const double t = static_cast<double>(index) / options_.fps;
    cv::Mat sum;
    // A frame whose exposure lies within a rest has nothing to blur.
    const double half = 0.5 * options_.exposure_frames / options_.fps;
    const bool still = script_.phase(t - half) == MotionPhase::Rest && script_.phase(t + half) == MotionPhase::Rest;
    const int n = still ? 1 : std::max(1, options_.sub_frames);
    for (int k = 0; k < n; ++k) {
      const double u = n == 1 ? t : t + options_.exposure_frames / options_.fps * ((k + 0.5) / n - 0.5);
      auto quads = scene_.quads(script_.poses(u));
      if (script_.pen_hidden(u)) quads.push_back(hand(u));
      PaintOptions po;
      po.supersample = options_.supersample;
      const cv::Mat image = paint_quads(ideal_, script_.world_from_camera(u).inverse(), quads, po);
      if (sum.empty()) sum = cv::Mat::zeros(image.size(), CV_32FC3);
      cv::accumulate(image, sum);
    }
    cv::Mat ideal;
    sum.convertTo(ideal, CV_8UC3, 1.0 / n);
    return webcam_.apply(ideal, index);
  }

 private:
  /// A hand-sized skin-coloured patch between the camera and the pen's cube.
  TexturedQuad hand(double t) const {
    const Eigen::Isometry3d pen = script_.poses(t).at("pen0");
    const Vec3 cube = pen * Vec3(-0.11, 0, 0);
    const Eigen::Isometry3d camera = script_.world_from_camera(t);
    const Vec3 eye = camera.translation();
    const Vec3 centre = cube + 0.3 * (eye - cube);
    const Vec3 right = camera.linear().col(0), down = camera.linear().col(1);
    const double h = 0.06;
    TexturedQuad q;
    q.texture = cv::Mat(4, 4, CV_8UC3, cv::Scalar(120, 150, 200));
    q.corners = {centre - h * right - h * down, centre + h * right - h * down, centre + h * right + h * down,
                 centre - h * right + h * down};
    return q;
  }

  MotionScript script_;
  MotionLoopOptions options_;
  TagScene scene_;
  CameraModel real_, ideal_;
  WebcamSimulator webcam_;
};

/// Errors of one device in one phase (millimetres, degrees).
struct PhaseErrors {
  std::vector<double> raw_mm, filtered_mm, journaled_mm, raw_deg, journaled_deg;
  /// The raw position's normalised error e^T C^-1 e (C: the tracker's
  /// position covariance): 3 on average for a right covariance.
  std::vector<double> raw_nees;
  int in_view = 0, tracked = 0;
};

inline double median_of(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

inline double mean_of(const std::vector<double>& v) {
  double sum = 0;
  for (double x : v) sum += x;
  return v.empty() ? 0 : sum / static_cast<double>(v.size());
}

/// The spread about the mean (RMS, millimetres) of positions over frames at rest.
inline double jitter_mm(const std::vector<Vec3>& p) {
  if (p.size() < 2) return 0;
  Vec3 mean = Vec3::Zero();
  for (const auto& x : p) mean += x;
  mean /= static_cast<double>(p.size());
  double sum = 0;
  for (const auto& x : p) sum += (x - mean).squaredNorm();
  return 1000 * std::sqrt(sum / static_cast<double>(p.size()));
}

struct MotionLoopResult {
  // device -> phase -> errors; "rest" counts frames after 0.3 s of rest.
  std::map<std::string, std::map<std::string, PhaseErrors>> errors;
  // device -> raw and journaled positions in the rest windows, for jitter.
  std::map<std::string, std::vector<std::vector<Vec3>>> rest_raw, rest_journaled;
  double worst_journaled_after_hidden_mm = 0;  // the pen's samples from the hand's arrival to 1 s after it left
  int frames = 0;
  std::vector<journal::Record> journaled;
};

inline const char* phase_name(MotionPhase p) {
  return p == MotionPhase::Rest ? "rest" : p == MotionPhase::Sine ? "sine" : "strokes";
}

/// Tracks the film with `tracker` and compares every device (and the
/// camera device, for a moving camera) with the script.
inline MotionLoopResult run_motion_loop(const Rig& rig, const MotionScript& script, MotionFilm& film, RigTracker& tracker,
                                        double fps, std::optional<std::pair<double, double>> hidden) {
  MotionLoopResult out;
  Construction construction;
  ArSession ar(tracker, construction, [&](const journal::Record& r) { out.journaled.push_back(r); });
  const int frames = static_cast<int>(script.end_time() * fps);
  out.frames = frames;
  std::map<std::string, double> rest_since;
  std::map<std::string, bool> in_rest_window;
  for (int i = 0; i < frames; ++i) {
    const double t = i / fps;
    const std::size_t before = out.journaled.size();
    const auto outcome = ar.process_frame(Frame{film.frame(i), t, i});
    std::map<std::string, journal::Sample> samples;
    for (std::size_t k = before; k < out.journaled.size(); ++k)
      if (const auto* s = std::get_if<journal::Sample>(&out.journaled[k])) samples[s->device] = *s;
    auto truth = script.poses(t);
    // The camera device's truth: the HMD convention of the journal (session.md).
    Eigen::Isometry3d hmd = script.world_from_camera(t);
    hmd.linear() = hmd.linear() * Eigen::Vector3d(1, -1, -1).asDiagonal();
    truth[rig.camera_device] = hmd;
    const MotionPhase phase = script.phase(t);
    for (const auto& [device, pose] : truth) {
      const bool is_camera = device == rig.camera_device;
      // At rest: the script's phase is Rest (the camera sways with the Sine segments too).
      const bool resting = phase == MotionPhase::Rest;
      if (!resting) rest_since.erase(device);
      else if (!rest_since.count(device)) rest_since[device] = t;
      const bool settled = resting && t - rest_since[device] >= 0.3 - 1e-9;
      const std::string label = settled ? "rest" : resting ? "settling" : phase_name(phase);
      PhaseErrors& e = out.errors[device][label];
      const bool hidden_now = device == "pen0" && script.pen_hidden(t);
      if (!hidden_now) ++e.in_view;
      std::optional<Eigen::Isometry3d> raw, filtered;
      Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
      if (is_camera) {
        if (outcome.tracked.world_visible && outcome.tracked.raw_world_from_camera) {
          Eigen::Isometry3d r = *outcome.tracked.raw_world_from_camera;
          r.linear() = r.linear() * Eigen::Vector3d(1, -1, -1).asDiagonal();
          raw = r;
          covariance = outcome.tracked.camera_covariance.topLeftCorner<3, 3>();
        }
      } else {
        for (const auto& d : outcome.tracked.devices)
          if (d.device == device) {
            raw = d.raw_world_from_device;
            filtered = d.world_from_device;
            covariance = d.covariance.topLeftCorner<3, 3>();
          }
      }
      if (raw && !hidden_now) ++e.tracked;
      if (raw && covariance.determinant() > 0) {
        const Vec3 error = raw->translation() - pose.translation();
        e.raw_nees.push_back(error.dot(covariance.ldlt().solve(error)));
      }
      if (raw) {
        e.raw_mm.push_back(1000 * (raw->translation() - pose.translation()).norm());
        e.raw_deg.push_back(angle_deg(raw->linear(), pose.linear()));
      }
      if (filtered) e.filtered_mm.push_back(1000 * (filtered->translation() - pose.translation()).norm());
      const auto s = samples.find(device);
      if (s != samples.end()) {
        const Eigen::Quaterniond q(s->second.rot[0], s->second.rot[1], s->second.rot[2], s->second.rot[3]);
        const double mm = 1000 * (s->second.pos - pose.translation()).norm();
        e.journaled_mm.push_back(mm);
        e.journaled_deg.push_back(angle_deg(q.toRotationMatrix(), pose.linear()));
        if (device == "pen0" && hidden && t >= hidden->first && t < hidden->second + 1.0)
          out.worst_journaled_after_hidden_mm = std::max(out.worst_journaled_after_hidden_mm, mm);
      }
      // Rest windows: the positions, raw and journaled, while settled.
      if (settled && !in_rest_window[device]) {
        out.rest_raw[device].emplace_back();
        out.rest_journaled[device].emplace_back();
      }
      in_rest_window[device] = settled;
      if (settled) {
        if (raw) out.rest_raw[device].back().push_back(raw->translation());
        if (s != samples.end()) out.rest_journaled[device].back().push_back(s->second.pos);
      }
    }
  }
  return out;
}

/// The pooled jitter (RMS about each window's mean) of a device's rest windows.
inline double pooled_jitter_mm(const std::vector<std::vector<Vec3>>& windows) {
  double sum = 0;
  std::size_t n = 0;
  for (const auto& w : windows) {
    const double j = jitter_mm(w);
    sum += j * j * static_cast<double>(w.size());
    n += w.size();
  }
  return n ? std::sqrt(sum / static_cast<double>(n)) : 0;
}

inline void print_motion_loop(const char* name, const MotionLoopResult& r) {
  for (const auto& [device, phases] : r.errors) {
    for (const auto& [phase, e] : phases) {
      if (phase == "settling") continue;
      std::printf("%s %s %-7s: tracked %d/%d; raw median %.3f p95 %.3f mm (%.3f deg); filtered median %.3f p95 %.3f; "
                  "journaled median %.3f p95 %.3f max %.3f mm (%.3f deg)\n",
                  name, device.c_str(), phase.c_str(), e.tracked, e.in_view, median_of(e.raw_mm), p95(e.raw_mm),
                  median_of(e.raw_deg), median_of(e.filtered_mm), p95(e.filtered_mm), median_of(e.journaled_mm),
                  p95(e.journaled_mm), max_of(e.journaled_mm), median_of(e.journaled_deg));
      std::printf("%s %s %-7s: raw normalised error squared mean %.2f median %.2f (3 and 2.37 for a right covariance)\n",
                  name, device.c_str(), phase.c_str(), mean_of(e.raw_nees), median_of(e.raw_nees));
    }
    if (r.rest_raw.count(device))
      std::printf("%s %s jitter at rest: raw %.4f mm, journaled %.4f mm\n", name, device.c_str(),
                  pooled_jitter_mm(r.rest_raw.at(device)), pooled_jitter_mm(r.rest_journaled.at(device)));
  }
  std::printf("%s pen worst journaled sample around the hand: %.3f mm\n", name, r.worst_journaled_after_hidden_mm);
}

}  // namespace c3d::ar::test
