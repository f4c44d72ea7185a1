#include "c3d/core/state_hash.h"

#include <openssl/evp.h>

#include "c3d/core/value_fields.h"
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
        if constexpr (is_plain_value_v<T>) {
          // A value's vectors, then its numbers, then its texts: the order
          // the hashes of recorded journals are made in.
          for_each_field(x, [&](const auto&, const auto& m) {
            using M = std::decay_t<decltype(m)>;
            if constexpr (std::is_same_v<M, Vec3>) canonical::append(out, m);
            if constexpr (std::is_same_v<M, Segment>)
              if (m) {
                canonical::append(out, m->first);
                canonical::append(out, m->second);
              }
          });
          for_each_field(x, [&](const auto&, const auto& m) {
            if constexpr (std::is_same_v<std::decay_t<decltype(m)>, double>) canonical::append(out, m);
          });
          for_each_field(x, [&](const auto&, const auto& m) {
            if constexpr (std::is_same_v<std::decay_t<decltype(m)>, std::string>) canonical::append(out, m);
          });
        } else if constexpr (std::is_same_v<T, CurveValue>) x.curve->append_canonical(out);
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
