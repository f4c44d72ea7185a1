#include "command_parser.h"

#include <algorithm>
#include <cmath>

#include "c3d/core/errors.h"
#include "c3d/core/number_text.h"

namespace c3d {

namespace {

[[noreturn]] void fail(const FieldSpec& f, const std::string& what) {
  throw CommandError("field '" + f.name + "': " + what);
}

/// Seventeen digits: the bound of an out-of-range message reads back exactly.
std::string format_number(double d) { return number_text(d, 17); }

double parse_finite(const FieldSpec& f, const nlohmann::json& j, const char* what) {
  if (!j.is_number()) fail(f, std::string("expected ") + what + ", got " + json_type_name(j));
  const double d = j.get<double>();
  if (!std::isfinite(d)) fail(f, "the number is not finite");
  return d;
}

Ref parse_ref(const FieldSpec& f, const nlohmann::json& j, const ReferenceLookup& lookup) {
  if (!j.is_string()) fail(f, "expected the id of an object, got " + json_type_name(j));
  const std::string id = j.get<std::string>();
  const auto target = lookup(id);
  if (!target) fail(f, "no object has the id '" + id + "'");
  if (!f.kinds.empty() && !f.kinds.intersects(target->may_be))
    fail(f, "'" + id + "' is a " + std::string(kind_name(target->kind)) + ", expected a " +
                f.kinds.describe());
  return Ref{target->slot};
}

std::vector<Ref> parse_ref_list(const FieldSpec& f, const nlohmann::json& j,
                                const ReferenceLookup& lookup) {
  if (!j.is_array()) fail(f, "expected a list of object ids, got " + json_type_name(j));
  if (static_cast<int>(j.size()) < f.min_count || static_cast<int>(j.size()) > f.max_count) {
    std::string want = f.min_count == f.max_count
                           ? std::to_string(f.min_count)
                           : (f.max_count >= (1 << 20)
                                  ? "at least " + std::to_string(f.min_count)
                                  : std::to_string(f.min_count) + " to " +
                                        std::to_string(f.max_count));
    fail(f, "expected " + want + " object ids, got " + std::to_string(j.size()));
  }
  std::vector<Ref> out;
  for (const auto& e : j) out.push_back(parse_ref(f, e, lookup));
  return out;
}

}  // namespace

std::string json_type_name(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::null: return "null";
    case nlohmann::json::value_t::boolean: return "a boolean";
    case nlohmann::json::value_t::string: return "a string";
    case nlohmann::json::value_t::array: return "a list";
    case nlohmann::json::value_t::object: return "an object";
    case nlohmann::json::value_t::binary: return "binary data";
    default: return "a number";
  }
}

