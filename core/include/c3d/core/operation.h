#pragma once
// One operation of the construction language: its name, fields, result kind,
// builder and help text. Every part of the system (parser, output, journal,
// PIP menus, docs) reads operations from the registry, so an operation is
// added in one place.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "c3d/core/field.h"
#include "c3d/core/value.h"

namespace c3d {

class BuildInputs;

/// Result of evaluating an object: its value, or undefined with a reason.
/// Builders return a Value or throw c3d::Undefined / c3d::InputRejected.
using Builder = std::function<Value(const BuildInputs&)>;

/// For glued points: given the object's inputs and a target position, returns
/// the new values of the fields that place it (e.g. {"t", 0.3}).
using Mover = std::function<std::vector<std::pair<std::string, FieldValue>>(
    const BuildInputs&, const Vec3& target)>;

/// The PIP menus of Construct3D (seed figures 21-22).
// Tools holds the user tools (user_tool.h), never a built-in operation.
enum class Menu : uint8_t { Points, TwoD, ThreeD, Construct, Intersect, Transform, Diffgeo, Measure, Edit, Tools };
std::string_view menu_name(Menu m);

struct OperationSpec {
  std::string name;
  /// The operation's result as people name it in a sentence (reports, the
  /// grader's diagnoses, `c3d ops`): "curvature centre", "Frenet frame". The
  /// registry makes it from the name ("curvature_circle" -> "curvature
  /// circle") when it is empty.
  std::string title;
  Menu menu = Menu::Construct;
  Kind result;  // declared kind (what an undefined object reports)
  /// Every kind the operation can produce, when its inputs decide (a point
  /// projects to a point, a curve to a curve; an intersection is a point, a
  /// line, a circle or a curve). An object of it that is undefined may then
  /// be referenced where any of these is expected; its evaluation decides,
  /// and a dependent given the wrong kind is undefined with the reason.
  /// Empty: the result is always `result`.
  KindSet results;
  std::vector<FieldSpec> fields;
  /// Alternative groups: exactly one alternative of each group must be given;
  /// an alternative is a set of field names ({"through"} or {"center","point"}).
  std::vector<std::vector<std::vector<std::string>>> one_of;
  Builder build;
  Mover move;  // set for free and glued points only
  std::string help;

  const FieldSpec* field(std::string_view name) const;
  int field_index(std::string_view name) const;  // -1 if absent
};

}  // namespace c3d
