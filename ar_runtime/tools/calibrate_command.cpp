#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include <opencv2/imgcodecs.hpp>

#include "ar_commands.h"
#include "c3d/ar_runtime/ar_error.h"
#include "c3d/ar_runtime/calibration.h"

namespace c3d::ar::tools {
namespace {

struct CalibrateArgs {
  std::vector<std::string> inputs;
  std::string output;
  std::string board = "9x6";
  double square = 0.025;
  std::string rig;  // calibrate from this rig's world board of tags instead
  int min_tags = 4;
};

int run_calibrate(const CalibrateArgs& a) {
  try {
    std::vector<std::string> files;
    for (const auto& in : a.inputs) {
      if (std::filesystem::is_directory(in)) {
        std::vector<std::string> here;
        for (const auto& e : std::filesystem::directory_iterator(in))
          if (e.is_regular_file()) here.push_back(e.path().string());
        std::sort(here.begin(), here.end());
        files.insert(files.end(), here.begin(), here.end());
      } else {
        files.push_back(in);
      }
    }
    std::vector<cv::Mat> images;
    for (const auto& f : files) {
      cv::Mat im = cv::imread(f, cv::IMREAD_GRAYSCALE);
      if (im.empty()) throw ArError(f + ": not an image (or unreadable)");
      images.push_back(im);
    }
    CalibrationResult r;
    if (!a.rig.empty()) {
      const Rig rig = read_rig_file(a.rig);
      TagBoardSpec spec;
      spec.tags = rig.world;
      spec.family = rig.family;
      spec.min_tags = a.min_tags;
      r = calibrate_tag_board(images, files, spec);
    } else {
      ChessboardSpec spec;
      spec.square = a.square;
      int cols = 0, rows = 0;
      char x = 0, rest = 0;
      if (std::sscanf(a.board.c_str(), "%d%c%d%c", &cols, &x, &rows, &rest) != 3 || x != 'x')
        throw ArError("--board " + a.board + ": must be COLSxROWS of inner corners, e.g. 9x6");
      spec.inner_corners = cv::Size(cols, rows);
      r = calibrate_chessboard(images, files, spec);
    }
    write_camera_file(a.output, r.camera);
    for (std::size_t i = 0; i < r.used.size(); ++i)
      std::cout << r.used[i] << ": board found, RMS " << r.view_errors[i] << " px\n";
    for (const auto& f : r.rejected) std::cout << f << ": board not found (not used)\n";
    std::cout << "fx " << r.camera.fx << " fy " << r.camera.fy << " cx " << r.camera.cx << " cy " << r.camera.cy
              << "\navg_reprojection_error " << *r.camera.avg_reprojection_error << " px\nwrote " << a.output << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "c3d-ar calibrate: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

Runner add_calibrate_command(CLI::App& app) {
  auto args = std::make_shared<CalibrateArgs>();
  CLI::App* cmd = app.add_subcommand("calibrate", "Calibrate a camera from chessboard (or tag board) images (OpenCV)");
  cmd->add_option("images", args->inputs, "Chessboard or tag board images (or folders of them)")->required();
  cmd->add_option("-o,--output", args->output, "Camera file to write (OpenCV YAML)")->required();
  auto* square = cmd->add_option("--square", args->square, "Edge of a square in metres (default 0.025)");
  auto* board = cmd->add_option("--board", args->board, "Inner corners COLSxROWS (default 9x6)");
  auto* rig = cmd->add_option("--rig", args->rig,
                              "Calibrate from this rig's world board of AprilTags (printed with print-rig) instead "
                              "of a chessboard");
  rig->excludes(square, board);
  cmd->add_option("--min-tags", args->min_tags, "With --rig: a view counts with at least this many board tags (default 4)")
      ->needs(rig);
  return [args] { return run_calibrate(*args); };
}

}  // namespace c3d::ar::tools
