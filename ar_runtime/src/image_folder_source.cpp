#include <algorithm>
#include <filesystem>

#include <opencv2/imgcodecs.hpp>

#include "c3d/ar_runtime/ar_error.h"
#include "c3d/ar_runtime/frame_source.h"

namespace c3d::ar {
namespace {

bool is_image_name(const std::filesystem::path& p) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e == ".png" || e == ".jpg" || e == ".jpeg" || e == ".bmp" || e == ".tif" || e == ".tiff" ||
         e == ".pgm" || e == ".ppm";
}

class ImageFolderSource final : public FrameSource {
 public:
  ImageFolderSource(const std::string& dir, double fps) : dir_(dir), fps_(fps) {
    if (!(fps > 0)) throw ArError("images " + dir + ": fps must be positive");
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) throw ArError("images " + dir + ": not a folder");
    for (const auto& e : std::filesystem::directory_iterator(dir))
      if (e.is_regular_file() && is_image_name(e.path())) files_.push_back(e.path().string());
    std::sort(files_.begin(), files_.end());  // name order, not the directory's
    if (files_.empty()) throw ArError("images " + dir + ": no images (.png, .jpg, ...) in the folder");
  }
  std::optional<Frame> next() override {
    if (next_ >= files_.size()) return std::nullopt;
    Frame f;
    f.image = cv::imread(files_[next_], cv::IMREAD_COLOR);
    if (f.image.empty()) throw ArError("image " + files_[next_] + ": cannot be decoded");
    f.index = static_cast<int64_t>(next_);
    f.t = static_cast<double>(next_) / fps_;
    ++next_;
    return f;
  }
  std::string describe() const override { return "images " + dir_; }
  double fps() const override { return fps_; }

 private:
  std::string dir_;
  double fps_;
  std::vector<std::string> files_;
  std::size_t next_ = 0;
};

class MemorySource final : public FrameSource {
 public:
  MemorySource(std::vector<cv::Mat> images, double fps, std::string name)
      : images_(std::move(images)), fps_(fps), name_(std::move(name)) {
    if (!(fps > 0)) throw ArError(name_ + ": fps must be positive");
  }
  std::optional<Frame> next() override {
    if (next_ >= images_.size()) return std::nullopt;
    Frame f{images_[next_], static_cast<double>(next_) / fps_, static_cast<int64_t>(next_)};
    ++next_;
    return f;
  }
  std::string describe() const override { return name_; }
  double fps() const override { return fps_; }

 private:
  std::vector<cv::Mat> images_;
  double fps_;
  std::string name_;
  std::size_t next_ = 0;
};

class NullSource final : public FrameSource {
 public:
  NullSource(int64_t count, int w, int h, double fps) : count_(count), w_(w), h_(h), fps_(fps) {
    if (!(fps > 0) || w <= 0 || h <= 0) throw ArError("null source: size and fps must be positive");
  }
  std::optional<Frame> next() override {
    if (next_ >= count_) return std::nullopt;
    Frame f{cv::Mat(h_, w_, CV_8UC3, cv::Scalar(128, 128, 128)), static_cast<double>(next_) / fps_, next_};
    ++next_;
    return f;
  }
  std::string describe() const override { return "null"; }
  double fps() const override { return fps_; }

 private:
  int64_t count_;
  int w_, h_;
  double fps_;
  int64_t next_ = 0;
};

}  // namespace

std::unique_ptr<FrameSource> open_image_folder(const std::string& dir, double fps) {
  return std::make_unique<ImageFolderSource>(dir, fps);
}

std::unique_ptr<FrameSource> make_memory_source(std::vector<cv::Mat> images, double fps) {
  return std::make_unique<MemorySource>(std::move(images), fps, "memory");
}

std::unique_ptr<FrameSource> make_null_source(int64_t count, int width, int height, double fps) {
  return std::make_unique<NullSource>(count, width, height, fps);
}

}  // namespace c3d::ar
