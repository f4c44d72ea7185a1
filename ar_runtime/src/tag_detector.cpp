#include "c3d/ar_runtime/tag_detector.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include <apriltag/apriltag.h>
#include <opencv2/imgproc.hpp>

#include "c3d/ar_runtime/ar_error.h"
#include "c3d/ar_runtime/tag_family.h"

namespace c3d::ar {

nlohmann::ordered_json TagDetection::to_json() const {
  nlohmann::ordered_json j;
  j["id"] = id;
  j["hamming"] = hamming;
  j["margin"] = decision_margin;
  auto cs = nlohmann::ordered_json::array();
  for (const auto& c : corners) cs.push_back({c.x, c.y});
  j["corners"] = cs;
  return j;
}

TagDetection TagDetection::from_json(const nlohmann::ordered_json& j) {
  auto bad = [&](const std::string& what) { return ArError("detection " + j.dump() + ": " + what); };
  if (!j.is_object()) throw bad("not an object");
  TagDetection d;
  if (!j.contains("id") || !j["id"].is_number_integer()) throw bad("needs an integer id");
  d.id = j["id"].get<int>();
  if (j.contains("hamming") && j["hamming"].is_number_integer()) d.hamming = j["hamming"].get<int>();
  if (j.contains("margin") && j["margin"].is_number()) d.decision_margin = j["margin"].get<double>();
  if (!j.contains("corners") || !j["corners"].is_array() || j["corners"].size() != 4)
    throw bad("needs four corners");
  cv::Point2d sum(0, 0);
  for (int i = 0; i < 4; ++i) {
    const auto& c = j["corners"][i];
    if (!c.is_array() || c.size() != 2 || !c[0].is_number() || !c[1].is_number())
      throw bad("a corner must be [x, y]");
    d.corners[i] = {c[0].get<double>(), c[1].get<double>()};
    if (!std::isfinite(d.corners[i].x) || !std::isfinite(d.corners[i].y)) throw bad("corners must be finite");
    sum += d.corners[i];
  }
  d.center = sum * 0.25;
  return d;
}

TagDetector::TagDetector(const DetectorOptions& options)
    : options_(options), family_(std::make_unique<TagFamily>(options.family)) {
  if (options.threads < 1) throw ArError("detector threads must be at least 1");
  if (!(options.quad_decimate >= 1.0f)) throw ArError("quad_decimate must be at least 1");
  detector_ = apriltag_detector_create();
  apriltag_detector_add_family_bits(detector_, family_->raw(), 2);
  detector_->nthreads = options.threads;
  detector_->quad_decimate = options.quad_decimate;
  detector_->quad_sigma = options.quad_sigma;
  detector_->refine_edges = options.refine_edges;
  detector_->decode_sharpening = options.decode_sharpening;
}

TagDetector::~TagDetector() {
  if (detector_) apriltag_detector_destroy(detector_);
}

std::vector<TagDetection> TagDetector::detect(const cv::Mat& image) {
  if (image.empty()) throw ArError("tag detection: the image is empty");
  if (image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3 && image.channels() != 4))
    throw ArError("tag detection: the image must be 8-bit gray, BGR or BGRA");
  const cv::Mat* gray = &image;
  if (image.channels() == 3) {
    cv::cvtColor(image, gray_, cv::COLOR_BGR2GRAY);
    gray = &gray_;
  } else if (image.channels() == 4) {
    cv::cvtColor(image, gray_, cv::COLOR_BGRA2GRAY);
    gray = &gray_;
  } else if (!image.isContinuous() && image.step[0] < static_cast<std::size_t>(image.cols)) {
    image.copyTo(gray_);
    gray = &gray_;
  }
  image_u8_t im{gray->cols, gray->rows, static_cast<int32_t>(gray->step[0]),
                const_cast<uint8_t*>(gray->ptr<uint8_t>(0))};
  zarray_t* found = apriltag_detector_detect(detector_, &im);
  std::vector<TagDetection> out;
  out.reserve(zarray_size(found));
  for (int i = 0; i < zarray_size(found); ++i) {
    apriltag_detection_t* det = nullptr;
    zarray_get(found, i, &det);
    if (det->hamming > options_.max_hamming) continue;
    TagDetection d;
    d.id = det->id;
    d.hamming = det->hamming;
    d.decision_margin = det->decision_margin;
    // apriltag's p[0..3] are the tag's (-1,+1), (+1,+1), (+1,-1), (-1,-1) in
    // its y-down frame: bottom-left, bottom-right, top-right, top-left as
    // printed. Reverse into top-left first, and move to pixel centres.
    for (int k = 0; k < 4; ++k) d.corners[k] = {det->p[3 - k][0] - 0.5, det->p[3 - k][1] - 0.5};
    d.center = {det->c[0] - 0.5, det->c[1] - 0.5};
    out.push_back(d);
  }
  apriltag_detections_destroy(found);
  std::sort(out.begin(), out.end(), [](const TagDetection& a, const TagDetection& b) {
    return std::tie(a.id, a.center.x, a.center.y) < std::tie(b.id, b.center.x, b.center.y);
  });
  return out;
}

}  // namespace c3d::ar
