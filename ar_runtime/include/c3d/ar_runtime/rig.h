#pragma once
// The rig file of shared/spec/rig.md: which tags form the world anchor (a
// board on the desk defining the world frame), and which belong to each
// device (pen, PIP, further trackables), given in the device's own frame.
// The pen's tip offset is its tags' centres: the pen frame's origin is the
// tip. docs/ar.md documents the file and the project's additions
// ("button", "camera_device" defaulting to hmd0).
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include <nlohmann/json.hpp>

#include "c3d/core/vec.h"

namespace c3d::ar {

/// One printed tag: its frame in the frame of its owner (world or device).
struct RigTag {
  int id = 0;
  double size = 0;            // edge of the black square, metres
  Vec3 center = Vec3::Zero();
  Vec3 x = Vec3::UnitX();     // left to right edge as printed (unit)
  Vec3 y = Vec3::UnitY();     // bottom to top edge as printed (unit, orthogonal to x)

  /// Tag frame (x, y, face normal x*y) to owner frame.
  Eigen::Isometry3d owner_from_tag() const;
  /// The black square's corners in the owner frame, in TagDetection's order
  /// (top-left, top-right, bottom-right, bottom-left as printed).
  std::array<Vec3, 4> corners() const;
};

/// A device of the rig: pen0, pip0, ... with its tags.
struct RigDevice {
  std::string name;
  std::vector<RigTag> tags;
  /// The pen's button as a second marker: pressed while this tag is seen
  /// (or, with button_when_hidden, while it is not seen but the device is).
  std::optional<int> button_tag;
  bool button_when_hidden = false;
  /// Where the button marker is printed (optional: only the synthetic
  /// camera needs it to draw the marker).
  std::optional<RigTag> button_placement;
};

struct Rig {
  std::string family = "tag36h11";
  std::vector<RigTag> world;
  std::vector<RigDevice> devices;   // sorted by name
  std::string camera_device = "hmd0";

  const RigDevice* device(const std::string& name) const;
  /// The canonical JSON form (journaled in the session header).
  nlohmann::ordered_json to_json() const;
};

/// Parses and checks a rig; throws ArError naming `source` and the entry
/// (unknown family, duplicate tag id, a size that is not positive, axes that
/// are not unit or not orthogonal, a bad device name, ...).
Rig parse_rig(const nlohmann::ordered_json& j, const std::string& source = "rig");
/// Reads a rig file (JSON).
Rig read_rig_file(const std::string& path);

}  // namespace c3d::ar
