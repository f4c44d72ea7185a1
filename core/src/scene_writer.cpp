#include "c3d/core/scene_writer.h"

#include "c3d/core/errors.h"
#include "c3d/core/value_fields.h"

namespace c3d {

namespace {

nlohmann::ordered_json vec(const Vec3& v) { return nlohmann::ordered_json::array({v.x(), v.y(), v.z()}); }

nlohmann::ordered_json bbox_json(const BBox& b) {
  if (b.is_empty()) return nullptr;
  return nlohmann::ordered_json::array({vec(b.min), vec(b.max)});
}

BBox point_box(const Vec3& p) {
  BBox b;
  b.add(p);
  return b;
}

/// The printed fields of a plain value, from the one table (value_fields.h).
template <class V>
void plain_fields_to_json(const V& x, nlohmann::ordered_json& o) {
  for_each_field(x, [&](const auto& field, const auto& m) {
    using M = std::decay_t<decltype(m)>;
    if (!field.printed) return;
    if constexpr (std::is_same_v<M, Vec3>) {
      o[field.name] = vec(m);
    } else if constexpr (std::is_same_v<M, Segment>) {
      if (m) {
        o["from"] = vec(m->first);
        o["to"] = vec(m->second);
      }
    } else {
      o[field.name] = m;
    }
  });
}

}  // namespace

void value_to_json(const Value& value, nlohmann::ordered_json& o) {
  std::visit(
      [&](const auto& x) {
        using T = std::decay_t<decltype(x)>;
        if constexpr (is_plain_value_v<T>) plain_fields_to_json(x, o);
        if constexpr (std::is_same_v<T, PointValue>) {
          o["bbox"] = bbox_json(point_box(x.point));
        } else if constexpr (std::is_same_v<T, LineValue> || std::is_same_v<T, CircleValue> ||
                             std::is_same_v<T, EllipseValue>) {
          o["bbox"] = bbox_json(as_curve(value)->cached_bbox());
        } else if constexpr (std::is_same_v<T, PlaneValue>) {
          o["bbox"] = bbox_json(point_box(x.point));
        } else if constexpr (std::is_same_v<T, SphereValue>) {
          o["bbox"] = bbox_json(as_surface(value)->bbox());
        } else if constexpr (std::is_same_v<T, FrameValue>) {
          o["bbox"] = bbox_json(point_box(x.origin));
        } else if constexpr (std::is_same_v<T, CurveValue>) {
          const auto& c = *x.curve;
          try {
            o["length"] = c.cached_length();
          } catch (const Undefined&) {
            o["length"] = nullptr;  // an implicit curve that could not be followed everywhere
          }
          o["start"] = vec(c.point(c.first_parameter()));
          o["end"] = vec(c.point(c.last_parameter()));
          o["closed"] = c.is_closed();
          o["bbox"] = bbox_json(c.cached_bbox());
        } else if constexpr (std::is_same_v<T, SurfaceValue>) {
          try {
            o["area"] = x.surface->cached_area();
          } catch (const Undefined&) {
            o["area"] = nullptr;
          }
          o["bbox"] = bbox_json(x.surface->cached_bbox());
        } else if constexpr (std::is_same_v<T, SolidValue>) {
          o["volume"] = x.solid->volume();
          o["area"] = x.solid->area();
          o["bbox"] = bbox_json(x.solid->bbox());
        }
      },
      value);
}

nlohmann::ordered_json object_to_json(const Construction&, const ObjectView& v) {
  nlohmann::ordered_json o = nlohmann::ordered_json::object();
  o["id"] = v.definition.id;
  o["op"] = v.definition.op->name;
  o["kind"] = std::string(kind_name(v.evaluation.kind));
  o["defined"] = v.evaluation.defined();
  if (v.evaluation.defined()) value_to_json(*v.evaluation.value, o);
  else o["reason"] = v.evaluation.reason;
  return o;
}

std::string construction_to_text(const Construction& c) {
  std::string out = "{\"objects\": [";
  bool first = true;
  for (const auto& v : c.objects()) {
    out += first ? "\n  " : ",\n  ";
    out += object_to_json(c, v).dump();
    first = false;
  }
  out += first ? "]}\n" : "\n]}\n";
  return out;
}

nlohmann::ordered_json construction_to_json(const Construction& c) {
  nlohmann::ordered_json objects = nlohmann::ordered_json::array();
  for (const auto& v : c.objects()) objects.push_back(object_to_json(c, v));
  return {{"objects", std::move(objects)}};
}

}  // namespace c3d
