#include "c3d/ar_runtime/tag_family.h"

#include <apriltag/apriltag.h>
#include <apriltag/common/image_u8.h>
#include <apriltag/tag16h5.h>
#include <apriltag/tag25h9.h>
#include <apriltag/tag36h11.h>
#include <apriltag/tagStandard41h12.h>

#include "c3d/ar_runtime/ar_error.h"

namespace c3d::ar {

TagFamily::TagFamily(const std::string& name) : name_(name) {
  if (name == "tag36h11") {
    family_ = tag36h11_create();
    destroy_ = tag36h11_destroy;
  } else if (name == "tag25h9") {
    family_ = tag25h9_create();
    destroy_ = tag25h9_destroy;
  } else if (name == "tag16h5") {
    family_ = tag16h5_create();
    destroy_ = tag16h5_destroy;
  } else if (name == "tagStandard41h12") {
    family_ = tagStandard41h12_create();
    destroy_ = tagStandard41h12_destroy;
  } else {
    throw ArError("unknown tag family '" + name +
                  "' (known: tag36h11, tag25h9, tag16h5, tagStandard41h12)");
  }
}

TagFamily::~TagFamily() {
  if (family_) destroy_(family_);
}

int TagFamily::code_count() const { return static_cast<int>(family_->ncodes); }
int TagFamily::total_width() const { return family_->total_width; }
int TagFamily::width_at_border() const { return family_->width_at_border; }

cv::Mat TagFamily::bitmap(int id) const {
  if (id < 0 || id >= code_count())
    throw ArError("tag id " + std::to_string(id) + " is not in " + name_ + " (0.." +
                  std::to_string(code_count() - 1) + ")");
  image_u8_t* im = apriltag_to_image(family_, id);
  cv::Mat out(im->height, im->width, CV_8UC1);
  for (int y = 0; y < im->height; ++y)
    for (int x = 0; x < im->width; ++x) out.at<uint8_t>(y, x) = im->buf[y * im->stride + x];
  image_u8_destroy(im);
  return out;
}

}  // namespace c3d::ar
