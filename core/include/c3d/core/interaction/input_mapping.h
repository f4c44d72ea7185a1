#pragma once
// From the selection to a command (seed 5.2: "select the required input
// elements, then press the button"). The selected objects are mapped onto the
// operation's reference fields by kind and order:
//   * alternatives (one_of) are tried in the registry's order; the first one
//     whose fields can all be filled wins (circle: `through` before
//     `center`/`point`/`plane_point`);
//   * fields are filled in declaration order; a reference takes the first
//     unused selected object of a fitting kind, a list of fixed length the
//     first n such objects, a list of variable length every remaining one,
//     a grid every remaining one arranged by the selection's row ends (or
//     n x n when no row is marked and the count is a square); when a later
//     field cannot be filled an earlier one tries its next candidate, so
//     `revolve` takes [axis line, profile curve] in either order;
//   * every selected object must be used;
//   * a button for an alternative (circle:center) tries only that one;
//   * numeric fields named like a PIP slider (parameter, angle) take the
//     slider's value; a named choice (project onto "xy") comes from the
//     button; other non-reference fields are left to their defaults, and an
//     alternative that needs one cannot be used from the PIP.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "c3d/core/kind.h"
#include "c3d/core/operation.h"

namespace c3d::interaction {

struct SelectedObject {
  std::string id;
  Kind kind;
};

struct MappingInput {
  std::vector<SelectedObject> selection;  // in selection order
  /// Row ends: selection.size() positions after which a row of a grid ends.
  std::vector<std::size_t> row_ends;
  /// Slider values by field name.
  std::map<std::string, double, std::less<>> values;
  /// The button's choice for a named field ("xy").
  std::optional<std::string> choice;
  /// The button's alternative: only the alternative (of its one_of group)
  /// holding this field is tried ("center": a circle by centre, point and
  /// plane point, although three points would also fill `through`).
  std::optional<std::string> alternative;
};

struct MappingResult {
  std::optional<nlohmann::ordered_json> command;  // {"op": ..., fields in declaration order}
  std::string error;                              // why not, for the status line
};

/// The command of `op` built from the input, or the reason it cannot be built.
MappingResult map_selection(const OperationSpec& op, const MappingInput& in);

/// "three points (through) — or center, point and plane_point (points)":
/// what to select for `op`, from its FieldSpecs.
std::string describe_inputs(const OperationSpec& op, const std::optional<std::string>& choice = {},
                            const std::optional<std::string>& alternative = {});

/// Alternatives of `op` that need their own PIP button: every alternative
/// after the first of a one_of group whose first alternative and itself are
/// both made of references only (so one selection could fill either; the
/// plain button takes the first). Each is named by its first field
/// ("center" for circle).
std::vector<std::string> alternative_buttons(const OperationSpec& op);

/// "2 points and a curve" for messages.
std::string describe_selection(const std::vector<SelectedObject>& selection);

}  // namespace c3d::interaction
