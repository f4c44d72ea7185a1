#include "c3d/core/build_inputs.h"

namespace c3d {

namespace {
[[noreturn]] void missing(std::string_view field) {
  throw Error("internal: builder read field '" + std::string(field) + "' which is not set");
}
}  // namespace

bool BuildInputs::has(std::string_view field) const {
  const int i = op_.field_index(field);
  return i >= 0 && !std::holds_alternative<std::monostate>(fields_[i]);
}

const FieldValue& BuildInputs::raw(std::string_view field) const {
  const int i = op_.field_index(field);
  if (i < 0) missing(field);
  if (std::holds_alternative<std::monostate>(fields_[i])) return op_.fields[i].default_value;
  return fields_[i];
}

const Value& BuildInputs::resolve(Ref r) const {
  const Value* v = resolve_(r.slot);
  if (!v) throw Undefined("its input '" + id_of_(r.slot) + "' is undefined");
  return *v;
}

const Value& BuildInputs::ref(std::string_view field) const {
  const auto* r = std::get_if<Ref>(&raw(field));
  if (!r) missing(field);
  return resolve(*r);
}

std::string BuildInputs::ref_id(std::string_view field) const {
  const auto* r = std::get_if<Ref>(&raw(field));
  if (!r) missing(field);
  return id_of_(r->slot);
}

std::vector<const Value*> BuildInputs::refs(std::string_view field) const {
  const auto* rs = std::get_if<std::vector<Ref>>(&raw(field));
  if (!rs) missing(field);
  std::vector<const Value*> out;
  out.reserve(rs->size());
  for (Ref r : *rs) out.push_back(&resolve(r));
  return out;
}

std::vector<std::vector<const Value*>> BuildInputs::ref_grid(std::string_view field) const {
  const auto* g = std::get_if<std::vector<std::vector<Ref>>>(&raw(field));
  if (!g) missing(field);
  std::vector<std::vector<const Value*>> out;
  for (const auto& row : *g) {
    out.emplace_back();
    for (Ref r : row) out.back().push_back(&resolve(r));
  }
  return out;
}

double BuildInputs::number(std::string_view field) const {
  const FieldValue& v = raw(field);
  if (auto* d = std::get_if<double>(&v)) return *d;
  if (auto* i = std::get_if<int64_t>(&v)) return static_cast<double>(*i);
  missing(field);
}

int64_t BuildInputs::integer(std::string_view field) const {
  if (auto* i = std::get_if<int64_t>(&raw(field))) return *i;
  missing(field);
}

Vec3 BuildInputs::vec3(std::string_view field) const {
  if (auto* v = std::get_if<Vec3>(&raw(field))) return *v;
  missing(field);
}

Vec2 BuildInputs::vec2(std::string_view field) const {
  if (auto* v = std::get_if<Vec2>(&raw(field))) return *v;
  missing(field);
}

const std::string& BuildInputs::text(std::string_view field) const {
  if (auto* v = std::get_if<std::string>(&raw(field))) return *v;
  missing(field);
}

const Name* BuildInputs::name(std::string_view field) const {
  return std::get_if<Name>(&raw(field));
}

const std::vector<std::vector<double>>& BuildInputs::number_grid(std::string_view field) const {
  if (auto* v = std::get_if<std::vector<std::vector<double>>>(&raw(field))) return *v;
  missing(field);
}

}  // namespace c3d
