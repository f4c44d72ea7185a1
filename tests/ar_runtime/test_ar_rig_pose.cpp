// Rig poses from painted frames: the whole board, partial views (tags cut
// off or covered), the pen and the PIP in the world frame.
#include <cstdio>
#include <limits>

#include "ar_test_support.h"
#include "c3d/ar_runtime/rig_pose.h"
#include "c3d/ar_runtime/rig_tracker.h"
#include "c3d/ar_runtime/tag_detector.h"
#include "c3d/core/seeded_random.h"

namespace c3d::ar {
namespace {

using test::example_rig;
using test::pose;

struct Views {
  Rig rig = example_rig();
  TagScene scene{rig};
  CameraModel cam = test::test_camera();
  TagDetector detector;
};

std::vector<TagDetection> without(std::vector<TagDetection> ds, const std::vector<int>& ids) {
  std::erase_if(ds, [&](const TagDetection& d) { return std::find(ids.begin(), ids.end(), d.id) != ids.end(); });
  return ds;
}

TEST(ArRigPose, WorldBoardPoseAtHalfAMetreWithinAMillimetre) {
  Views v;
  const auto world_from_camera = camera_looking_at({0.1, -0.35, 0.35}, {0, 0, 0});
  const auto ds = v.detector.detect(test::paint_rig(v.scene, v.cam, world_from_camera, {}));
  const auto p = estimate_rig_pose(v.rig.world, ds, v.cam);
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(p->tags, (std::vector<int>{0, 1, 2, 3}));
  const Eigen::Isometry3d got = p->camera_from_rig.inverse();
  EXPECT_LT((got.translation() - world_from_camera.translation()).norm(), 0.001);
  EXPECT_LT(test::angle_deg(got.linear(), world_from_camera.linear()), 0.1);
  EXPECT_LT(p->rms_px, 0.3);
}

TEST(ArRigPose, PartialViewsOfTheBoardGiveTheSamePose) {
  Views v;
  const auto world_from_camera = camera_looking_at({-0.05, -0.3, 0.4}, {0.02, 0.01, 0});
  const auto all = v.detector.detect(test::paint_rig(v.scene, v.cam, world_from_camera, {}));
  for (const auto& hidden : std::vector<std::vector<int>>{{0}, {1, 2}, {0, 1, 3}, {0, 2, 3}}) {
    const auto p = estimate_rig_pose(v.rig.world, without(all, hidden), v.cam);
    ASSERT_TRUE(p.has_value());
    EXPECT_EQ(p->tags.size(), 4 - hidden.size());
    const Eigen::Isometry3d got = p->camera_from_rig.inverse();
    // One 8 cm tag alone at half a metre: a few millimetres; more tags: better.
    EXPECT_LT((got.translation() - world_from_camera.translation()).norm(), hidden.size() == 3 ? 0.006 : 0.002)
        << "hidden " << hidden.size();
    EXPECT_LT(test::angle_deg(got.linear(), world_from_camera.linear()), hidden.size() == 3 ? 0.6 : 0.3);
  }
  EXPECT_FALSE(estimate_rig_pose(v.rig.world, without(all, {0, 1, 2, 3}), v.cam).has_value());
}

TEST(ArRigPose, BoardCutByTheImageEdgeStillGivesThePose) {
  Views v;
  // Looking past the board: tags 0 and 2 leave the image on the left.
  const auto world_from_camera = camera_looking_at({0.2, -0.3, 0.3}, {0.2, 0.05, 0});
  const auto ds = v.detector.detect(test::paint_rig(v.scene, v.cam, world_from_camera, {}));
  const auto p = estimate_rig_pose(v.rig.world, ds, v.cam);
  ASSERT_TRUE(p.has_value());
  EXPECT_LT(p->tags.size(), 4u);
  const Eigen::Isometry3d got = p->camera_from_rig.inverse();
  EXPECT_LT((got.translation() - world_from_camera.translation()).norm(), 0.004);
}

TEST(ArRigPose, ATagWithACornerOutsideTheImageIsNotUsed) {
  Views v;
  const auto world_from_camera = camera_looking_at({0.1, -0.35, 0.35}, {0, 0, 0});
  auto ds = v.detector.detect(test::paint_rig(v.scene, v.cam, world_from_camera, {}));
  // What the detector reports for a tag cut by the border: a corner
  // extrapolated beyond the image, off by pixels.
  for (auto& d : ds)
    if (d.id == 0) d.corners[2] = cv::Point2d(d.corners[2].x + 3, v.cam.height + 4.0);
  const auto p = estimate_rig_pose(v.rig.world, ds, v.cam);
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(p->tags, (std::vector<int>{1, 2, 3}));
  const Eigen::Isometry3d got = p->camera_from_rig.inverse();
  EXPECT_LT((got.translation() - world_from_camera.translation()).norm(), 0.001);
  // Without the border check the tag fits worst and is dropped as an outlier;
  // without that too, the bad corner spoils the whole board's fit (here
  // beyond max_rms_px: no pose at all).
  RigPoseOptions o;
  o.border_margin_px = -1e9;
  const auto dropped = estimate_rig_pose(v.rig.world, ds, v.cam, o);
  ASSERT_TRUE(dropped.has_value());
  EXPECT_EQ(dropped->tags, (std::vector<int>{1, 2, 3}));
  o.outlier_tag_rms_px = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(estimate_rig_pose(v.rig.world, ds, v.cam, o).has_value());
}

TEST(ArRigPose, PenTipAndPipInTheWorldFrame) {
  Views v;
  TrackerOptions o;
  o.filter = false;
  RigTracker tracker(v.rig, v.cam, o);
  const auto world_from_camera = camera_looking_at({0.0, -0.38, 0.33}, {0.0, -0.03, 0});
  const std::map<std::string, Eigen::Isometry3d> truth{{"pen0", pose({-0.12, 0.05, 0.06}, 25)},
                                                       {"pip0", pose({0.1, -0.14, 0.03}, -15, {1, 0.2, 0})}};
  const auto f = tracker.process(test::paint_rig(v.scene, v.cam, world_from_camera, truth), 0, 0.0);
  ASSERT_TRUE(f.world_from_camera.has_value());
  ASSERT_EQ(f.devices.size(), 2u);
  for (const auto& d : f.devices) {
    const auto& expected = truth.at(d.device);
    // The pen's origin is its tip, 7 cm ahead of its tag.
    EXPECT_LT((d.world_from_device.translation() - expected.translation()).norm(), 0.002) << d.device;
    EXPECT_LT(test::angle_deg(d.world_from_device.linear(), expected.linear()), 1.0) << d.device;
  }
}

/// The board from above, and a rig that claims its tag 1 overlaps tag 0: no
/// pose fits all corners.
struct MisfitBoard {
  Views v;
  Eigen::Isometry3d world_from_camera = camera_looking_at({0, -0.3, 0.35}, {0, 0, 0});
  std::vector<TagDetection> ds = v.detector.detect(test::paint_rig(v.scene, v.cam, world_from_camera, {}));
  std::vector<RigTag> wrong = [this] {
    std::vector<RigTag> w = v.rig.world;
    w[1].center = w[0].center + Vec3(0.03, 0, 0);
    return w;
  }();
};

TEST(ArRigPose, ATagThatFitsNoPoseWithTheOthersIsDroppedOrThePoseRejected) {
  MisfitBoard m;
  auto& [v, world_from_camera, ds, wrong] = m;
  // The misfit tag is dropped and the other three give the pose...
  const auto p = estimate_rig_pose(wrong, ds, v.cam);
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(p->tags, (std::vector<int>{0, 2, 3}));
  EXPECT_LT((p->camera_from_rig.inverse().translation() - world_from_camera.translation()).norm(), 0.001);
  // ... and without dropping, no pose fits within max_rms_px.
  RigPoseOptions o;
  o.outlier_tag_rms_px = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(estimate_rig_pose(wrong, ds, v.cam, o).has_value());
}

TEST(ArRigPose, UntrustedDetectionsNeverThrowAndGiveOnlyFinitePoses) {
  // What a re-tracked journal may hold (its ar_frame records come from a
  // student's file): ids of the rig and others, repeated ids, corners in and
  // out of the image, collinear, coincident and self-intersecting quads,
  // huge coordinates. Every frame must give finite poses or none.
  Views v;
  TrackerOptions o;
  RigTracker tracker(v.rig, v.cam, o);
  const auto real = v.detector.detect(
      test::paint_rig(v.scene, v.cam, camera_looking_at({0.0, -0.38, 0.33}, {0.0, -0.03, 0}),
                      {{"pen0", pose({-0.12, 0.05, 0.06}, 25)}, {"pip0", pose({0.1, -0.14, 0.03}, -15)}}));
  c3d::SeededRandom rng(11);
  auto uniform = [&](double a, double b) { return rng.uniform(a, b); };
  auto pick = [&](int n) { return static_cast<int>(rng.below(static_cast<std::size_t>(n))); };
  int poses = 0;
  for (int frame = 0; frame < 1500; ++frame) {
    std::vector<TagDetection> ds;
    const int n = pick(9);
    for (int k = 0; k < n; ++k) {
      TagDetection d = real[static_cast<std::size_t>(pick(static_cast<int>(real.size())))];
      switch (pick(7)) {
        case 0: break;  // a real detection, perhaps repeated
        case 1:         // jittered by up to a few pixels
          for (auto& c : d.corners) c += cv::Point2d(uniform(-3, 3), uniform(-3, 3));
          break;
        case 2:  // anywhere in the image
          for (auto& c : d.corners) c = {uniform(0, v.cam.width), uniform(0, v.cam.height)};
          break;
        case 3:  // all corners on one point or on one line
          for (int i = 1; i < 4; ++i) d.corners[i] = pick(2) ? d.corners[0] : d.corners[0] + i * cv::Point2d(7, 3);
          break;
        case 4:  // a bow tie
          std::swap(d.corners[1], d.corners[2]);
          break;
        case 5:  // huge coordinates
          d.corners[pick(4)] = {uniform(-1e12, 1e12), uniform(-1e12, 1e12)};
          break;
        default:  // an id the rig may not have
          d.id = pick(600);
      }
      ds.push_back(d);
    }
    TrackedFrame f;
    ASSERT_NO_THROW(f = tracker.process_detections(ds, frame, frame / 30.0)) << "frame " << frame;
    auto finite = [](const Eigen::Isometry3d& T) { return T.matrix().allFinite(); };
    if (f.world_from_camera) {
      EXPECT_TRUE(finite(*f.world_from_camera)) << "frame " << frame;
    }
    for (const auto& d : f.devices) EXPECT_TRUE(finite(d.world_from_device)) << "frame " << frame << " " << d.device;
    std::vector<const std::vector<RigTag>*> rigs{&v.rig.world};
    for (const auto& d : v.rig.devices) rigs.push_back(&d.tags);
    for (const auto* tags : rigs) {
      std::optional<RigPose> p;
      ASSERT_NO_THROW(p = estimate_rig_pose(*tags, ds, v.cam)) << "frame " << frame;
      if (!p) continue;
      ++poses;
      EXPECT_TRUE(finite(p->camera_from_rig) && std::isfinite(p->rms_px)) << "frame " << frame;
    }
  }
  EXPECT_GT(poses, 300);  // the real detections among them gave poses (611 of 4500 rig fits)
}

/// The worst error of a pen lying still while the camera (the head) moves
/// 0.3 m/s sideways and turns 40°/s, over a second at 30 fps.
struct RestingPenErrors {
  double worst_mm = 0, worst_deg = 0;
};
RestingPenErrors resting_pen_under_a_turning_camera(const TrackerOptions& o) {
  Views v;
  RigTracker tracker(v.rig, v.cam, o);
  const Eigen::Isometry3d pen = pose({-0.12, 0.05, 0.06}, 25);
  RestingPenErrors e;
  for (int i = 0; i < 30; ++i) {
    const double t = i / 30.0;
    const auto world_from_camera = camera_looking_at({-0.05 + 0.3 * t, -0.38, 0.33}, {0.0, -0.03 + 0.05 * t, 0});
    const auto f = tracker.process(test::paint_rig(v.scene, v.cam, world_from_camera, {{"pen0", pen}}), i, t);
    for (const auto& d : f.devices) {
      if (d.device != "pen0" || i < 3) continue;
      e.worst_mm = std::max(e.worst_mm, 1000 * (d.world_from_device.translation() - pen.translation()).norm());
      e.worst_deg = std::max(e.worst_deg, test::angle_deg(d.world_from_device.linear(), pen.linear()));
    }
  }
  return e;
}

TEST(ArRigPose, ADeviceAtRestStaysPutWhileTheHeadCameraTurns) {
  // Video see-through: the camera turns quickly (the head), the pen lies
  // still. Its filtered world pose must not take on the camera filter's lag.
  TrackerOptions raw_options;
  raw_options.filter = false;
  const RestingPenErrors raw = resting_pen_under_a_turning_camera(raw_options);
  const RestingPenErrors filtered = resting_pen_under_a_turning_camera(TrackerOptions{});
  std::printf("resting pen, turning camera: raw worst %.3f mm %.3f deg, filtered worst %.3f mm %.3f deg\n",
              raw.worst_mm, raw.worst_deg, filtered.worst_mm, filtered.worst_deg);
  // At rest the filter takes at least half the raw error away (docs/ar.md's
  // goal for jitter), the camera's motion notwithstanding, and adds no lag.
  EXPECT_LE(filtered.worst_mm, 0.5 * raw.worst_mm);
  EXPECT_LE(filtered.worst_deg, raw.worst_deg);
  EXPECT_LT(filtered.worst_deg, 1.0);
}

// The prior (the rig's pose in the previous frame) is where the refinement
// starts; it must never change which pose comes out beyond the refinement's
// own convergence, only how fast.
Eigen::Isometry3d nudged(const Eigen::Isometry3d& T, const Vec3& move, double deg, const Vec3& axis) {
  Eigen::Isometry3d out = T;
  out.linear() = Eigen::AngleAxisd(deg * M_PI / 180, axis.normalized()).toRotationMatrix() * T.linear();
  out.translation() += move;
  return out;
}

/// The whole board seen from half a metre, and its pose from scratch.
struct BoardView {
  Views v;
  std::vector<TagDetection> ds =
      v.detector.detect(test::paint_rig(v.scene, v.cam, camera_looking_at({0.1, -0.35, 0.35}, {0, 0, 0}), {}));
  std::optional<RigPose> fresh = estimate_rig_pose(v.rig.world, ds, v.cam);
};

TEST(ArRigPose, APriorThatFitsGivesTheSamePoseWithoutCandidates) {
  BoardView b;
  auto& [v, ds, fresh] = b;
  ASSERT_TRUE(fresh.has_value());
  EXPECT_FALSE(fresh->from_prior);
  // A frame's motion at 30 Hz: 8 mm and 2 degrees.
  const auto p = estimate_rig_pose(v.rig.world, ds, v.cam, {},
                                   nudged(fresh->camera_from_rig, {0.005, -0.004, 0.005}, 2.0, {1, 2, 0.5}));
  ASSERT_TRUE(p.has_value());
  EXPECT_TRUE(p->from_prior);
  EXPECT_EQ(p->tags, fresh->tags);
  EXPECT_LT((p->camera_from_rig.translation() - fresh->camera_from_rig.translation()).norm(), 1e-6);
  EXPECT_LT(test::angle_deg(p->camera_from_rig.linear(), fresh->camera_from_rig.linear()), 1e-4);
  EXPECT_NEAR(p->rms_px, fresh->rms_px, 1e-6);
  // Switched off, the prior is ignored: the very pose computed from scratch.
  RigPoseOptions off;
  off.use_prior = false;
  const auto ignored = estimate_rig_pose(v.rig.world, ds, v.cam, off, p->camera_from_rig);
  ASSERT_TRUE(ignored.has_value());
  EXPECT_FALSE(ignored->from_prior);
  EXPECT_TRUE(ignored->camera_from_rig.matrix() == fresh->camera_from_rig.matrix());
}

TEST(ArRigPose, APriorThatDoesNotFitFallsBackToTheCandidates) {
  BoardView b;
  auto& [v, ds, fresh] = b;
  ASSERT_TRUE(fresh.has_value());
  // The board flipped over behind the camera's back, and one with NaNs.
  Eigen::Isometry3d broken = fresh->camera_from_rig;
  broken.translation().x() = std::numeric_limits<double>::quiet_NaN();
  for (const Eigen::Isometry3d& prior :
       {nudged(fresh->camera_from_rig, {0.1, 0.2, 0.3}, 120.0, {1, 0, 0}), broken}) {
    const auto p = estimate_rig_pose(v.rig.world, ds, v.cam, {}, prior);
    ASSERT_TRUE(p.has_value());
    EXPECT_FALSE(p->from_prior);
    EXPECT_TRUE(p->camera_from_rig.matrix() == fresh->camera_from_rig.matrix());
  }
}

TEST(ArRigPose, APriorDoesNotSkipTheOutlierRefitNorASingleTagsCandidates) {
  // The overlapping rig with the true pose as the prior: tag 1 does not fit
  // it, so the candidates and the refit run.
  MisfitBoard m;
  auto& [v, world_from_camera, ds, wrong] = m;
  const auto p = estimate_rig_pose(wrong, ds, v.cam, {}, world_from_camera.inverse());
  ASSERT_TRUE(p.has_value());
  EXPECT_FALSE(p->from_prior);
  EXPECT_EQ(p->tags, (std::vector<int>{0, 2, 3}));
  // A strip of two tags in one plane (like the PIP's) is as ambiguous across
  // the strip as one tag: the prior is not used either.
  const std::vector<RigTag> strip{v.rig.world[0], v.rig.world[1]};
  const auto two = estimate_rig_pose(strip, ds, v.cam, {}, world_from_camera.inverse());
  ASSERT_TRUE(two.has_value());
  EXPECT_FALSE(two->from_prior);
  EXPECT_TRUE(two->camera_from_rig.matrix() == estimate_rig_pose(strip, ds, v.cam)->camera_from_rig.matrix());
  // One tag: both of its IPPE solutions may fit, so the prior is not used.
  const std::vector<RigTag> one{v.rig.world[0]};
  const auto single = estimate_rig_pose(one, ds, v.cam, {}, world_from_camera.inverse());
  ASSERT_TRUE(single.has_value());
  EXPECT_FALSE(single->from_prior);
  EXPECT_TRUE(single->camera_from_rig.matrix() == estimate_rig_pose(one, ds, v.cam)->camera_from_rig.matrix());
}

TEST(ArRigPose, TwoTagsInDifferentPlanesUseThePrior) {
  // Two tags at an angle (the faces of a pen's cube) pin the flip.
  Rig rig = test::example_rig();
  rig.world = {rig.world[0], rig.world[1]};
  const Eigen::Matrix3d tilt = Eigen::AngleAxisd(40 * M_PI / 180, Vec3::UnitY()).toRotationMatrix();
  rig.world[1].x = tilt * rig.world[1].x;
  rig.world[1].y = tilt * rig.world[1].y;
  const TagScene scene(rig);
  const CameraModel cam = test::test_camera();
  TagDetector detector;
  const auto world_from_camera = camera_looking_at({0.05, -0.35, 0.35}, {0, 0, 0});
  const auto ds = detector.detect(test::paint_rig(scene, cam, world_from_camera, {}));
  const auto fresh = estimate_rig_pose(rig.world, ds, cam);
  ASSERT_TRUE(fresh.has_value());
  ASSERT_EQ(fresh->tags.size(), 2u);
  const auto p = estimate_rig_pose(rig.world, ds, cam, {}, nudged(fresh->camera_from_rig, {0.004, 0, -0.003}, 1.5, {0, 1, 1}));
  ASSERT_TRUE(p.has_value());
  EXPECT_TRUE(p->from_prior);
  EXPECT_LT((p->camera_from_rig.translation() - fresh->camera_from_rig.translation()).norm(), 1e-6);
  EXPECT_LT((p->camera_from_rig.inverse().translation() - world_from_camera.translation()).norm(), 0.003);
}

TEST(ArRigPose, TrackingFromPriorsGivesTheFreshPoseEveryFrame) {
  // The tracker starts each frame from the last one's pose; along a moving
  // head's frames its raw poses equal those computed from scratch.
  Views v;
  TrackerOptions o;
  o.filter = false;
  RigTracker tracker(v.rig, v.cam, o);
  std::optional<Eigen::Isometry3d> previous;
  int from_prior = 0;
  for (int i = 0; i < 12; ++i) {
    const double t = i / 30.0;
    const auto world_from_camera = camera_looking_at({-0.05 + 0.3 * t, -0.38, 0.33}, {0.0, -0.03 + 0.05 * t, 0});
    const auto ds = v.detector.detect(
        test::paint_rig(v.scene, v.cam, world_from_camera, {{"pip0", pose({0.1 - 0.1 * t, -0.14, 0.03}, -15)}}));
    const auto f = tracker.process_detections(ds, i, t);
    // The PIP (two tags in a strip) takes the candidates every frame: its pose is the fresh one exactly.
    const RigDevice& pip = *std::find_if(v.rig.devices.begin(), v.rig.devices.end(),
                                         [](const RigDevice& d) { return d.name == "pip0"; });
    const auto fresh_pip = estimate_rig_pose(pip.tags, ds, v.cam);
    ASSERT_TRUE(fresh_pip.has_value()) << "frame " << i;
    for (const auto& d : f.devices)
      if (d.device == "pip0")
        EXPECT_TRUE(d.raw_world_from_device.matrix() ==
                    (*f.raw_world_from_camera * fresh_pip->camera_from_rig).matrix())
            << i;
    const auto fresh = estimate_rig_pose(v.rig.world, ds, v.cam);
    ASSERT_TRUE(f.raw_world_from_camera && fresh) << "frame " << i;
    const Eigen::Isometry3d fresh_world_from_camera = fresh->camera_from_rig.inverse();
    EXPECT_LT((f.raw_world_from_camera->translation() - fresh_world_from_camera.translation()).norm(), 1e-6) << i;
    EXPECT_LT(test::angle_deg(f.raw_world_from_camera->linear(), fresh_world_from_camera.linear()), 1e-4) << i;
    if (previous) from_prior += estimate_rig_pose(v.rig.world, ds, v.cam, {}, previous)->from_prior;
    previous = f.raw_world_from_camera->inverse();
  }
  EXPECT_EQ(from_prior, 11);  // every frame after the first took the short path
}

}  // namespace
}  // namespace c3d::ar
