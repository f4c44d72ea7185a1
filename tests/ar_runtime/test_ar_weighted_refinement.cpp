// The weighted pose refinement behind every rig pose: corner information from
// edge lengths (closed forms), convergence on exact correspondences, and
// under the noise model it assumes a smaller error than uniform weights.

#include <opencv2/calib3d.hpp>

#include "ar_test_support.h"
#include "c3d/ar_runtime/weighted_pose_refinement.h"
#include "c3d/core/seeded_random.h"

namespace c3d::ar {
namespace {

void expect_matx_near(const cv::Matx22d& got, const cv::Matx22d& want, double tol) {
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(got.val[i], want.val[i], tol) << "entry " << i;
}

TEST(ArWeightedRefinement, CornerInformationOfARectangleIsItsEdgeLengthsAcrossItsEdges) {
  // 40 px wide, 10 px high: every corner has one 40-px edge (normal y) and
  // one 10-px edge (normal x).
  const auto w = corner_information({cv::Point2d{0, 0}, {40, 0}, {40, 10}, {0, 10}});
  for (const auto& m : w) expect_matx_near(m, cv::Matx22d(10, 0, 0, 40), 1e-12);
}

TEST(ArWeightedRefinement, CornerInformationOfARotatedSquareIsIsotropic) {
  const double c = std::cos(0.5), s = std::sin(0.5), L = 25;
  const cv::Point2d u{L * c, L * s}, v{-L * s, L * c}, o{100, 50};
  const auto w = corner_information({o, o + u, o + u + v, o + v});
  for (const auto& m : w) expect_matx_near(m, cv::Matx22d(L, 0, 0, L), 1e-9);
}

struct TwoTags {
  CameraModel cam = test::test_camera();
  std::vector<cv::Point3d> object;
  std::vector<cv::Point2d> image;
  cv::Mat rvec = (cv::Mat_<double>(3, 1) << 0.3, -0.2, 0.1);
  cv::Mat tvec = (cv::Mat_<double>(3, 1) << 0.02, -0.01, 0.45);

  TwoTags() {
    // A 4 cm tag face on and one tilted 75 degrees about its x axis, 6 cm apart.
    const double h = 0.02, c = std::cos(75 * M_PI / 180), s = std::sin(75 * M_PI / 180);
    for (const auto& p : {cv::Point2d{-h, h}, {h, h}, {h, -h}, {-h, -h}}) object.emplace_back(p.x - 0.03, p.y, 0);
    for (const auto& p : {cv::Point2d{-h, h}, {h, h}, {h, -h}, {-h, -h}})
      object.emplace_back(p.x + 0.03, p.y * c, p.y * s);
    cv::projectPoints(object, rvec, tvec, cv::Mat(cam.camera_matrix()), cam.distortion_mat(), image);
  }

