#include "c3d/ar_runtime/calibration.h"

#include <array>
#include <cmath>
#include <map>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "c3d/ar_runtime/ar_error.h"
#include "c3d/ar_runtime/tag_detector.h"

namespace c3d::ar {

namespace {

/// The OpenCV calibration of views of a planar target (object z = 0) and
/// the result's camera and per-view errors.
void calibrate_views(const std::vector<std::vector<cv::Point3f>>& object,
                     const std::vector<std::vector<cv::Point2f>>& image_points, cv::Size size, bool fix_k3,
                     CalibrationResult& result) {
  cv::Mat K, dist;
  std::vector<cv::Mat> rvecs, tvecs;
  double rms = 0;
  try {
    rms = cv::calibrateCamera(object, image_points, size, K, dist, rvecs, tvecs, fix_k3 ? cv::CALIB_FIX_K3 : 0,
                              cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 100, 1e-12));
  } catch (const cv::Exception& e) {
    // Views too few or too alike to determine a camera (OpenCV's own check).
    throw ArError("calibrate: OpenCV cannot calibrate from these " + std::to_string(object.size()) +
                  " views (" + e.err + "); take more, from other angles");
  }
  if (!std::isfinite(rms)) throw ArError("calibrate: the calibration did not converge; take more views, from other angles");
  CameraModel& c = result.camera;
  c.width = size.width;
  c.height = size.height;
  c.fx = K.at<double>(0, 0);
  c.fy = K.at<double>(1, 1);
  c.cx = K.at<double>(0, 2);
  c.cy = K.at<double>(1, 2);
  for (int k = 0; k < 5; ++k) c.distortion[k] = dist.at<double>(k);
  c.avg_reprojection_error = rms;
  for (std::size_t v = 0; v < object.size(); ++v) {
    std::vector<cv::Point2f> projected;
    cv::projectPoints(object[v], rvecs[v], tvecs[v], K, dist, projected);
    double sum = 0;
    for (std::size_t k = 0; k < projected.size(); ++k) {
      const cv::Point2f d = projected[k] - image_points[v][k];
      sum += d.dot(d);
    }
    result.view_errors.push_back(std::sqrt(sum / static_cast<double>(projected.size())));
  }
}

/// The image in gray, or an error naming it when it is empty or not of `size`.
cv::Mat gray_of(const cv::Mat& im, const std::string& name, cv::Size& size) {
  if (im.empty()) throw ArError("calibrate: " + name + " is empty or not an image");
  if (size.area() == 0) size = im.size();
  if (im.size() != size)
    throw ArError("calibrate: " + name + " is " + std::to_string(im.cols) + "x" + std::to_string(im.rows) +
                  ", the first image " + std::to_string(size.width) + "x" + std::to_string(size.height));
  if (im.channels() == 1) return im;
  cv::Mat gray;
  cv::cvtColor(im, gray, cv::COLOR_BGR2GRAY);
  return gray;
}

}  // namespace

CalibrationResult calibrate_chessboard(const std::vector<cv::Mat>& images, const std::vector<std::string>& names,
                                       const ChessboardSpec& spec) {
  if (images.size() != names.size()) throw ArError("calibrate: one name per image");
  if (spec.inner_corners.width < 2 || spec.inner_corners.height < 2 || !(spec.square > 0))
    throw ArError("calibrate: the board needs at least 2x2 inner corners and a positive square size");
  CalibrationResult result;
  std::vector<cv::Point3f> board;
  for (int y = 0; y < spec.inner_corners.height; ++y)
    for (int x = 0; x < spec.inner_corners.width; ++x)
      board.emplace_back(static_cast<float>(x * spec.square), static_cast<float>(y * spec.square), 0.0f);
  std::vector<std::vector<cv::Point3f>> object;
  std::vector<std::vector<cv::Point2f>> image_points;
  cv::Size size;
  for (std::size_t i = 0; i < images.size(); ++i) {
    const cv::Mat gray = gray_of(images[i], names[i], size);
    std::vector<cv::Point2f> corners;
    const bool found = cv::findChessboardCorners(
        gray, spec.inner_corners, corners, cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE);
    if (!found) {
      result.rejected.push_back(names[i]);
      continue;
    }
    cv::cornerSubPix(gray, corners, cv::Size(5, 5), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 50, 1e-4));
    object.push_back(board);
    image_points.push_back(corners);
    result.used.push_back(names[i]);
  }
  if (object.size() < 3)
    throw ArError("calibrate: the board (" + std::to_string(spec.inner_corners.width) + "x" +
                  std::to_string(spec.inner_corners.height) + " inner corners) was found in " +
                  std::to_string(object.size()) + " of " + std::to_string(images.size()) +
                  " images; at least 3 are needed");
  calibrate_views(object, image_points, size, spec.fix_k3, result);
  return result;
}

