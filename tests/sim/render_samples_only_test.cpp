// A session of tracker samples only is drawn like the recording it was cut
// from: the construction the samples build, the observer camera framed on it
// (not on an empty construction), the same PNG bytes at the end.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "c3d/core/journal/journal_open.h"
#include "c3d/core/journal/session_jsonl.h"
#include "c3d/core/state_hash.h"
#include "c3d/sim/render/session_player.h"

namespace c3d::sim::render {
namespace {

namespace fs = std::filesystem;

const fs::path kRecording = fs::path(C3D_SOURCE_DIR) / "recordings" / "sessions" / "synth" / "frenet_frame.sqlite";

std::string bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// The recording's header and samples as JSON Lines.
std::string samples_only(const journal::JournalReader& reader) {
  std::string out = journal::session_header_line(reader.header()) + "\n";
  reader.for_each(0, [&](std::size_t, const journal::Record& r) {
    if (std::holds_alternative<journal::Sample>(r)) out += journal::session_record_line(r) + "\n";
    return true;
  });
  return out;
}

TEST(RenderSamplesOnly, TheObserverSeesWhatTheSamplesBuiltFramedAsTheRecording) {
  const fs::path dir = fs::path(C3D_BINARY_DIR) / "render_test_out" / ("samples-only-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  auto recording = journal::open_journal_reader(kRecording.string());
  const fs::path cut = dir / "samples.jsonl";
  std::ofstream(cut, std::ios::binary) << samples_only(*recording);

  // In process: the player draws the construction the samples build.
  auto reader = journal::open_journal_reader(cut.string());
  SessionPlayer player(*reader);
  EXPECT_EQ(player.ui_source(), UiSource::Layer);
  player.advance_to(1e9);
  SessionPlayer recorded(*recording);
  recorded.advance_to(1e9);
  EXPECT_GT(player.construction().size(), 0u);
  EXPECT_EQ(state_hash(player.construction()), state_hash(recorded.construction()));

  // Through c3d-sim: the observer's last frame is the recording's, to the byte.
  for (const auto& [session, out] : {std::pair{cut, dir / "cut"}, std::pair{kRecording, dir / "full"}}) {
    const std::string cmd = std::string("env -u DISPLAY -u WAYLAND_DISPLAY ") + C3D_SIM_BINARY + " replay " +
                            session.string() + " -o " + out.string() +
                            " --view observer --snapshot end --size 320x240 -q > /dev/null 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  }
  const std::string a = bytes_of(dir / "cut" / "snapshot_end.png"), b = bytes_of(dir / "full" / "snapshot_end.png");
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a, b);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace c3d::sim::render