  WeightedCorners corners(const std::vector<cv::Point2d>& seen, bool weighted) const {
    WeightedCorners wc{object, seen, {}};
    for (int tag = 0; tag < 2; ++tag) {
      std::array<cv::Point2d, 4> q;
      for (int k = 0; k < 4; ++k) q[k] = seen[4 * tag + k];
      for (const auto& m : corner_information(q)) wc.information.push_back(weighted ? m : cv::Matx22d::eye());
    }
    return wc;
  }
};

TEST(ArWeightedRefinement, ExactCorrespondencesConvergeToTheTruePoseFromAFarStart) {
  TwoTags t;
  cv::Mat r = t.rvec + (cv::Mat_<double>(3, 1) << 0.03, -0.02, 0.04);
  cv::Mat p = t.tvec + (cv::Mat_<double>(3, 1) << 0.01, 0.008, -0.02);
  ASSERT_TRUE(refine_pose_weighted(t.corners(t.image, true), t.cam.camera_matrix(), t.cam.distortion_mat(), r, p));
  EXPECT_LT(cv::norm(r - t.rvec), 1e-9);
  EXPECT_LT(cv::norm(p - t.tvec), 1e-10);
  // Started at the optimum it stays there (at most a round-off step).
  const cv::Mat r0 = r.clone(), p0 = p.clone();
  refine_pose_weighted(t.corners(t.image, true), t.cam.camera_matrix(), t.cam.distortion_mat(), r, p);
  EXPECT_LT(cv::norm(r - r0), 1e-12);
  EXPECT_LT(cv::norm(p - p0), 1e-12);
}

TEST(ArWeightedRefinement, UnderEdgeLengthNoiseWeightingBeatsUniformWeights) {
  // Corner noise with covariance sigma^2 W^-1 (the model of the header): the
  // grazing tag's short edges are few pixels long, so its corners wander
  // along its long edges. The weighted estimate's error must be clearly the
  // smaller one, measured at a tip 11 cm from the tags as on the pen. (A
  // small tag face on barely fixes its tilt; uniform weights let the
  // grazing tag's wandering corners decide it, often tens of degrees off.)
  TwoTags t;
  c3d::SeededRandom rng(7);
  const cv::Point3d tip(0.11, 0, 0);
  auto tip_in_camera = [&](const cv::Mat& r, const cv::Mat& p) {
    cv::Mat R;
    cv::Rodrigues(r, R);
    const cv::Mat x = R * (cv::Mat_<double>(3, 1) << tip.x, tip.y, tip.z) + p;
    return cv::Point3d(x.at<double>(0), x.at<double>(1), x.at<double>(2));
  };
  const cv::Point3d truth = tip_in_camera(t.rvec, t.tvec);
  const auto exact = t.corners(t.image, true);
  std::vector<double> err_weighted, err_uniform;
  const int trials = 300;
  for (int trial = 0; trial < trials; ++trial) {
    std::vector<cv::Point2d> seen = t.image;
    for (std::size_t i = 0; i < seen.size(); ++i) {
      // A sample of N(0, s^2 W^-1) from W's eigen decomposition.
      cv::Matx22d vecs;
      cv::Vec2d vals;
      cv::eigen(exact.information[i], vals, vecs);
      const double scale = 0.4 * std::sqrt(40.0);  // 0.4 px on a 40-px edge
      const cv::Vec2d a(scale * rng.normal() / std::sqrt(vals[0]), scale * rng.normal() / std::sqrt(vals[1]));
      seen[i] += cv::Point2d(a[0] * vecs(0, 0) + a[1] * vecs(1, 0), a[0] * vecs(0, 1) + a[1] * vecs(1, 1));
    }
    for (const bool weighted : {true, false}) {
      cv::Mat r = t.rvec.clone(), p = t.tvec.clone();
      refine_pose_weighted(t.corners(seen, weighted), t.cam.camera_matrix(), t.cam.distortion_mat(), r, p);
      const cv::Point3d d = tip_in_camera(r, p) - truth;
      (weighted ? err_weighted : err_uniform).push_back(1000 * std::sqrt(d.dot(d)));
    }
  }
  auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  auto maximum = [](const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); };
  std::printf("tip error: weighted median %.3f max %.3f mm, uniform median %.3f max %.3f mm\n", median(err_weighted),
              maximum(err_weighted), median(err_uniform), maximum(err_uniform));
  EXPECT_LT(median(err_weighted), 0.8 * median(err_uniform));
}

TEST(ArWeightedRefinement, ADistortedCameraConvergesToTheTruePoseOfOpenCVsProjections) {
  // The refinement's own projection must be OpenCV's model, distortion and
  // all: exact correspondences from cv::projectPoints through a strongly
  // distorted lens give back the pose they were made with.
  TwoTags t;
  t.cam.distortion = {-0.25, 0.12, 0.002, -0.0015, -0.03};
  cv::projectPoints(t.object, t.rvec, t.tvec, cv::Mat(t.cam.camera_matrix()), t.cam.distortion_mat(), t.image);
  cv::Mat r = t.rvec + (cv::Mat_<double>(3, 1) << -0.02, 0.03, 0.01);
  cv::Mat p = t.tvec + (cv::Mat_<double>(3, 1) << -0.005, 0.01, 0.015);
  ASSERT_TRUE(refine_pose_weighted(t.corners(t.image, true), t.cam.camera_matrix(), t.cam.distortion_mat(), r, p));
  EXPECT_LT(cv::norm(r - t.rvec), 1e-9);
  EXPECT_LT(cv::norm(p - t.tvec), 1e-10);
}

}  // namespace
}  // namespace c3d::ar
