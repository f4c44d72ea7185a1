#pragma once
// An AprilTag family by name (tag36h11, tag25h9, tag16h5, tagStandard41h12),
// owned: created with apriltag's <family>_create and destroyed with it, and
// its tag images (apriltag_to_image) as OpenCV bitmaps.
#include <memory>
#include <string>

#include <opencv2/core.hpp>

struct apriltag_family;

namespace c3d::ar {

class TagFamily {
 public:
  /// Throws ArError for a family this build does not know.
  explicit TagFamily(const std::string& name);
  ~TagFamily();
  TagFamily(const TagFamily&) = delete;
  TagFamily& operator=(const TagFamily&) = delete;

  const std::string& name() const { return name_; }
  int code_count() const;
  /// Cells across the whole image (tag36h11: 10, with the white border).
  int total_width() const;
  /// Cells across the black square whose edge is a rig tag's `size` (tag36h11: 8).
  int width_at_border() const;
  /// The tag image, total_width() x total_width(), 8-bit gray (0 black,
  /// 255 white), row 0 the top row as printed. Throws ArError for an id
  /// outside the family.
  cv::Mat bitmap(int id) const;
  apriltag_family* raw() const { return family_; }

 private:
  std::string name_;
  apriltag_family* family_ = nullptr;
  void (*destroy_)(apriltag_family*) = nullptr;
};

}  // namespace c3d::ar
