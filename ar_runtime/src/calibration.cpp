#include "c3d/ar_runtime/calibration.h"

#include <cmath>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "c3d/ar_runtime/ar_error.h"

namespace c3d::ar {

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
    const cv::Mat& im = images[i];
    if (im.empty()) throw ArError("calibrate: " + names[i] + " is empty or not an image");
    if (size.area() == 0) size = im.size();
    if (im.size() != size)
      throw ArError("calibrate: " + names[i] + " is " + std::to_string(im.cols) + "x" + std::to_string(im.rows) +
                    ", the first image " + std::to_string(size.width) + "x" + std::to_string(size.height));
    cv::Mat gray;
    if (im.channels() == 1) gray = im;
    else cv::cvtColor(im, gray, cv::COLOR_BGR2GRAY);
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
  cv::Mat K, dist;
  std::vector<cv::Mat> rvecs, tvecs;
  const double rms = cv::calibrateCamera(object, image_points, size, K, dist, rvecs, tvecs, spec.fix_k3 ? cv::CALIB_FIX_K3 : 0,
                                         cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 100, 1e-12));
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
