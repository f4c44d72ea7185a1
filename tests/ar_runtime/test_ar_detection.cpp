// Tag detection on painted frames: ids, corner order and the half-pixel
// convention against the corners' exact projections (golden values computed
// from the camera model, sorted by id, with a tolerance).
#include <opencv2/calib3d.hpp>

#include "ar_test_support.h"
#include "c3d/ar_runtime/ar_error.h"
#include "c3d/ar_runtime/tag_detector.h"
#include "c3d/ar_runtime/tag_family.h"

namespace c3d::ar {
namespace {

using test::example_rig;
using test::pose;

cv::Point2d project(const CameraModel& cam, const Eigen::Isometry3d& camera_from_world, const Vec3& p) {
  const Vec3 c = camera_from_world * p;
  return {cam.fx * c.x() / c.z() + cam.cx, cam.fy * c.y() / c.z() + cam.cy};
}

TEST(ArDetection, CornersMatchProjectedCornersInOrderAtPixelCentres) {
  const Rig rig = example_rig();
  const TagScene scene(rig);
  const CameraModel cam = test::test_camera();
  const Eigen::Isometry3d world_from_camera = camera_looking_at({0.05, -0.4, 0.42}, {0, -0.04, 0});
  const std::map<std::string, Eigen::Isometry3d> devices{{"pen0", pose({-0.1, 0.16, 0.05}, 30)},
                                                         {"pip0", pose({0.05, -0.18, 0.02}, -10)}};
  const cv::Mat frame = test::paint_rig(scene, cam, world_from_camera, devices);
  TagDetector detector;
  const auto found = detector.detect(frame);
  std::vector<int> ids;
  for (const auto& d : found) ids.push_back(d.id);
  EXPECT_EQ(ids, (std::vector<int>{0, 1, 2, 3, 10, 30, 31}));
  const Eigen::Isometry3d camera_from_world = world_from_camera.inverse();
  double worst = 0;
  for (const auto& d : found) {
    const RigTag* tag = nullptr;
    Eigen::Isometry3d world_from_owner = Eigen::Isometry3d::Identity();
    for (const auto& t : rig.world)
      if (t.id == d.id) tag = &t;
    for (const auto& dev : rig.devices)
      for (const auto& t : dev.tags)
        if (t.id == d.id) {
          tag = &t;
          world_from_owner = devices.at(dev.name);
        }
    ASSERT_NE(tag, nullptr);
    const auto corners = tag->corners();
    for (int k = 0; k < 4; ++k) {
      const cv::Point2d expected = project(cam, camera_from_world, world_from_owner * corners[k]);
      worst = std::max(worst, cv::norm(d.corners[k] - expected));
    }
  }
  // Sub-pixel agreement; a wrong order would be off by tens of pixels, the
  // uncorrected half pixel by 0.7.
  EXPECT_LT(worst, 0.25);
}

TEST(ArDetection, ButtonMarkerAppearsOnlyWhenPressed) {
  const Rig rig = example_rig();
  const TagScene scene(rig);
  const CameraModel cam = test::test_camera();
  const auto world_from_camera = camera_looking_at({0, -0.3, 0.35}, {0, 0.05, 0});
  const std::map<std::string, Eigen::Isometry3d> devices{{"pen0", pose({0.0, 0.08, 0.03})}};
  TagDetector detector;
  auto has = [](const std::vector<TagDetection>& ds, int id) {
    for (const auto& d : ds)
      if (d.id == id) return true;
    return false;
  };
  EXPECT_FALSE(has(detector.detect(test::paint_rig(scene, cam, world_from_camera, devices)), 11));
  EXPECT_TRUE(has(detector.detect(test::paint_rig(scene, cam, world_from_camera, devices, {"pen0"})), 11));
}

TEST(ArDetection, DetectionJsonRoundTrips) {
  TagDetection d;
  d.id = 7;
  d.hamming = 1;
  d.decision_margin = 55.5;
  d.corners = {cv::Point2d(1.25, 2.5), cv::Point2d(10, 2), cv::Point2d(10, 12), cv::Point2d(1, 12.75)};
  const TagDetection r = TagDetection::from_json(d.to_json());
  EXPECT_EQ(r.id, 7);
  EXPECT_EQ(r.hamming, 1);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(r.corners[k], d.corners[k]);
  EXPECT_THROW(TagDetection::from_json(nlohmann::ordered_json::parse(R"({"id": 1, "corners": [[0, 0]]})")), ArError);
}

TEST(ArDetection, EmptyOrWrongTypeImagesAreErrorsNotSilence) {
  TagDetector detector;
  EXPECT_THROW(detector.detect(cv::Mat()), ArError);
  EXPECT_THROW(detector.detect(cv::Mat(10, 10, CV_32F)), ArError);
}

TEST(ArDetection, FamilyBitmapHasBlackBorderAndWhiteFrame) {
  TagFamily family("tag36h11");
  EXPECT_EQ(family.code_count(), 587);
  const cv::Mat b = family.bitmap(0);
  ASSERT_EQ(b.rows, 10);
  ASSERT_EQ(b.cols, 10);
  for (int i = 0; i < 10; ++i) {
    EXPECT_EQ(b.at<uint8_t>(0, i), 255);
    EXPECT_EQ(b.at<uint8_t>(i, 0), 255);
  }
  for (int i = 1; i < 9; ++i) {
    EXPECT_EQ(b.at<uint8_t>(1, i), 0);
    EXPECT_EQ(b.at<uint8_t>(8, i), 0);
  }
  EXPECT_THROW(family.bitmap(587), ArError);
  EXPECT_THROW(TagFamily("tag99h1"), ArError);
}

}  // namespace
}  // namespace c3d::ar
