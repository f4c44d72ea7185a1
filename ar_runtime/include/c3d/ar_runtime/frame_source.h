#pragma once
// Capture behind one interface: frames with the time the source gives them.
// A camera's frames carry the time since it was opened (the one place the
// runtime reads a clock, injected); a video file's its own frame times; an
// image folder's i / fps; so a run on a file is deterministic.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace c3d::ar {

struct Frame {
  cv::Mat image;     // 8-bit BGR (or gray)
  double t = 0;      // seconds since the source's first frame
  int64_t index = 0; // 0, 1, 2, ...
};

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  /// The next frame, or nullopt at the end (a file) or when the device stops.
  /// Throws ArError for a frame that cannot be read (naming it).
  virtual std::optional<Frame> next() = 0;
  /// "camera 0", "camera stream URL", "video clip.mp4", "images DIR", "null".
  virtual std::string describe() const = 0;
  /// True for a camera: times come from a clock, frames may be skipped.
  virtual bool is_live() const { return false; }
  /// Frames per second the source says it delivers (0 if unknown).
  virtual double fps() const { return 0; }
};

/// Seconds from an arbitrary origin; the live camera's clock (steady_clock by default).
using Clock = std::function<double()>;
Clock steady_clock_seconds();

/// OpenCV VideoCapture by device index; width/height 0 keep the device's
/// default. Throws ArError if it does not open.
std::unique_ptr<FrameSource> open_camera(int index, int width = 0, int height = 0, Clock clock = {});
/// A live camera by address: an IP camera or a phone's camera app
/// ("http://10.0.0.5:8080/video", "rtsp://...": FFmpeg's), or anything else
/// cv::VideoCapture opens by name (a GStreamer pipeline ending in appsink,
/// where GStreamer's plugins are installed). Live like a
/// device: frame times from `clock`, not from the stream. Throws ArError if
/// it does not open.
/// describe() names it without a user name and password ("rtsp://admin:pw@cam/"
/// is "camera stream rtsp://cam/"): it goes into the journal's header.
std::unique_ptr<FrameSource> open_camera_stream(const std::string& url, int width = 0, int height = 0,
                                                Clock clock = {});
/// `url` without the user name and password of its authority, if any.
std::string without_credentials(const std::string& url);
/// A video file; frame times from the file (CAP_PROP_POS_MSEC), or i / fps
/// where the container gives none. Throws ArError if it does not open.
std::unique_ptr<FrameSource> open_video_file(const std::string& path);
/// The images of a folder (.png .jpg .jpeg .bmp .tif .tiff .pgm .ppm) in name
/// order, frame i at i / fps. Throws ArError for a missing or empty folder;
/// next() throws for an image that does not decode.
std::unique_ptr<FrameSource> open_image_folder(const std::string& dir, double fps = 30);
/// `count` uniform gray frames of the given size at i / fps (headless runs, tests).
std::unique_ptr<FrameSource> make_null_source(int64_t count, int width = 640, int height = 480, double fps = 30);
/// Given images at i / fps (tests, the synthetic camera).
std::unique_ptr<FrameSource> make_memory_source(std::vector<cv::Mat> images, double fps = 30);

}  // namespace c3d::ar