CalibrationResult calibrate_tag_board(const std::vector<cv::Mat>& images, const std::vector<std::string>& names,
                                      const TagBoardSpec& spec) {
  if (images.size() != names.size()) throw ArError("calibrate: one name per image");
  if (spec.min_tags < 1) throw ArError("calibrate: min_tags must be at least 1");
  // The board's plane as the target's z = 0 (OpenCV initialises a planar target only there).
  std::map<int, std::array<cv::Point3f, 4>> corners_of;
  if (spec.tags.empty()) throw ArError("calibrate: the rig's world board has no tags");
  const RigTag& first = spec.tags.front();
  const Eigen::Isometry3d plane_from_board = first.owner_from_tag().inverse();
  for (const auto& t : spec.tags) {
    std::array<cv::Point3f, 4> c;
    const auto corners = t.corners();
    for (int k = 0; k < 4; ++k) {
      const Vec3 p = plane_from_board * corners[k];
      if (std::abs(p.z()) > 1e-6)
        throw ArError("calibrate: the board's tags are not in one plane (tag " + std::to_string(t.id) + " is " +
                      std::to_string(1000 * std::abs(p.z())) + " mm off tag " + std::to_string(first.id) +
                      "'s plane); a calibration target is flat");
      c[k] = cv::Point3f(static_cast<float>(p.x()), static_cast<float>(p.y()), 0.0f);
    }
    if (!corners_of.emplace(t.id, c).second) throw ArError("calibrate: tag " + std::to_string(t.id) + " is twice on the board");
  }
  DetectorOptions d;
  d.family = spec.family;
  d.quad_decimate = 1.0f;  // the full image: corner accuracy is all that matters here
  TagDetector detector(d);
  CalibrationResult result;
  std::vector<std::vector<cv::Point3f>> object;
  std::vector<std::vector<cv::Point2f>> image_points;
  cv::Size size;
  for (std::size_t i = 0; i < images.size(); ++i) {
    const auto detections = detector.detect(gray_of(images[i], names[i], size));
    std::map<int, int> seen;
    for (const auto& det : detections) ++seen[det.id];
    std::vector<cv::Point3f> o;
    std::vector<cv::Point2f> p;
    for (const auto& det : detections) {
      const auto it = corners_of.find(det.id);
      if (it == corners_of.end() || seen[det.id] != 1) continue;  // not the board's, or ambiguous
      for (int k = 0; k < 4; ++k) {
        o.push_back(it->second[k]);
        p.emplace_back(static_cast<float>(det.corners[k].x), static_cast<float>(det.corners[k].y));
      }
    }
    if (o.size() < 4 * static_cast<std::size_t>(spec.min_tags)) {
      result.rejected.push_back(names[i]);
      continue;
    }
    object.push_back(std::move(o));
    image_points.push_back(std::move(p));
    result.used.push_back(names[i]);
  }
  if (object.size() < 3)
    throw ArError("calibrate: " + std::to_string(spec.min_tags) + " or more of the board's " +
                  std::to_string(spec.tags.size()) + " tags were seen in " + std::to_string(object.size()) + " of " +
                  std::to_string(images.size()) + " images; at least 3 are needed");
  calibrate_views(object, image_points, size, spec.fix_k3, result);
  return result;
}

cv::Mat chessboard_texture(const ChessboardSpec& spec, int pixels_per_square) {
  const int squares_x = spec.inner_corners.width + 1, squares_y = spec.inner_corners.height + 1;
  const int p = pixels_per_square;
  cv::Mat out((squares_y + 2) * p, (squares_x + 2) * p, CV_8UC1, cv::Scalar(255));
  for (int y = 0; y < squares_y; ++y)
    for (int x = 0; x < squares_x; ++x)
      if ((x + y) % 2 == 0) out(cv::Rect((x + 1) * p, (y + 1) * p, p, p)).setTo(0);
  return out;
}

}  // namespace c3d::ar
