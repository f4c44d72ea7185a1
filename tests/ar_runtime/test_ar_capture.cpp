// Capture sources: frame times come from the source (a video's own times, a
// folder's i / fps), folders are read in name order, and what cannot be
// opened or decoded is an error naming it.
#include <filesystem>
#include <fstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "ar_test_support.h"
#include "c3d/ar_runtime/ar_error.h"
#include "c3d/ar_runtime/frame_source.h"

namespace c3d::ar {
namespace {

namespace fs = std::filesystem;

struct TempDir {
  fs::path path;
  TempDir() : path(fs::temp_directory_path() / ("c3d_ar_capture_" + std::to_string(getpid()) + "_" +
                                                ::testing::UnitTest::GetInstance()->current_test_info()->name())) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

cv::Mat numbered(int i) {
  cv::Mat m(120, 160, CV_8UC3, cv::Scalar(20 * i, 0, 0));
  return m;
}

TEST(ArCapture, VideoFileFramesCarryTheFilesOwnTimes) {
  TempDir dir;
  const std::string path = (dir.path / "clip.avi").string();
  {
    cv::VideoWriter w(path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 25, cv::Size(160, 120));
    ASSERT_TRUE(w.isOpened());
    for (int i = 0; i < 8; ++i) w.write(numbered(i));
  }
  for (int run = 0; run < 2; ++run) {  // the same times on every run
    auto src = open_video_file(path);
    EXPECT_DOUBLE_EQ(src->fps(), 25.0);
    EXPECT_FALSE(src->is_live());
    int n = 0;
    while (auto f = src->next()) {
      EXPECT_EQ(f->index, n);
      EXPECT_NEAR(f->t, n / 25.0, 1e-6);
      EXPECT_EQ(f->image.cols, 160);
      ++n;
    }
    EXPECT_EQ(n, 8);
  }
  EXPECT_THROW(open_video_file((dir.path / "missing.avi").string()), ArError);
  std::ofstream((dir.path / "junk.avi").string()) << "not a video";
  EXPECT_THROW(open_video_file((dir.path / "junk.avi").string()), ArError);
}

TEST(ArCapture, ImageFolderInNameOrderAtIOverFps) {
  TempDir dir;
  // Written out of order, with a file that is not an image and one that pretends to be.
  for (int i : {2, 0, 1}) cv::imwrite((dir.path / ("img_" + std::to_string(i) + ".png")).string(), numbered(i));
  std::ofstream((dir.path / "notes.txt").string()) << "ignored";
  auto src = open_image_folder(dir.path.string(), 10);
  for (int i = 0; i < 3; ++i) {
    auto f = src->next();
    ASSERT_TRUE(f.has_value());
    EXPECT_EQ(f->index, i);
    EXPECT_DOUBLE_EQ(f->t, i / 10.0);
    EXPECT_EQ(f->image.at<cv::Vec3b>(0, 0)[0], 20 * i);
  }
  EXPECT_FALSE(src->next().has_value());
  std::ofstream((dir.path / "img_3.png").string()) << "broken";
  auto again = open_image_folder(dir.path.string(), 10);
  for (int i = 0; i < 3; ++i) again->next();
  try {
    again->next();
    FAIL() << "no error";
  } catch (const ArError& e) {
    EXPECT_NE(std::string(e.what()).find("img_3.png"), std::string::npos) << e.what();
  }
  const fs::path empty = dir.path / "empty";
  fs::create_directories(empty);
  EXPECT_THROW(open_image_folder(empty.string()), ArError);
  EXPECT_THROW(open_image_folder((dir.path / "nowhere").string()), ArError);
  EXPECT_THROW(open_image_folder(dir.path.string(), 0), ArError);
}

TEST(ArCapture, NullAndMemorySources) {
  auto null = make_null_source(3, 64, 48, 20);
  int n = 0;
  while (auto f = null->next()) {
    EXPECT_EQ(f->image.size(), cv::Size(64, 48));
    EXPECT_DOUBLE_EQ(f->t, n / 20.0);
    ++n;
  }
  EXPECT_EQ(n, 3);
  EXPECT_EQ(null->describe(), "null");
  auto mem = make_memory_source({numbered(1), numbered(2)}, 50);
  EXPECT_DOUBLE_EQ(mem->next()->t, 0.0);
  EXPECT_DOUBLE_EQ(mem->next()->t, 0.02);
  EXPECT_FALSE(mem->next().has_value());
}

TEST(ArCapture, ACameraThatIsNotThereIsAnError) {
  EXPECT_THROW(open_camera(97), ArError);
}

}  // namespace
}  // namespace c3d::ar
