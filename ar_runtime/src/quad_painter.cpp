#include "c3d/ar_runtime/quad_painter.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "c3d/ar_runtime/ar_error.h"

namespace c3d::ar {

cv::Mat paint_quads(const CameraModel& camera, const Eigen::Isometry3d& camera_from_world,
                    const std::vector<TexturedQuad>& quads, const PaintOptions& options,
                    const cv::Mat& background) {
  if (camera.has_distortion()) throw ArError("paint_quads: the camera must have no distortion");
  const int s = std::max(1, options.supersample);
  const cv::Size big(camera.width * s, camera.height * s);
  cv::Mat canvas;
  if (!background.empty()) {
    cv::Mat bg = background;
    if (bg.channels() == 1) cv::cvtColor(bg, bg, cv::COLOR_GRAY2BGR);
    cv::resize(bg, canvas, big, 0, 0, cv::INTER_NEAREST);
  } else {
    canvas = cv::Mat(big, CV_8UC3, options.background);
  }
  for (const auto& q : quads) {
    std::array<cv::Point2f, 4> dst;
    bool visible = true;
    for (int k = 0; k < 4; ++k) {
      const Vec3 p = camera_from_world * q.corners[k];
      if (p.z() <= 0.01) {
        visible = false;
        break;
      }
      // Pixel-centre convention at both scales: x_big = s * (x + 0.5) - 0.5.
      const double u = camera.fx * p.x() / p.z() + camera.cx, v = camera.fy * p.y() / p.z() + camera.cy;
      dst[k] = cv::Point2f(static_cast<float>(s * (u + 0.5) - 0.5), static_cast<float>(s * (v + 0.5) - 0.5));
    }
    if (!visible) continue;
    cv::Mat tex = q.texture;
    if (tex.channels() == 1) cv::cvtColor(tex, tex, cv::COLOR_GRAY2BGR);
    const float w = static_cast<float>(tex.cols), h = static_cast<float>(tex.rows);
    const std::array<cv::Point2f, 4> src{cv::Point2f(-0.5f, -0.5f), cv::Point2f(w - 0.5f, -0.5f),
                                         cv::Point2f(w - 0.5f, h - 0.5f), cv::Point2f(-0.5f, h - 0.5f)};
    // Only the quad's bounding box of the canvas is warped.
    float x0 = 1e30f, y0 = 1e30f, x1 = -1e30f, y1 = -1e30f;
    for (const auto& d : dst) {
      x0 = std::min(x0, d.x);
      y0 = std::min(y0, d.y);
      x1 = std::max(x1, d.x);
      y1 = std::max(y1, d.y);
    }
    const cv::Rect box = cv::Rect(cv::Point(static_cast<int>(std::floor(x0)) - 1, static_cast<int>(std::floor(y0)) - 1),
                                  cv::Point(static_cast<int>(std::ceil(x1)) + 2, static_cast<int>(std::ceil(y1)) + 2)) &
                         cv::Rect(0, 0, big.width, big.height);
    if (box.area() <= 0) continue;
    std::array<cv::Point2f, 4> local;
    for (int k = 0; k < 4; ++k) local[k] = dst[k] - cv::Point2f(static_cast<float>(box.x), static_cast<float>(box.y));
    const cv::Mat H = cv::getPerspectiveTransform(src.data(), local.data());
    cv::Mat roi = canvas(box);
    // Nearest sampling keeps the cells' edges sharp; the supersampling
    // averages them down to an anti-aliased edge.
    cv::Mat warped, mask;
    cv::warpPerspective(tex, warped, H, box.size(), cv::INTER_NEAREST, cv::BORDER_CONSTANT);
    cv::Mat ones(tex.size(), CV_8UC1, cv::Scalar(255));
    cv::warpPerspective(ones, mask, H, box.size(), cv::INTER_NEAREST, cv::BORDER_CONSTANT);
    warped.copyTo(roi, mask);
  }
  cv::Mat out;
  cv::resize(canvas, out, cv::Size(camera.width, camera.height), 0, 0, cv::INTER_AREA);
  if (options.gray) cv::cvtColor(out, out, cv::COLOR_BGR2GRAY);
  return out;
}

}  // namespace c3d::ar
