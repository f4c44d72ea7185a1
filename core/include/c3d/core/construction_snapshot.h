#pragma once
// Checkpoints of a construction: its whole state (objects, the undo history
// with every earlier version of every object, the undo position, the auto-id
// counter) as bytes, and the restoration of that state such that every later
// command - undos reaching before the checkpoint included - gives the same
// state hashes as in the original run.
//
// Values without a geometry object (points, lines, planes, circles, ellipses,
// spheres, frames, curvatures, scalars) and undefined objects are stored
// exactly. Curves, surfaces and solids are stored by provenance: the
// definition, the evaluations of its inputs at the time and the previous
// evaluation (for intersections that follow their branch), so that restoring
// re-runs the builder on exactly the inputs it had, with a fingerprint (SHA-256
// of the geometry's canonical description) that the rebuilt geometry must
// match. Live objects are rebuilt at restore; geometry that only undo or redo
// can bring back is rebuilt when prepare() sees that undo or redo coming.
// Format and design: docs/journal.md "Checkpoints".
#include <cstddef>
#include <memory>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "c3d/core/construction.h"
#include "c3d/core/errors.h"

namespace c3d {

/// A snapshot that cannot be read or does not restore exactly (not a snapshot,
/// other version, unknown op, geometry that rebuilds differently).
class SnapshotError : public Error {
 public:
  using Error::Error;
};

/// Version of the snapshot format (written into every snapshot).
inline constexpr int kSnapshotVersion = 1;

class ConstructionSnapshot {
 public:
  /// The whole state of `c` as bytes (JSON text). Cost proportional to the
  /// history (every version of every object the undo history holds).
  static std::string capture(const Construction& c);

  /// Replaces the whole state of `c` (which must use the registry the
  /// snapshot was taken with) with the snapshot's and checks that its state
  /// hash equals the captured one (and `expected_hash`, if given: the hash a
  /// journal recorded for the checkpoint). Throws SnapshotError and leaves `c` empty
  /// (as if new) if the bytes are not a snapshot or do not restore exactly.
  /// The returned handle rebuilds the history's remaining geometry: keep it
  /// while `c` may undo or redo, and call prepare() before every command, or
  /// materialize_all() once.
  static ConstructionSnapshot restore(Construction& c, std::string_view bytes,
                                      std::string_view expected_hash = {});

  ConstructionSnapshot(ConstructionSnapshot&&) noexcept;
  ConstructionSnapshot& operator=(ConstructionSnapshot&&) noexcept;
  ~ConstructionSnapshot();

  /// Rebuilds what `command`, about to be applied to the construction, brings
  /// back (the befores of an undo, the afters of a redo). Throws SnapshotError
  /// if that geometry does not rebuild to its fingerprint.
  void prepare(const nlohmann::json& command);
  /// Rebuilds every remaining curve, surface and solid of the history.
  void materialize_all();
  /// Evaluations of the history not rebuilt yet.
  std::size_t pending() const;

 private:
  struct Impl;
  explicit ConstructionSnapshot(std::unique_ptr<Impl> impl);
  static void reset(Construction& c);
  static void install(Construction& c, Impl& impl);
  static void materialize(Construction& c, Impl& impl, std::size_t eval);
  static void materialize_entry(Construction& c, Impl& impl, std::size_t entry, bool befores);
  std::unique_ptr<Impl> impl_;
};

}  // namespace c3d
