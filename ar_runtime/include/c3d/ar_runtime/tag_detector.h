#pragma once
// AprilTag detection on one frame, with the corners in OpenCV's convention:
// apriltag reports corners half a pixel off OpenCV's pixel-centre convention
// (shared/notes/stack.md), so 0.5 is subtracted here, once, and everything
// downstream (solvePnP, the journal) sees OpenCV coordinates.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include <nlohmann/json.hpp>

struct apriltag_detector;

namespace c3d::ar {

class TagFamily;

struct TagDetection {
  int id = 0;
  int hamming = 0;              // bits corrected
  double decision_margin = 0;
  /// Corners in OpenCV pixel coordinates, in the order of the tag as printed:
  /// top-left, top-right, bottom-right, bottom-left, i.e. tag coordinates
  /// (-s/2,+s/2), (+s/2,+s/2), (+s/2,-s/2), (-s/2,-s/2) with y up: the order
  /// SOLVEPNP_IPPE_SQUARE takes.
  std::array<cv::Point2d, 4> corners;
  cv::Point2d center;

  /// {"id", "hamming", "margin", "corners": [[x,y] x4]} as journaled.
  nlohmann::ordered_json to_json() const;
  /// Reads that form back; throws ArError naming what is wrong.
  static TagDetection from_json(const nlohmann::ordered_json& j);
};

struct DetectorOptions {
  std::string family = "tag36h11";
  /// One: apriltag 3.3's worker pool (Debian 12) has a race that crashes a
  /// detector with more threads now and then (a spuriously woken worker
  /// reads a task array that workerpool_add_task is reallocating; fixed
  /// upstream in apriltag PR #339, 2024). Measured here with 2 threads: a
  /// segfault about once in 100,000 detections, i.e. in one of every few
  /// classroom sessions. More threads are for a fixed library.
  int threads = 1;
  float quad_decimate = 2.0f;   // apriltag's default speed/range trade-off
  float quad_sigma = 0.0f;
  bool refine_edges = true;
  double decode_sharpening = 0.25;
  int max_hamming = 1;          // detections with more corrected bits are dropped
};

class TagDetector {
 public:
  /// Throws ArError for an unknown family or bad options.
  explicit TagDetector(const DetectorOptions& options = {});
  ~TagDetector();
  TagDetector(const TagDetector&) = delete;
  TagDetector& operator=(const TagDetector&) = delete;

  /// Detects tags in an 8-bit gray or BGR image. Sorted by id, then by
  /// centre (x, then y), so that the output is deterministic. Throws ArError
  /// for an empty image or one of another type (apriltag itself would
  /// silently return nothing).
  std::vector<TagDetection> detect(const cv::Mat& image);

  const DetectorOptions& options() const { return options_; }
  const TagFamily& family() const { return *family_; }
  /// The underlying apriltag detector (for the benchmark's raw baseline).
  apriltag_detector* raw() const { return detector_; }

 private:
  DetectorOptions options_;
  std::unique_ptr<TagFamily> family_;
  apriltag_detector* detector_ = nullptr;
  cv::Mat gray_;
};

}  // namespace c3d::ar
