#include "c3d/core/state_hash.h"

#include <openssl/evp.h>

#include "canonical.h"

namespace c3d {

namespace {

void append_field(std::string& out, const Construction& c, const FieldValue& f) {
  std::visit(
      [&](const auto& x) {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, std::monostate>) out += "- ";
        else if constexpr (std::is_same_v<T, Ref>) canonical::append(out, c.id_of_slot(x.slot));
        else if constexpr (std::is_same_v<T, std::vector<Ref>>) {
          out += "[ ";
          for (Ref r : x) canonical::append(out, c.id_of_slot(r.slot));
          out += "] ";
        } else if constexpr (std::is_same_v<T, std::vector<std::vector<Ref>>>) {
          out += "[ ";
          for (const auto& row : x) {
            out += "[ ";
            for (Ref r : row) canonical::append(out, c.id_of_slot(r.slot));
            out += "] ";
          }
          out += "] ";
        } else if constexpr (std::is_same_v<T, Name>) canonical::append(out, "name:" + x.text);
        else if constexpr (std::is_same_v<T, Vec3>) canonical::append(out, x);
        else if constexpr (std::is_same_v<T, Vec2>) {
          canonical::append(out, x.x());
          canonical::append(out, x.y());
        } else if constexpr (std::is_same_v<T, double>) canonical::append(out, x);
        else if constexpr (std::is_same_v<T, int64_t>) canonical::append(out, x);
        else if constexpr (std::is_same_v<T, bool>) out += x ? "true " : "false ";
        else if constexpr (std::is_same_v<T, std::string>) canonical::append(out, x);
        else if constexpr (std::is_same_v<T, std::vector<std::vector<double>>>) {
          out += "[ ";
          for (const auto& row : x) {
            out += "[ ";
            for (double d : row) canonical::append(out, d);
            out += "] ";
          }
          out += "] ";
        }
      },
      f);
}

void append_value(std::string& out, const Value& value) {
  std::visit(
      [&](const auto& x) {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, PointValue>) canonical::append(out, x.point);
        else if constexpr (std::is_same_v<T, LineValue>) {
          canonical::append(out, x.point);
          canonical::append(out, x.direction);
          if (x.segment) {
            canonical::append(out, x.segment->first);
            canonical::append(out, x.segment->second);
          }
        } else if constexpr (std::is_same_v<T, PlaneValue>) {
          canonical::append(out, x.point);
          canonical::append(out, x.normal);
        } else if constexpr (std::is_same_v<T, CircleValue>) {
          canonical::append(out, x.center);
          canonical::append(out, x.normal);
          canonical::append(out, x.x_axis);
          canonical::append(out, x.radius);
        } else if constexpr (std::is_same_v<T, EllipseValue>) {
          canonical::append(out, x.center);
          canonical::append(out, x.normal);
          canonical::append(out, x.major_direction);
          canonical::append(out, x.major_radius);
          canonical::append(out, x.minor_radius);
        } else if constexpr (std::is_same_v<T, SphereValue>) {
          canonical::append(out, x.center);
          canonical::append(out, x.radius);
        } else if constexpr (std::is_same_v<T, FrameValue>) {
          for (const Vec3* v : {&x.origin, &x.tangent, &x.normal, &x.binormal})
            canonical::append(out, *v);
          canonical::append(out, x.curvature);
          canonical::append(out, x.torsion);
        } else if constexpr (std::is_same_v<T, CurvaturesValue>) {
          for (const Vec3* v : {&x.point, &x.dir1, &x.dir2, &x.normal}) canonical::append(out, *v);
          for (double d : {x.k1, x.k2, x.gaussian, x.mean}) canonical::append(out, d);
          canonical::append(out, x.classification);
        } else if constexpr (std::is_same_v<T, ScalarValue>) canonical::append(out, x.value);
        else if constexpr (std::is_same_v<T, CurveValue>) x.curve->append_canonical(out);
        else if constexpr (std::is_same_v<T, SurfaceValue>) x.surface->append_canonical(out);
        else if constexpr (std::is_same_v<T, SolidValue>) x.solid->append_canonical(out);
      },
      value);
}

}  // namespace

std::string canonical_serialization(const Construction& c) {
  std::string out = "c3d-state 1\n";
  out += "undo_position ";
  canonical::append(out, static_cast<int64_t>(c.undo_position()));
  out += "\n";
  for (const auto& o : c.objects()) {
    const Definition& d = o.definition;
    canonical::append(out, d.id);
    canonical::append(out, d.op->name);
    for (std::size_t i = 0; i < d.fields.size(); ++i) {
      canonical::append(out, d.op->fields[i].name);
      append_field(out, c, d.fields[i]);
    }
    canonical::append(out, d.attributes.user);
    canonical::append(out, d.attributes.layer);
    out += d.attributes.visible ? "visible " : "hidden ";
    canonical::append(out, d.attributes.color.value_or(""));
    canonical::append(out, std::string(kind_name(o.evaluation.kind)));
    if (o.evaluation.defined()) append_value(out, *o.evaluation.value);
    else canonical::append(out, "undefined:" + o.evaluation.reason);
    out += "\n";
  }
  // User tools change what later commands do; a construction without any
  // serializes as it always did.
  for (const UserTool* t : c.tools()) out += "tool " + t->to_command().dump() + "\n";
  return out;
}

std::string sha256_hex(const std::string& bytes) {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int n = 0;
  EVP_Digest(bytes.data(), bytes.size(), digest, &n, EVP_sha256(), nullptr);
  static const char* hex = "0123456789abcdef";
  std::string out;
  for (unsigned int i = 0; i < n; ++i) {
    out.push_back(hex[digest[i] >> 4]);
    out.push_back(hex[digest[i] & 15]);
  }
  return out;
}

std::string state_hash(const Construction& c) { return sha256_hex(canonical_serialization(c)); }

}  // namespace c3d
