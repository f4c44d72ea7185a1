// A live camera by address (`--camera-url`): what a phone's camera app or an
// IP camera serves, MJPEG over HTTP (multipart/x-mixed-replace), played here
// by a small server on the loopback interface from painted frames of the
// desk. The live source reads every frame with its clock's times, and
// `c3d-ar run --camera-url` tracks it into a journal that replays: the one
// live path a test can drive without a camera device.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <thread>

#include <opencv2/imgcodecs.hpp>

#include "ar_test_support.h"
#include "ar_tool_support.h"
#include "c3d/ar_runtime/ar_error.h"
#include "c3d/ar_runtime/frame_source.h"
#include "c3d/ar_runtime/tag_detector.h"
#include "c3d/core/journal/journal_open.h"
#include "test_helpers.h"

namespace c3d::ar {
namespace {

namespace fs = std::filesystem;

/// Serves `jpegs` once as an MJPEG stream to the first client, then closes.
class MjpegServer {
 public:
  explicit MjpegServer(std::vector<std::vector<uchar>> jpegs) : jpegs_(std::move(jpegs)) {
    listener_ = socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    addr.sin_port = 0;  // any free port
    if (listener_ < 0 || bind(listener_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 ||
        listen(listener_, 1) != 0)
      throw std::runtime_error("cannot listen on the loopback interface");
    socklen_t len = sizeof addr;
    getsockname(listener_, reinterpret_cast<sockaddr*>(&addr), &len);
    port_ = ntohs(addr.sin_port);
    thread_ = std::thread([this] { serve(); });
  }
  ~MjpegServer() {
    shutdown(listener_, SHUT_RDWR);
    close(listener_);
    thread_.join();
  }
  std::string url() const { return "http://127.0.0.1:" + std::to_string(port_) + "/video"; }
  int frames_sent() const { return sent_; }

 private:
  void serve() {
    const int client = accept(listener_, nullptr, nullptr);
    if (client < 0) return;
    char request[4096];
    (void)!recv(client, request, sizeof request, 0);  // one GET; its details do not matter here
    const std::string head =
        "HTTP/1.0 200 OK\r\nContent-Type: multipart/x-mixed-replace; boundary=frame\r\nCache-Control: no-cache\r\n\r\n";
    bool ok = send_all(client, head.data(), head.size());
    for (const auto& jpeg : jpegs_) {
      if (!ok) break;
      const std::string part =
          "--frame\r\nContent-Type: image/jpeg\r\nContent-Length: " + std::to_string(jpeg.size()) + "\r\n\r\n";
      ok = send_all(client, part.data(), part.size()) &&
           send_all(client, reinterpret_cast<const char*>(jpeg.data()), jpeg.size()) && send_all(client, "\r\n", 2);
      if (ok) ++sent_;
    }
    close(client);
  }
  static bool send_all(int fd, const char* data, std::size_t n) {
    while (n > 0) {
      const ssize_t k = send(fd, data, n, MSG_NOSIGNAL);
      if (k <= 0) return false;
      data += k;
      n -= static_cast<std::size_t>(k);
    }
    return true;
  }

  std::vector<std::vector<uchar>> jpegs_;
  int listener_ = -1;
  int port_ = 0;
  std::atomic<int> sent_{0};
  std::thread thread_;
};

/// The desk from a head camera sweeping sideways, pen and PIP in view.
std::vector<cv::Mat> desk_frames(const Rig& rig, const CameraModel& cam, int count) {
  const TagScene scene(rig);
  std::vector<cv::Mat> out;
  for (int i = 0; i < count; ++i) {
    const auto world_from_camera = camera_looking_at({-0.03 + 0.002 * i, -0.38, 0.33}, {0.0, -0.03, 0});
    out.push_back(test::paint_rig(scene, cam, world_from_camera,
                                  {{"pen0", test::pose({-0.12, 0.05, 0.06}, 25)},
                                   {"pip0", test::pose({0.1, -0.14, 0.03}, -15)}}));
  }
  return out;
}

std::vector<std::vector<uchar>> as_jpegs(const std::vector<cv::Mat>& frames) {
  std::vector<std::vector<uchar>> out;
  for (const auto& f : frames) {
    std::vector<uchar> jpeg;
    cv::imencode(".jpg", f, jpeg, {cv::IMWRITE_JPEG_QUALITY, 92});
    out.push_back(std::move(jpeg));
  }
  return out;
}

TEST(ArCameraStream, AnMjpegStreamIsReadFrameByFrameWithTheClocksTimes) {
  const Rig rig = test::example_rig();
  const CameraModel cam = test::test_camera();
  const auto frames_painted = desk_frames(rig, cam, 12);
  MjpegServer server(as_jpegs(frames_painted));
  int ticks = 0;
  auto source = open_camera_stream(server.url(), 0, 0, [&] { return 100.0 + 0.04 * ticks++; });
  EXPECT_TRUE(source->is_live());
  EXPECT_EQ(source->describe(), "camera stream " + server.url());
  TagDetector detector;
  int frames = 0;
  while (const auto f = source->next()) {
    EXPECT_EQ(f->index, frames);
    EXPECT_NEAR(f->t, 0.04 * frames, 1e-12);  // the clock's, from the first frame
    EXPECT_EQ(f->image.cols, 640);
    EXPECT_EQ(f->image.rows, 480);
    // The tags of the painted frame, where it had them (JPEG moves corners by a fraction of a pixel).
    const auto got = detector.detect(f->image);
    const auto painted = detector.detect(frames_painted[static_cast<std::size_t>(frames)]);
    ASSERT_EQ(got.size(), painted.size()) << "frame " << frames;
    EXPECT_GE(got.size(), 6u);
    for (std::size_t k = 0; k < got.size(); ++k) {
      EXPECT_EQ(got[k].id, painted[k].id);
      for (int c = 0; c < 4; ++c) EXPECT_LT(cv::norm(got[k].corners[c] - painted[k].corners[c]), 0.5) << "frame " << frames;
    }
    ++frames;
  }
  EXPECT_EQ(frames, 12);
  EXPECT_EQ(server.frames_sent(), 12);
}

TEST(ArCameraStream, AnAddressIsNamedWithoutItsPassword) {
  // The name goes into the journal's header, which students hand in.
  EXPECT_EQ(without_credentials("rtsp://admin:secret@10.0.0.7:554/stream1"), "rtsp://10.0.0.7:554/stream1");
  EXPECT_EQ(without_credentials("http://user@cam.local/video"), "http://cam.local/video");
  EXPECT_EQ(without_credentials("http://10.0.0.5:8080/video"), "http://10.0.0.5:8080/video");
  EXPECT_EQ(without_credentials("http://10.0.0.5:8080/v@ideo"), "http://10.0.0.5:8080/v@ideo");  // '@' in the path
  EXPECT_EQ(without_credentials("rtsp://a:b@host"), "rtsp://host");
  EXPECT_EQ(without_credentials("videotestsrc ! appsink"), "videotestsrc ! appsink");
  try {
    open_camera_stream("http://admin:secret@127.0.0.1:1/video");
    ADD_FAILURE() << "opened";
  } catch (const ArError& e) {
    EXPECT_EQ(std::string(e.what()).find("secret"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("camera stream http://127.0.0.1:1/video does not open"), std::string::npos)
        << e.what();
  }
}

TEST(ArCameraStream, AnAddressThatServesNothingIsAnErrorNamingIt) {
  // A port nobody listens on: the server is gone before the source opens.
  std::string url;
  { url = MjpegServer({}).url(); }
  try {
    open_camera_stream(url);
    ADD_FAILURE() << url << " opened";
  } catch (const ArError& e) {
    EXPECT_NE(std::string(e.what()).find("camera stream " + url + " does not open"), std::string::npos) << e.what();
  }
  EXPECT_THROW(open_camera_stream(""), ArError);
}

TEST(ArCameraStream, RunTracksALiveStreamIntoAJournalThatReplays) {
  ASSERT_TRUE(fs::exists(test::kArTool)) << "build the c3d-ar target";
  const std::string rig_file = std::string(C3D_SOURCE_DIR) + "/recordings/ar/example_rig.json";
  const std::string cam_file = std::string(C3D_SOURCE_DIR) + "/recordings/ar/webcam_640x480_uncalibrated.yml";
  MjpegServer server(as_jpegs(desk_frames(read_rig_file(rig_file), read_camera_file(cam_file), 20)));
  c3d::test::TempDir dir;
  const std::string journal = (dir.path() / "live.sqlite").string();
  const test::ToolRun r = test::run_tool(test::kArTool + " run --camera-url " + server.url() + " --calib " + cam_file +
                                         " --rig " + rig_file + " --record " + journal);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("frames 20 (board tracked in 20)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("latency mean"), std::string::npos) << r.out;  // a live run is timed
  const auto replay = c3d::test::run_c3d("replay --verify " + journal, dir);
  EXPECT_EQ(replay.exit_code, 0) << replay.out << replay.err;
  const auto header = journal::open_journal_reader(journal)->header();
  EXPECT_EQ(header.fields["source"], "camera stream " + server.url());
  // Two sources at once is a usage error.
  EXPECT_EQ(test::run_tool(test::kArTool + " run --camera-url " + server.url() + " --camera 0 --calib " + cam_file +
                           " --rig " + rig_file)
                .code,
            2);
}

TEST(ArCameraStream, AStreamOfAnotherSizeThanTheCalibrationIsAnErrorAndTheJournalStaysIntact) {
  // A camera that ignores the requested size: the run stops at its first
  // frame with a message saying both sizes; what was journaled verifies.
  ASSERT_TRUE(fs::exists(test::kArTool)) << "build the c3d-ar target";
  const std::string rig_file = std::string(C3D_SOURCE_DIR) + "/recordings/ar/example_rig.json";
  const std::string cam_file = std::string(C3D_SOURCE_DIR) + "/recordings/ar/webcam_640x480_uncalibrated.yml";
  MjpegServer server(as_jpegs(desk_frames(read_rig_file(rig_file), test::test_camera(1280, 720), 3)));
  c3d::test::TempDir dir;
  const std::string journal = (dir.path() / "wrong.sqlite").string();
  const test::ToolRun r = test::run_tool(test::kArTool + " run --camera-url " + server.url() + " --calib " + cam_file +
                                         " --rig " + rig_file + " --record " + journal);
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("frame 0 is 1280x720, the camera file says 640x480 (calibrate at the size the camera delivers)"),
            std::string::npos)
      << r.out;
  ASSERT_TRUE(fs::exists(journal));
  const auto verify = c3d::test::run_c3d("journal verify " + journal, dir);
  EXPECT_EQ(verify.exit_code, 0) << verify.out << verify.err;
}

}  // namespace
}  // namespace c3d::ar
