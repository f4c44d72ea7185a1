#include "c3d/ar_runtime/camera_model.h"

#include <cmath>

#include "c3d/ar_runtime/ar_error.h"

namespace c3d::ar {

CameraModel CameraModel::pinhole(int width, int height, double fx, double fy, double cx, double cy) {
  CameraModel c;
  c.width = width;
  c.height = height;
  c.fx = fx;
  c.fy = fy;
  c.cx = cx;
  c.cy = cy;
  return c;
}

CameraModel CameraModel::from_fov(int width, int height, double horizontal_fov_deg) {
  const double f = 0.5 * width / std::tan(0.5 * horizontal_fov_deg * M_PI / 180.0);
  return pinhole(width, height, f, f, 0.5 * (width - 1), 0.5 * (height - 1));
}

cv::Matx33d CameraModel::camera_matrix() const { return {fx, 0, cx, 0, fy, cy, 0, 0, 1}; }

cv::Mat CameraModel::distortion_mat() const {
  cv::Mat d(1, 5, CV_64F);
  for (int i = 0; i < 5; ++i) d.at<double>(0, i) = distortion[i];
  return d;
}

bool CameraModel::has_distortion() const {
  for (double k : distortion)
    if (k != 0) return true;
  return false;
}

CameraModel CameraModel::scaled(double s) const {
  CameraModel c = *this;
  c.width = static_cast<int>(std::lround(width * s));
  c.height = static_cast<int>(std::lround(height * s));
  c.fx = fx * s;
  c.fy = fy * s;
  // Pixel centres at integers: the image's corner (-0.5, -0.5) stays fixed.
  c.cx = (cx + 0.5) * s - 0.5;
  c.cy = (cy + 0.5) * s - 0.5;
  return c;
}

nlohmann::ordered_json CameraModel::to_json() const {
  nlohmann::ordered_json j;
  j["image_width"] = width;
  j["image_height"] = height;
  j["camera_matrix"] = {fx, 0.0, cx, 0.0, fy, cy, 0.0, 0.0, 1.0};
  j["distortion_coefficients"] = distortion;
  if (avg_reprojection_error) j["avg_reprojection_error"] = *avg_reprojection_error;
  return j;
}

namespace {

std::string where(const std::string& path) { return "camera file " + path + ": "; }

}  // namespace

CameraModel camera_from_json(const nlohmann::ordered_json& j, const std::string& source) {
  auto bad = [&](const std::string& what) { return ArError(source + ": camera " + what); };
  if (!j.is_object()) throw bad("is not an object");
  for (const char* k : {"image_width", "image_height"})
    if (!j.contains(k) || !j[k].is_number_integer() || j[k].get<int64_t>() <= 0 || j[k].get<int64_t>() > 100000)
      throw bad(std::string("needs a positive integer ") + k);
  const auto& k = j.contains("camera_matrix") ? j["camera_matrix"] : nlohmann::ordered_json();
  const auto& d = j.contains("distortion_coefficients") ? j["distortion_coefficients"] : nlohmann::ordered_json();
  auto numbers = [](const nlohmann::ordered_json& a, std::size_t n) {
    if (!a.is_array() || a.size() != n) return false;
    for (const auto& v : a)
      if (!v.is_number() || !std::isfinite(v.get<double>())) return false;
    return true;
  };
  if (!numbers(k, 9)) throw bad("needs camera_matrix as 9 finite numbers");
  if (!numbers(d, 5)) throw bad("needs distortion_coefficients as 5 finite numbers");
  CameraModel c = CameraModel::pinhole(j["image_width"].get<int>(), j["image_height"].get<int>(), k[0].get<double>(),
                                       k[4].get<double>(), k[2].get<double>(), k[5].get<double>());
  if (!(c.fx > 0 && c.fy > 0) || k[1] != 0 || k[3] != 0 || k[6] != 0 || k[7] != 0 || k[8] != 1)
    throw bad("camera_matrix must be [fx 0 cx; 0 fy cy; 0 0 1] with fx, fy > 0");
  for (int i = 0; i < 5; ++i) c.distortion[i] = d[i].get<double>();
  if (j.contains("avg_reprojection_error") && j["avg_reprojection_error"].is_number())
    c.avg_reprojection_error = j["avg_reprojection_error"].get<double>();
  return c;
}

CameraModel read_camera_file(const std::string& path) {
  cv::FileStorage fs;
  try {
    if (!fs.open(path, cv::FileStorage::READ)) throw ArError(where(path) + "cannot be opened");
  } catch (const cv::Exception& e) {
    throw ArError(where(path) + "not an OpenCV YAML/XML file (" + e.msg + ")");
  }
  CameraModel c;
  try {
    const cv::FileNode w = fs["image_width"], h = fs["image_height"];
    if (!w.isInt() || !h.isInt()) throw ArError(where(path) + "needs integer image_width and image_height");
    c.width = static_cast<int>(w);
    c.height = static_cast<int>(h);
    if (c.width <= 0 || c.height <= 0) throw ArError(where(path) + "image size must be positive");
    cv::Mat k, d;
    fs["camera_matrix"] >> k;
    fs["distortion_coefficients"] >> d;
    if (k.rows != 3 || k.cols != 3) throw ArError(where(path) + "camera_matrix must be a 3x3 matrix");
    if (d.total() != 5 && d.total() != 4)
      throw ArError(where(path) + "distortion_coefficients must hold 5 values (k1 k2 p1 p2 k3)");
    k.convertTo(k, CV_64F);
    d.convertTo(d, CV_64F);
    c.fx = k.at<double>(0, 0);
    c.fy = k.at<double>(1, 1);
    c.cx = k.at<double>(0, 2);
    c.cy = k.at<double>(1, 2);
    if (!(c.fx > 0 && c.fy > 0) || !std::isfinite(c.cx) || !std::isfinite(c.cy) ||
        k.at<double>(0, 1) != 0 || k.at<double>(1, 0) != 0 || k.at<double>(2, 0) != 0 ||
        k.at<double>(2, 1) != 0 || k.at<double>(2, 2) != 1)
      throw ArError(where(path) + "camera_matrix must be [fx 0 cx; 0 fy cy; 0 0 1] with fx, fy > 0");
    for (int i = 0; i < static_cast<int>(d.total()); ++i) {
      c.distortion[i] = d.at<double>(i);
      if (!std::isfinite(c.distortion[i]))
        throw ArError(where(path) + "distortion_coefficients must be finite");
    }
    const cv::FileNode e = fs["avg_reprojection_error"];
    if (!e.empty() && e.isReal()) c.avg_reprojection_error = static_cast<double>(e);
  } catch (const cv::Exception& e) {
    throw ArError(where(path) + "malformed (" + e.msg + ")");
  }
  return c;
}

void write_camera_file(const std::string& path, const CameraModel& camera) {
  try {
    cv::FileStorage fs(path, cv::FileStorage::WRITE);
    if (!fs.isOpened()) throw ArError(where(path) + "cannot be written");
    fs << "image_width" << camera.width << "image_height" << camera.height;
    fs << "camera_matrix" << cv::Mat(camera.camera_matrix());
    fs << "distortion_coefficients" << camera.distortion_mat();
    if (camera.avg_reprojection_error) fs << "avg_reprojection_error" << *camera.avg_reprojection_error;
  } catch (const cv::Exception& e) {
    throw ArError(where(path) + "cannot be written (" + e.msg + ")");
  }
}

}  // namespace c3d::ar
