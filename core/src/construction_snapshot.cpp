#include "snapshot_codec.h"

#include <algorithm>
#include <map>
#include <optional>
#include <unordered_map>
#include <unordered_set>

#include "c3d/core/state_hash.h"
#include "c3d/core/value_fields.h"
#include "command_parser.h"

namespace c3d {

// A snapshot is a line "c3d-construction-snapshot <version> <SHA-256 of the
// rest>", a newline, and one JSON object:
//   {"format": "c3d-construction-snapshot", "version": 1, "hash": <state hash>,
//    "slot_ids": [id of every slot, live or not], "auto_id": n, "cursor": n,
//    "definitions": [{"id", "op", "fields": [field...], "attributes": [user, layer, visible, color]}],
//    "evaluations": [{"kind", "reason"} | {"kind", "value": [...]} |
//                    {"kind", "definition": d, "inputs": [e...], "previous": e|-1,
//                     "fingerprint", "probe"?: [x, y, z]}],
//    "slots": [[d, e] | null per slot],
//    "history": [{"changes": [[slot, before d, before e, after d, after e]...],
//                 "auto_id_before": n, "auto_id_after": n, "drag": token, "root": slot}],
//    "tools": [define_tool command in its steps form...] (only when there are user tools)}
// Indices refer to "definitions" and "evaluations"; -1 is none. Evaluations
// are listed in the order the history created them, so the inputs and the
// previous evaluation of a rebuilt one always come before it.
//
// This file is the format's codec; capture and restore, and how a restore
// rebuilds values by provenance, are in snapshot_capture_restore.cpp.

using json = nlohmann::json;

namespace snapshot_codec {

[[noreturn]] void fail(const std::string& what) { throw SnapshotError("checkpoint: " + what); }

// ---- decoding helpers (every access checked: snapshots come from files) ----

const json& member(const json& j, const char* key) {
  if (!j.is_object()) fail("expected an object holding '" + std::string(key) + "'");
  auto it = j.find(key);
  if (it == j.end()) fail("missing '" + std::string(key) + "'");
  return *it;
}
const json& array_of(const json& j, std::size_t n) {
  if (!j.is_array() || (n != SIZE_MAX && j.size() != n))
    fail(n == SIZE_MAX ? "expected an array" : "expected an array of " + std::to_string(n));
  return j;
}
double number(const json& j) {
  if (!j.is_number()) fail("expected a number");
  return j.get<double>();
}
int64_t integer(const json& j) {
  if (!j.is_number_integer()) fail("expected an integer");
  return j.get<int64_t>();
}
const std::string& text(const json& j) {
  if (!j.is_string()) fail("expected a string");
  return j.get_ref<const std::string&>();
}
/// An index into a list of `size` (or -1 if `allow_none`).
int index_in(const json& j, std::size_t size, bool allow_none) {
  const int64_t i = integer(j);
  if ((i == -1 && allow_none) || (i >= 0 && static_cast<uint64_t>(i) < size))
    return static_cast<int>(i);
  fail("index " + std::to_string(i) + " out of range");
}
json vec(const Vec3& v) { return json::array({v.x(), v.y(), v.z()}); }
Vec3 vec3(const json& j) {
  array_of(j, 3);
  return Vec3(number(j[0]), number(j[1]), number(j[2]));
}

// ---- fields ----

json encode_field(const FieldValue& f) {
  return std::visit(
      [](const auto& x) -> json {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, std::monostate>) return nullptr;
        else if constexpr (std::is_same_v<T, Ref>) return json::array({"ref", x.slot});
        else if constexpr (std::is_same_v<T, std::vector<Ref>>) {
          json a = json::array();
          for (Ref r : x) a.push_back(r.slot);
          return json::array({"refs", a});
        } else if constexpr (std::is_same_v<T, std::vector<std::vector<Ref>>>) {
          json grid = json::array();
          for (const auto& row : x) {
            json a = json::array();
            for (Ref r : row) a.push_back(r.slot);
            grid.push_back(a);
          }
          return json::array({"ref_grid", grid});
        } else if constexpr (std::is_same_v<T, Name>) return json::array({"name", x.text});
        else if constexpr (std::is_same_v<T, Vec3>) return json::array({"vec3", vec(x)});
        else if constexpr (std::is_same_v<T, Vec2>)
          return json::array({"vec2", json::array({x.x(), x.y()})});
        else if constexpr (std::is_same_v<T, double>) return json::array({"number", x});
        else if constexpr (std::is_same_v<T, int64_t>) return json::array({"integer", x});
        else if constexpr (std::is_same_v<T, bool>) return json::array({"bool", x});
        else if constexpr (std::is_same_v<T, std::string>) return json::array({"text", x});
        else return json::array({"number_grid", x});
      },
      f);
}

FieldValue decode_field(const json& j, const FieldSpec& spec, std::size_t slots) {
  if (j.is_null()) return std::monostate{};
  array_of(j, 2);
  const std::string& tag = text(j[0]);
  const json& v = j[1];
  auto ref = [&](const json& r) { return Ref{index_in(r, slots, false)}; };
  auto refs = [&](const json& a) {
    std::vector<Ref> out;
    for (const auto& r : array_of(a)) out.push_back(ref(r));
    return out;
  };
  auto expect = [&](std::initializer_list<FieldType> types) {
    if (std::find(types.begin(), types.end(), spec.type) == types.end())
      fail("field '" + spec.name + "' holds a " + tag + " its operation does not take");
  };
  if (tag == "ref") return expect({FieldType::Ref, FieldType::RefOrName}), ref(v);
  if (tag == "refs") return expect({FieldType::RefList}), refs(v);
  if (tag == "ref_grid") {
    expect({FieldType::RefGrid});
    std::vector<std::vector<Ref>> grid;
    for (const auto& row : array_of(v)) grid.push_back(refs(row));
    return grid;
  }
  if (tag == "name") return expect({FieldType::RefOrName}), Name{text(v)};
  if (tag == "vec3") return expect({FieldType::Vec3}), vec3(v);
  if (tag == "vec2") {
    expect({FieldType::Vec2});
    array_of(v, 2);
    return Vec2(number(v[0]), number(v[1]));
  }
  if (tag == "number") return expect({FieldType::Number}), number(v);
  if (tag == "integer") return expect({FieldType::Integer}), integer(v);
  if (tag == "bool") {
    expect({FieldType::Bool});
    if (!v.is_boolean()) fail("expected a boolean");
    return v.get<bool>();
  }
  if (tag == "text") return expect({FieldType::Text}), text(v);
  if (tag == "number_grid") {
    expect({FieldType::NumberGrid});
    std::vector<std::vector<double>> grid;
    for (const auto& row : array_of(v)) {
      grid.emplace_back();
      for (const auto& x : array_of(row)) grid.back().push_back(number(x));
    }
    return grid;
  }
  fail("unknown field tag '" + tag + "'");
}

// ---- values without geometry objects, stored exactly ----

std::optional<json> encode_plain(const Value& value) {
  return std::visit(
      [](const auto& x) -> std::optional<json> {
        using T = std::decay_t<decltype(x)>;
        if constexpr (is_plain_value_v<T>) {
          json a = json::array();
          for_each_field(x, [&](const auto&, const auto& m) {
            using M = std::decay_t<decltype(m)>;
            if constexpr (std::is_same_v<M, Vec3>) {
              a.push_back(vec(m));
            } else if constexpr (std::is_same_v<M, Segment>) {
              if (m) {
                a.push_back(vec(m->first));
                a.push_back(vec(m->second));
              }
            } else {
              a.push_back(m);
            }
          });
          return a;
        } else {
          return std::nullopt;  // curves, surfaces, solids: by provenance
        }
      },
      value);
}

/// A value of type V from its entries, in the table's order; the line's
/// segment is there when two more entries are.
template <class V>
Value decode_fields(Kind kind, const json& a) {
  std::size_t fixed = 0;
  bool optional = false;
  const V probe{};
  for_each_field(probe, [&](const auto&, const auto& m) {
    if constexpr (std::is_same_v<std::decay_t<decltype(m)>, Segment>) optional = true;
    else ++fixed;
  });
  const bool with_optional = optional && a.size() == fixed + 2;
  if (a.size() != fixed && !with_optional)
    fail("a " + std::string(kind_name(kind)) + " value needs " + std::to_string(fixed) +
         (optional ? " or " + std::to_string(fixed + 2) : "") + " entries");
  V x{};
  std::size_t i = 0;
  for_each_field(x, [&](const auto&, auto& m) {
    using M = std::decay_t<decltype(m)>;
    if constexpr (std::is_same_v<M, Vec3>) {
      m = vec3(a[i++]);
    } else if constexpr (std::is_same_v<M, double>) {
      m = number(a[i++]);
    } else if constexpr (std::is_same_v<M, std::string>) {
      m = text(a[i++]);
    } else if constexpr (std::is_same_v<M, Segment>) {
      if (with_optional) {
        m = std::make_pair(vec3(a[i]), vec3(a[i + 1]));
        i += 2;
      }
    }
  });
  return x;
}

Value decode_plain(Kind kind, const json& a) {
  array_of(a);
  switch (kind) {
    case Kind::Point: return decode_fields<PointValue>(kind, a);
    case Kind::Line: return decode_fields<LineValue>(kind, a);
    case Kind::Plane: return decode_fields<PlaneValue>(kind, a);
    case Kind::Circle: return decode_fields<CircleValue>(kind, a);
    case Kind::Ellipse: return decode_fields<EllipseValue>(kind, a);
    case Kind::Sphere: return decode_fields<SphereValue>(kind, a);
    case Kind::Frame: return decode_fields<FrameValue>(kind, a);
    case Kind::Curvatures: return decode_fields<CurvaturesValue>(kind, a);
    case Kind::Scalar: return decode_fields<ScalarValue>(kind, a);
    default: fail("a " + std::string(kind_name(kind)) + " is not stored by value");
  }
}

/// SHA-256 of a rebuilt value's kind and exact geometry description.
std::string fingerprint(const Evaluation& e) {
  std::string s(kind_name(e.kind));
  s += ' ';
  if (e.value)
    std::visit(
        [&](const auto& x) {
          using T = std::decay_t<decltype(x)>;
          if constexpr (std::is_same_v<T, CurveValue>) x.curve->append_canonical(s);
          else if constexpr (std::is_same_v<T, SurfaceValue>) x.surface->append_canonical(s);
          else if constexpr (std::is_same_v<T, SolidValue>) x.solid->append_canonical(s);
        },
        *e.value);
  else
    s += "undefined:" + e.reason;
  return sha256_hex(s);
}

}  // namespace snapshot_codec

}  // namespace c3d
