// Where the detector puts a tag's corners when the tag is blurred by its
// motion during the exposure (the continuous-motion loop's fast strokes):
// against the corners of the tag at mid-exposure, projected through the
// lens. This is the pen's error budget in a stroke: the corners' error
// along the blur and across it, and the apparent width along the blur.
#include <cmath>
#include <cstdio>
#include <map>

#include <opencv2/calib3d.hpp>

#include "motion_loop_support.h"

namespace c3d::ar {
namespace {

using test::MotionPhase;

struct CornerErrors {
  std::vector<double> along, across, width;  // pixels: signed along/across the blur, width along it
  std::vector<double> blur;                  // pixels the tag's centre moves during the exposure
  std::vector<double> size;                  // the tag's width along the blur (pixels)
};

std::vector<cv::Point2d> projected(const CameraModel& camera, const Eigen::Isometry3d& camera_from_owner,
                                   const std::array<Vec3, 4>& corners) {
  std::vector<cv::Point3d> object;
  for (const auto& c : corners) {
    const Vec3 p = camera_from_owner * c;
    object.emplace_back(p.x(), p.y(), p.z());
  }
  std::vector<cv::Point2d> image;
  cv::projectPoints(object, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), camera.camera_matrix(), camera.distortion_mat(),
                    image);
  return image;
}

/// The errors of tag `id` of the pen (the one the camera faces: the cube's back tag).
CornerErrors measure(const test::MotionLoopOptions& options, int id) {
  const Rig rig = read_rig_file(std::string(C3D_SOURCE_DIR) + "/recordings/ar/closed_loop_rig.json");
  const test::MotionScript script({{MotionPhase::Rest, 0.0, 0.3}, {MotionPhase::Strokes, 0.3, 1.5}}, false, std::nullopt);
  test::MotionFilm film(rig, script, options);
  TagDetector detector;
  const RigDevice& pen = *rig.device("pen0");
  CornerErrors out;
  const double exposure = options.exposure_frames / options.fps;
  for (int i = 0; i < static_cast<int>(script.end_time() * options.fps); ++i) {
    const double t = i / options.fps;
    if (script.phase(t) != MotionPhase::Strokes) continue;
    const auto detections = detector.detect(film.frame(i));
    const Eigen::Isometry3d camera_from_world = script.world_from_camera(t).inverse();
    for (const auto& tag : pen.tags) {
      if (tag.id != id) continue;
      const auto d = std::find_if(detections.begin(), detections.end(), [&](const TagDetection& x) { return x.id == tag.id; });
      if (d == detections.end()) continue;
      auto at = [&](double u) { return projected(film.camera(), camera_from_world * script.poses(u).at("pen0"), tag.corners()); };
      const auto truth = at(t), early = at(t - exposure / 2), late = at(t + exposure / 2);
      cv::Point2d motion(0, 0);
      for (int k = 0; k < 4; ++k) motion += (late[k] - early[k]) / 4.0;
      const double length = std::hypot(motion.x, motion.y);
      if (length < 1.0) continue;
      const cv::Point2d u = motion / length, n(-u.y, u.x);
      out.blur.push_back(length);
      double lo_true = 1e9, hi_true = -1e9, lo = 1e9, hi = -1e9;
      for (int k = 0; k < 4; ++k) {
        const cv::Point2d e = d->corners[k] - truth[k];
        out.along.push_back(e.dot(u));
        out.across.push_back(e.dot(n));
        lo_true = std::min(lo_true, truth[k].dot(u));
        hi_true = std::max(hi_true, truth[k].dot(u));
        lo = std::min(lo, d->corners[k].dot(u));
        hi = std::max(hi, d->corners[k].dot(u));
      }
      out.width.push_back((hi - lo) - (hi_true - lo_true));
      out.size.push_back(hi_true - lo_true);
    }
  }
  return out;
}

double mean_of(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0 : s / static_cast<double>(v.size());
}

double rms_of(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x * x;
  return v.empty() ? 0 : std::sqrt(s / static_cast<double>(v.size()));
}

TEST(ArBlurCorners, TheCornersOfATagBlurredByItsMotionStayAtItsMidExposurePosition) {
  // The back tag of the pen's cube faces the camera (id 14, about 72 px;
  // the top tag, id 10, is seen at a grazing angle: docs/ar.md).
  std::map<int, CornerErrors> sharp, blurred;
  for (const int id : {14})
    for (const int sub_frames : {1, 5}) {
      test::MotionLoopOptions options;
      options.sub_frames = sub_frames;
      const CornerErrors e = measure(options, id);
      if (e.width.size() < 5) continue;
      (sub_frames == 1 ? sharp : blurred)[id] = e;
      std::printf("blur corners: tag %d (%.0f px), %d sub-frames, blur median %.1f px max %.1f; corner error along the "
                  "blur mean %+.3f rms %.3f px, across mean %+.3f rms %.3f px; width along the blur mean %+.3f rms %.3f px\n",
                  id, test::median_of(e.size), sub_frames, test::median_of(e.blur), test::max_of(e.blur),
                  mean_of(e.along), rms_of(e.along), mean_of(e.across), rms_of(e.across), mean_of(e.width),
                  rms_of(e.width));
    }
  ASSERT_TRUE(blurred.count(14) && sharp.count(14));
  const CornerErrors& b = blurred.at(14);
  ASSERT_GT(b.width.size(), 30u);
  EXPECT_GT(test::median_of(b.blur), 5.0);  // the strokes blur the tag by several pixels
  // No bias: the edges sit where the tag was at mid-exposure.
  EXPECT_LT(std::abs(mean_of(b.along)), 0.15);
  EXPECT_LT(std::abs(mean_of(b.width)), 0.3);
  EXPECT_LT(rms_of(b.across), 0.1);
  // But noisier along the motion than without the blur (measured 0.40 against 0.25 px).
  EXPECT_GT(rms_of(b.along), 1.2 * rms_of(sharp.at(14).along));
  EXPECT_LT(rms_of(b.along), 0.6);
}

TEST(ArBlurCorners, TheErrorAlongTheMotionIsNotTheSensorsNoiseTheLensOrTheJpeg) {
  // Without motion blur the back tag's corners are 6 times further off
  // along the motion (the image's x) than across it. Switching off the lens
  // distortion, the sensor noise and the JPEG leaves that error as it is
  // (measured 0.253 px RMS as the loop films, 0.236 px with none of them;
  // across 0.044, 0.041): it is deterministic, a function of where the edges
  // fall on the pixel grid, which changes along the motion only (the painter's
  // 2x supersampling and the detector's edge fit), not noise that weights
  // could average. With the exposure's blur (5 sub-frames, no lens) 0.380 px.
  auto errors = [](bool effects) {
    test::MotionLoopOptions o;
    o.sub_frames = 1;
    if (!effects) {
      o.camera.distortion = {0, 0, 0, 0, 0};
      o.effects.noise_sigma = 0;
      o.effects.jpeg_quality = 0;
    }
    return measure(o, 14);
  };
  const CornerErrors loop = errors(true), clean = errors(false);
  ASSERT_GT(clean.along.size(), 60u);
  std::printf("blur corners, no blur: along rms %.3f px as filmed, %.3f without lens, noise and JPEG; across %.3f, %.3f\n",
              rms_of(loop.along), rms_of(clean.along), rms_of(loop.across), rms_of(clean.across));
  EXPECT_GT(rms_of(clean.along), 0.15);
  EXPECT_GT(rms_of(clean.along), 0.8 * rms_of(loop.along));
  EXPECT_LT(rms_of(clean.across), 0.1);
}

}  // namespace
}  // namespace c3d::ar