bool is_valid_id(const std::string& id) {
  if (id.empty() || id.size() > 64) return false;
  auto alpha = [](char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_'; };
  if (!alpha(id[0])) return false;
  return std::all_of(id.begin(), id.end(),
                     [&](char c) { return alpha(c) || (c >= '0' && c <= '9'); });
}

FieldValue parse_field(const FieldSpec& f, const nlohmann::json& j, const ReferenceLookup& lookup) {
  switch (f.type) {
    case FieldType::Ref: return parse_ref(f, j, lookup);
    case FieldType::RefList: return parse_ref_list(f, j, lookup);
    case FieldType::RefGrid: {
      if (!j.is_array() || j.empty())
        fail(f, "expected a non-empty list of rows of object ids, got " + json_type_name(j));
      std::vector<std::vector<Ref>> grid;
      for (const auto& row : j) {
        if (!row.is_array()) fail(f, "expected each row to be a list of object ids");
        if (!grid.empty() && row.size() != grid.front().size())
          fail(f, "the rows must all have the same length (row 1 has " +
                      std::to_string(grid.front().size()) + ", row " +
                      std::to_string(grid.size() + 1) + " has " + std::to_string(row.size()) + ")");
        FieldSpec per_row = f;
        per_row.min_count = 0;
        grid.push_back(parse_ref_list(per_row, row, lookup));
      }
      if (static_cast<int>(grid.size()) < f.min_count ||
          static_cast<int>(grid.front().size()) < f.min_count)
        fail(f, "expected at least " + std::to_string(f.min_count) + "x" +
                    std::to_string(f.min_count) + " points");
      if (static_cast<int>(grid.size()) > f.max_count ||
          static_cast<int>(grid.front().size()) > f.max_count)
        fail(f, "expected at most " + std::to_string(f.max_count) + "x" +
                    std::to_string(f.max_count) + " points");
      return grid;
    }
    case FieldType::RefOrName: {
      if (j.is_string() &&
          std::find(f.choices.begin(), f.choices.end(), j.get<std::string>()) != f.choices.end())
        return Name{j.get<std::string>()};
      return parse_ref(f, j, lookup);
    }
    case FieldType::Vec3:
    case FieldType::Vec2: {
      const std::size_t n = f.type == FieldType::Vec3 ? 3 : 2;
      const char* shape = n == 3 ? "a vector [x, y, z]" : "a pair [u, v]";
      if (!j.is_array()) fail(f, std::string("expected ") + shape + ", got " + json_type_name(j));
      if (j.size() != n)
        fail(f, std::string("expected ") + shape + " of " + std::to_string(n) + " numbers, got " +
                    std::to_string(j.size()) + " entries");
      double c[3] = {0, 0, 0};
      for (std::size_t i = 0; i < n; ++i) c[i] = parse_finite(f, j[i], "numbers");
      if (n == 3) return Vec3(c[0], c[1], c[2]);
      return Vec2(c[0], c[1]);
    }
    case FieldType::Number: {
      const double d = parse_finite(f, j, "a number");
      if (d < f.min || (f.min_exclusive && d == f.min))
        fail(f, format_number(d) + " is out of range: it must be " +
                    (f.min_exclusive ? "greater than " : "at least ") + format_number(f.min));
      if (d > f.max)
        fail(f, format_number(d) + " is out of range: it must be at most " + format_number(f.max));
      return d;
    }
    case FieldType::Integer: {
      const double d = parse_finite(f, j, "an integer");
      if (d != std::floor(d) || std::abs(d) > 9e15) fail(f, "expected an integer");
      if (d < f.min || d > f.max)
        fail(f, format_number(d) + " is out of range " + format_number(f.min) + ".." +
                    format_number(f.max));
      return static_cast<int64_t>(d);
    }
    case FieldType::Bool:
      if (!j.is_boolean()) fail(f, "expected true or false, got " + json_type_name(j));
      return j.get<bool>();
    case FieldType::Text: {
      if (!j.is_string()) fail(f, "expected a string, got " + json_type_name(j));
      std::string s = j.get<std::string>();
      if (!f.choices.empty() && std::find(f.choices.begin(), f.choices.end(), s) == f.choices.end()) {
        std::string list;
        for (const auto& c : f.choices) list += (list.empty() ? "" : ", ") + c;
        fail(f, "'" + s + "' is not one of " + list);
      }
      return s;
    }
    case FieldType::NumberGrid: {
      if (!j.is_array()) fail(f, "expected a list of rows of numbers");
      std::vector<std::vector<double>> grid;
      for (const auto& row : j) {
        if (!row.is_array()) fail(f, "expected each row to be a list of numbers");
        grid.emplace_back();
        for (const auto& e : row) {
          const double d = parse_finite(f, e, "numbers");
          if (!(d > f.min)) fail(f, "every entry must be greater than " + format_number(f.min));
          grid.back().push_back(d);
        }
      }
      return grid;
    }
  }
  fail(f, "unsupported field type");
}

void check_field_presence(const OperationSpec& op, const std::vector<FieldValue>& fields) {
  auto present = [&](const std::string& n) {
    const int i = op.field_index(n);
    return i >= 0 && !std::holds_alternative<std::monostate>(fields[i]);
  };
  std::vector<bool> in_group(op.fields.size(), false);
  for (const auto& group : op.one_of) {
    int given = 0;
    std::string names;
    for (const auto& alt : group) {
      std::string alt_name;
      int n_present = 0;
      for (const auto& f : alt) {
        in_group[op.field_index(f)] = true;
        n_present += present(f);
        alt_name += (alt_name.empty() ? "'" : "' and '") + f;
      }
      alt_name += "'";
      names += (names.empty() ? "" : " or ") + alt_name;
      if (n_present == static_cast<int>(alt.size())) ++given;
    }
    if (given != 1) {
      // Name what is missing from a partly given alternative, if there is one.
      for (const auto& alt : group) {
        int n_present = 0;
        for (const auto& f : alt) n_present += present(f);
        if (given == 0 && n_present > 0)
          for (const auto& f : alt)
            if (!present(f))
              throw CommandError("missing field '" + f + "' (op '" + op.name + "' takes " +
                                 names + ")");
      }
      throw CommandError(std::string(given == 0 ? "missing fields: " : "give only one of ") +
                         "op '" + op.name + "' takes " + names);
    }
    for (const auto& alt : group) {
      int n_present = 0;
      for (const auto& f : alt) n_present += present(f);
      if (n_present > 0 && n_present < static_cast<int>(alt.size()))
        throw CommandError("op '" + op.name + "' takes " + names + ", not a mixture");
    }
  }
  for (std::size_t i = 0; i < op.fields.size(); ++i)
    if (op.fields[i].required && !in_group[i] && !present(op.fields[i].name))
      throw CommandError("missing field '" + op.fields[i].name + "' (op '" + op.name + "')");
}

void parse_attributes(const nlohmann::json& c, Attributes& a) {
  auto integer = [&](const char* key, int64_t& out) {
    auto it = c.find(key);
    if (it == c.end()) return;
    if (!it->is_number_integer() || it->get<int64_t>() < 0 || it->get<int64_t>() > 1000000)
      throw CommandError(std::string("field '") + key + "': expected an integer 0..1000000");
    out = it->get<int64_t>();
  };
  integer("user", a.user);
  integer("layer", a.layer);
  if (auto it = c.find("visible"); it != c.end()) {
    if (!it->is_boolean()) throw CommandError("field 'visible': expected true or false");
    a.visible = it->get<bool>();
  }
  if (auto it = c.find("color"); it != c.end()) {
    const std::string text = it->is_string() ? it->get<std::string>() : std::string();
    const bool ok = text.size() == 7 && text[0] == '#' &&
                    std::all_of(text.begin() + 1, text.end(), [](char ch) {
                      return std::isxdigit(static_cast<unsigned char>(ch)) != 0;
                    });
    if (!ok) throw CommandError("field 'color': expected \"#rrggbb\"");
    a.color = it->get<std::string>();
  }
}

std::vector<int> referenced_slots(const std::vector<FieldValue>& fields) {
  std::vector<int> out;
  for (const auto& f : fields) {
    if (auto* r = std::get_if<Ref>(&f)) out.push_back(r->slot);
    if (auto* rs = std::get_if<std::vector<Ref>>(&f))
      for (Ref r : *rs) out.push_back(r.slot);
    if (auto* g = std::get_if<std::vector<std::vector<Ref>>>(&f))
      for (const auto& row : *g)
        for (Ref r : row) out.push_back(r.slot);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

Definition parse_definition(const OperationSpec& op, const nlohmann::json& command,
                            const ReferenceLookup& lookup) {
  static const char* const kCommon[] = {"op", "id", "user", "layer", "visible", "color"};
  Definition def;
  def.op = &op;
  def.fields.assign(op.fields.size(), std::monostate{});
  for (auto it = command.begin(); it != command.end(); ++it) {
    if (std::find_if(std::begin(kCommon), std::end(kCommon),
                     [&](const char* k) { return it.key() == k; }) != std::end(kCommon))
      continue;
    const int i = op.field_index(it.key());
    if (i < 0) {
      std::string known;
      for (const auto& f : op.fields) known += (known.empty() ? "" : ", ") + f.name;
      throw CommandError("unknown field '" + it.key() + "' for op '" + op.name +
                         "' (its fields: " + known + ")");
    }
    def.fields[i] = parse_field(op.fields[i], it.value(), lookup);
  }
  check_field_presence(op, def.fields);
  parse_attributes(command, def.attributes);
  def.inputs = referenced_slots(def.fields);
  return def;
}

}  // namespace c3d
