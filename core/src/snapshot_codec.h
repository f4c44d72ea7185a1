#pragma once
// Internal: the JSON codec of construction snapshots (construction_snapshot.cpp;
// snapshot_capture_restore.cpp captures and restores the state with it): checked accessors that throw
// SnapshotError naming what is wrong (snapshots come from files), fields, the
// values stored exactly, and the fingerprint that checks a rebuilt value.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "c3d/core/construction_snapshot.h"
#include "c3d/core/field.h"
#include "c3d/core/kind.h"
#include "c3d/core/object.h"
#include "c3d/core/value.h"
#include "c3d/core/vec.h"

namespace c3d::snapshot_codec {

using json = nlohmann::json;

/// Throws SnapshotError("checkpoint: " + what).
[[noreturn]] void fail(const std::string& what);

/// j[key] of an object j.
const json& member(const json& j, const char* key);
/// j, an array (of n entries unless n is SIZE_MAX).
const json& array_of(const json& j, std::size_t n = SIZE_MAX);
double number(const json& j);
int64_t integer(const json& j);
const std::string& text(const json& j);
/// An index into a list of `size` (or -1 if `allow_none`).
int index_in(const json& j, std::size_t size, bool allow_none = true);
json vec(const Vec3& v);
Vec3 vec3(const json& j);

/// A definition's field; decode_field checks it against its spec and the
/// number of slots its references may name.
json encode_field(const FieldValue& f);
FieldValue decode_field(const json& j, const FieldSpec& spec, std::size_t slots);

/// A value without a geometry object (points, lines, planes, scalars, ...),
/// stored exactly; nullopt for curves, surfaces and solids (rebuilt instead).
std::optional<json> encode_plain(const Value& value);
Value decode_plain(Kind kind, const json& a);

/// SHA-256 of a rebuilt value's kind and exact geometry description.
std::string fingerprint(const Evaluation& e);

}  // namespace c3d::snapshot_codec
