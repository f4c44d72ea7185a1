// The search for a missed device (tag_search.h): a pen tag too small for the
// full-frame detection (decimated by 2) is found again in the window its
// predicted pose gives, at full resolution, confirmed by its code; the
// tracker keeps the pen; a window elsewhere, or other ids, find nothing.
#include "ar_test_support.h"
#include "c3d/ar_runtime/rig_tracker.h"
#include "c3d/ar_runtime/tag_scene.h"
#include "c3d/ar_runtime/tag_search.h"

namespace c3d::ar {
namespace {

using test::pose;

/// The example rig from `distance` times 0.57 m: at 1.4 the pen's 4 cm tag
/// is some 17 px across, below what the decimated detection finds.
struct FarScene {
  Rig rig = test::example_rig();
  CameraModel camera = test::test_camera();
  TagScene scene{rig};
  Eigen::Isometry3d world_from_camera;
  explicit FarScene(double distance)
      : world_from_camera(camera_looking_at(Vec3(0.0, -0.35, 0.45) * distance / 0.57, {0.0, 0.0, 0.0})) {}
  Eigen::Isometry3d world_from_pen(double x) const { return pose({x, -0.02, 0.08}, 0); }
  cv::Mat frame(double x) const {
    return test::paint_rig(scene, camera, world_from_camera, {{"pen0", world_from_pen(x)}, {"pip0", pose({0.0, -0.12, 0.03}, 0)}});
  }
  const std::vector<RigTag>& pen_tags() const { return rig.devices[0].tags; }
};

int count_id(const std::vector<TagDetection>& d, int id) {
  return static_cast<int>(std::count_if(d.begin(), d.end(), [&](const TagDetection& t) { return t.id == id; }));
}

TEST(ArTagSearch, FindsASmallTagTheDecimatedDetectionMisses) {
  const FarScene s(1.4);
  const cv::Mat f = s.frame(0.02);
  TagDetector decimated;
  ASSERT_EQ(count_id(decimated.detect(f), 10), 0);  // what the search is for
  const Eigen::Isometry3d camera_from_pen = s.world_from_camera.inverse() * s.world_from_pen(0.02);
  const auto window = predicted_tag_window(s.pen_tags(), s.camera, camera_from_pen);
  ASSERT_TRUE(window.has_value());
  DetectorOptions o;
  o.quad_decimate = 1;
  TagDetector full(o);
  const auto found = search_tags(f, *window, s.pen_tags(), full);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].id, 10);
  // In the whole image's pixels, where the pen's pose projects its corners.
  const auto corners = s.pen_tags()[0].corners();
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector3d P = camera_from_pen * corners[k];
    const cv::Point2d expected(s.camera.fx * P.x() / P.z() + s.camera.cx, s.camera.fy * P.y() / P.z() + s.camera.cy);
    EXPECT_LT(cv::norm(found[0].corners[k] - expected), 0.5) << k;
  }
  // Another device's ids in the same window: nothing (the code decides).
  EXPECT_TRUE(search_tags(f, *window, s.rig.devices[1].tags, full).empty());
  // A window predicted 15 cm away: nothing.
  const auto elsewhere = predicted_tag_window(s.pen_tags(), s.camera, s.world_from_camera.inverse() * s.world_from_pen(-0.15));
  ASSERT_TRUE(elsewhere.has_value());
  EXPECT_TRUE(search_tags(f, *elsewhere, s.pen_tags(), full).empty());
}

TEST(ArTagSearch, NoWindowForTagsOutOfViewOrFacingAway) {
  const FarScene s(1.0);
  Eigen::Isometry3d behind = Eigen::Isometry3d::Identity();
  behind.translation() = Eigen::Vector3d(0, 0, -0.5);
  EXPECT_FALSE(predicted_tag_window(s.pen_tags(), s.camera, behind).has_value());
  // Facing away from the camera (the tag's back).
  Eigen::Isometry3d away = Eigen::Isometry3d::Identity();
  away.translation() = Eigen::Vector3d(0.07, 0, 0.5);
  EXPECT_FALSE(predicted_tag_window(s.pen_tags(), s.camera, away).has_value());
}

TEST(ArTagSearch, TheTrackerKeepsAPenMovingAwayBeyondTheDecimatedDetection) {
  // The pen seen at 1.0 m, then the camera backs off to 1.4 m in small
  // steps: the decimated detection loses the pen's tag, the search keeps it.
  // A table camera: the board's pose is held.
  auto track = [](bool search) {
    TrackerOptions o;
    o.static_camera = true;
    o.search_missed = search;
    const FarScene near(1.0);
    RigTracker tracker(near.rig, near.camera, o);
    int tracked = 0;
    double worst_mm = 0;
    for (int i = 0; i < 12; ++i) {
      // The pen moves away from the camera, 1.0 to 1.4 times the distance.
      const double d = 1.0 + 0.4 * std::min(1.0, i / 8.0);
      const FarScene s(d);
      // Keep the camera fixed: move the pen instead, by the same factor along the view.
      const Vec3 eye = near.world_from_camera.translation();
      const Eigen::Isometry3d pen = s.world_from_pen(0.02);
      Eigen::Isometry3d moved = pen;
      moved.translation() = eye + d * (pen.translation() - eye);
      const cv::Mat f = test::paint_rig(near.scene, near.camera, near.world_from_camera,
                                        {{"pen0", moved}, {"pip0", pose({0.0, -0.12, 0.03}, 0)}});
      const auto out = tracker.process(f, i, i / 30.0);
      for (const auto& dev : out.devices)
        if (dev.device == "pen0") {
          ++tracked;
          worst_mm = std::max(worst_mm, 1000 * (dev.raw_world_from_device.translation() - moved.translation()).norm());
        }
    }
    return std::pair{tracked, worst_mm};
  };
  const auto [with, with_mm] = track(true);
  const auto [without, without_mm] = track(false);
  std::printf("pen moving away: tracked %d of 12 frames with the search (worst %.2f mm), %d without (worst %.2f mm)\n",
              with, with_mm, without, without_mm);
  // The search keeps the pen for frames the decimated detection loses it
  // in (measured: 10 of 12 against 8). A pose from a tag under 20 px across
  // at 0.8 m is poor in depth however it was found (measured: 27 mm worst,
  // with and without the search, in the frames the decimated detection
  // still finds): the search keeps a device, it cannot make a small tag accurate.
  EXPECT_GT(with, without);
  EXPECT_LT(with_mm, 40.0);
}

}  // namespace
}  // namespace c3d::ar
