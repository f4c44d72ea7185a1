#include "c3d/core/interaction/input_mapping.h"

#include <algorithm>
#include <cmath>

#include "c3d/core/interaction/pip_layout.h"

namespace c3d::interaction {

namespace {

using nlohmann::ordered_json;

constexpr long kMaxSearchSteps = 200000;

/// Index of the one_of group holding `field`, or -1.
int group_of(const OperationSpec& op, const std::string& field) {
  for (std::size_t g = 0; g < op.one_of.size(); ++g)
    for (const auto& alt : op.one_of[g])
      if (std::find(alt.begin(), alt.end(), field) != alt.end()) return static_cast<int>(g);
  return -1;
}

/// Every choice of one alternative per group, in registry order (the first
/// group varies slowest); with `alternative`, only those choosing the
/// alternative that holds that field.
std::vector<std::vector<int>> combinations(const OperationSpec& op,
                                           const std::optional<std::string>& alternative = {}) {
  std::vector<std::vector<int>> out{{}};
  for (const auto& group : op.one_of) {
    std::vector<std::vector<int>> next;
    for (const auto& partial : out)
      for (std::size_t a = 0; a < group.size(); ++a) {
        auto c = partial;
        c.push_back(static_cast<int>(a));
        next.push_back(std::move(c));
      }
    out = std::move(next);
  }
  if (alternative) {
    std::vector<std::vector<int>> kept;
    for (auto& combo : out) {
      bool holds = false;
      for (std::size_t g = 0; g < op.one_of.size(); ++g) {
        const auto& alt = op.one_of[g][combo[g]];
        holds |= std::find(alt.begin(), alt.end(), *alternative) != alt.end();
      }
      if (holds) kept.push_back(std::move(combo));
    }
    out = std::move(kept);
  }
  return out;
}

bool references_only(const OperationSpec& op, const std::vector<std::string>& alt) {
  for (const auto& name : alt) {
    const FieldSpec* f = op.field(name);
    if (!f) return false;
    switch (f->type) {
      case FieldType::Ref: case FieldType::RefList: case FieldType::RefGrid:
      case FieldType::RefOrName: break;
      default: return false;
    }
  }
  return !alt.empty();
}

/// The fields a combination uses: required fields outside the groups, the
/// chosen alternatives' fields, and optional fields a slider can fill.
std::vector<const FieldSpec*> active_fields(const OperationSpec& op, const std::vector<int>& combo,
                                            const MappingInput* in) {
  std::vector<const FieldSpec*> out;
  for (const FieldSpec& f : op.fields) {
    const int g = group_of(op, f.name);
    if (g >= 0) {
      const auto& alt = op.one_of[g][combo[g]];
      if (std::find(alt.begin(), alt.end(), f.name) != alt.end()) out.push_back(&f);
    } else if (f.required) {
      out.push_back(&f);
    } else if (in && (f.type == FieldType::Number || f.type == FieldType::Integer) &&
               in->values.count(f.name)) {
      out.push_back(&f);
    }
  }
  return out;
}

struct Search {
  const MappingInput& in;
  std::vector<const FieldSpec*> fields;
  std::vector<bool> used;
  std::vector<ordered_json> values;  // per field
  long steps = 0;
  bool grid_rows_failed = false;
  bool exhausted = false;

  bool fits(std::size_t i, const FieldSpec& f) const {
    return !used[i] && f.kinds.contains(in.selection[i].kind);
  }

  std::vector<std::size_t> fitting(const FieldSpec& f) const {
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < in.selection.size(); ++i)
      if (fits(i, f)) out.push_back(i);
    return out;
  }

  bool finish() const {
    return std::all_of(used.begin(), used.end(), [](bool u) { return u; });
  }

  bool grid(const FieldSpec& f, const std::vector<std::size_t>& items, ordered_json& out) {
    std::vector<std::vector<std::size_t>> rows(1);
    for (std::size_t k = 0; k < items.size(); ++k) {
      rows.back().push_back(items[k]);
      const bool ends = std::find(in.row_ends.begin(), in.row_ends.end(), items[k] + 1) !=
                        in.row_ends.end();
      if (ends && k + 1 < items.size()) rows.emplace_back();
    }
    if (rows.size() == 1) {  // no row marked: a square grid
      const auto n = static_cast<std::size_t>(std::llround(std::sqrt(double(items.size()))));
      if (n * n != items.size()) {
        grid_rows_failed = true;
        return false;
      }
      rows.assign(n, {});
      for (std::size_t k = 0; k < items.size(); ++k) rows[k / n].push_back(items[k]);
    }
    const std::size_t cols = rows.front().size();
    for (const auto& r : rows)
      if (r.size() != cols) {
        grid_rows_failed = true;
        return false;
      }
    if (rows.size() < std::size_t(f.min_count) || cols < std::size_t(f.min_count) ||
        rows.size() > std::size_t(f.max_count) || cols > std::size_t(f.max_count)) {
      grid_rows_failed = true;
      return false;
    }
    out = ordered_json::array();
    for (const auto& r : rows) {
      ordered_json row = ordered_json::array();
      for (std::size_t i : r) row.push_back(in.selection[i].id);
      out.push_back(std::move(row));
    }
    return true;
  }

  /// Fills fields[k..] from the unused selection; true when every field is
  /// filled and every selected object used.
  bool fill(std::size_t k) {
    if (++steps > kMaxSearchSteps) {
      exhausted = true;
      return false;
    }
    if (k == fields.size()) return finish();
    const FieldSpec& f = *fields[k];
    switch (f.type) {
      case FieldType::Ref:
      case FieldType::RefOrName: {
        if (f.type == FieldType::RefOrName && in.choice &&
            std::find(f.choices.begin(), f.choices.end(), *in.choice) != f.choices.end()) {
          values[k] = *in.choice;
          return fill(k + 1);
        }
        for (std::size_t i : fitting(f)) {
          used[i] = true;
          values[k] = in.selection[i].id;
          if (fill(k + 1)) return true;
          used[i] = false;
          if (exhausted) return false;
        }
        return false;
      }
      case FieldType::RefList: {
        const std::vector<std::size_t> cand = fitting(f);
        if (f.min_count == f.max_count) return pick_list(k, cand, 0, f.min_count, {});
        // Variable length: the first n fitting objects, as many as possible first.
        const int most = std::min<int>(f.max_count, static_cast<int>(cand.size()));
        for (int n = most; n >= std::max(f.min_count, 1); --n) {
          ordered_json ids = ordered_json::array();
          for (int j = 0; j < n; ++j) {
            used[cand[j]] = true;
            ids.push_back(in.selection[cand[j]].id);
          }
          values[k] = std::move(ids);
          if (fill(k + 1)) return true;
          for (int j = 0; j < n; ++j) used[cand[j]] = false;
          if (exhausted) return false;
        }
        return false;
      }
      case FieldType::RefGrid: {
        const std::vector<std::size_t> cand = fitting(f);
        ordered_json g;
        if (!grid(f, cand, g)) return false;
        for (std::size_t i : cand) used[i] = true;
        values[k] = std::move(g);
        if (fill(k + 1)) return true;
        for (std::size_t i : cand) used[i] = false;
        return false;
      }
      case FieldType::Number:
      case FieldType::Integer: {
        auto it = in.values.find(f.name);
        if (it == in.values.end()) return false;
        if (f.type == FieldType::Integer) values[k] = static_cast<int64_t>(std::llround(it->second));
        else values[k] = it->second;
        return fill(k + 1);
      }
      default:
        return false;  // positions, flags, texts: not available on the PIP
    }
  }

  /// Fixed-length list: choose `need` more objects from cand[from..], in
  /// increasing selection order.
  bool pick_list(std::size_t k, const std::vector<std::size_t>& cand, std::size_t from, int need,
                 std::vector<std::size_t> chosen) {
    if (need == 0) {
      ordered_json ids = ordered_json::array();
      for (std::size_t i : chosen) ids.push_back(in.selection[i].id);
      values[k] = std::move(ids);
      return fill(k + 1);
    }
    for (std::size_t c = from; c + need <= cand.size(); ++c) {
      if (used[cand[c]]) continue;
      used[cand[c]] = true;
      chosen.push_back(cand[c]);
      if (pick_list(k, cand, c + 1, need - 1, chosen)) return true;
      chosen.pop_back();
      used[cand[c]] = false;
      if (exhausted || ++steps > kMaxSearchSteps) {
        exhausted = true;
        return false;
      }
    }
    return false;
  }
};

std::string plural(std::string_view kind, long n) {
  std::string s(kind);
  if (n != 1 && s != "curvatures") s += "s";
  return s;
}

std::string describe_field(const FieldSpec& f, const std::optional<std::string>& choice) {
  const std::string kinds = f.kinds.describe();
  switch (f.type) {
    case FieldType::Ref:
      return f.name + " (" + (f.help.empty() ? "a " + kinds : f.help) + ")";
    case FieldType::RefOrName:
      if (choice) return f.name + " " + *choice;
      return f.name + " (a " + kinds + ")";
    case FieldType::RefList: {
      std::string count = std::to_string(f.min_count);
      if (f.max_count != f.min_count)
        count += f.max_count >= 1000 ? " or more" : " to " + std::to_string(f.max_count);
      return f.name + " (" + count + " × " + kinds + (f.help.empty() ? "" : ": " + f.help) + ")";
    }
    case FieldType::RefGrid:
      return f.name + " (a grid of " + kinds + ", at least " + std::to_string(f.min_count) + " × " +
             std::to_string(f.min_count) + ", row by row; end each row with Row)";
    case FieldType::Number:
    case FieldType::Integer:
      return f.name + " (from the slider)";
    default:
      return f.name + " (not available on the PIP)";
  }
}

}  // namespace

std::vector<std::string> alternative_buttons(const OperationSpec& op) {
  std::vector<std::string> out;
  for (const auto& group : op.one_of) {
    if (group.size() < 2 || !references_only(op, group[0])) continue;
    for (std::size_t a = 1; a < group.size(); ++a)
      if (references_only(op, group[a])) out.push_back(group[a][0]);
  }
  return out;
}

std::string describe_inputs(const OperationSpec& op, const std::optional<std::string>& choice,
                            const std::optional<std::string>& alternative) {
  MappingInput sliders;  // every slider "has a value": its fields are mentioned
  for (const SliderSpec& s : slider_specs())
    if (s.fills_new_objects) sliders.values[s.field] = 0;
  std::string out;
  std::vector<std::string> seen;
  for (const auto& combo : combinations(op, alternative)) {
    const auto fields = active_fields(op, combo, &sliders);
    // Alternatives the PIP cannot give (a radius typed as a number) are left out.
    const bool possible = std::all_of(fields.begin(), fields.end(), [&](const FieldSpec* f) {
      switch (f->type) {
        case FieldType::Ref: case FieldType::RefList: case FieldType::RefGrid:
        case FieldType::RefOrName: return true;
        case FieldType::Number: case FieldType::Integer: return sliders.values.count(f->name) > 0;
        default: return false;
      }
    });
    if (!possible) continue;
    std::string alt;
    for (const FieldSpec* f : fields) {
      if (!alt.empty()) alt += ", ";
      alt += describe_field(*f, choice);
    }
    if (std::find(seen.begin(), seen.end(), alt) != seen.end()) continue;
    seen.push_back(alt);
    if (!out.empty()) out += " — or — ";
    out += alt.empty() ? "nothing" : alt;
  }
  return out.empty() ? "(cannot be built from the PIP)" : out;
}

std::string describe_selection(const std::vector<SelectedObject>& selection) {
  if (selection.empty()) return "nothing";
  std::vector<std::pair<Kind, long>> counts;
  for (const auto& s : selection) {
    auto it = std::find_if(counts.begin(), counts.end(), [&](auto& c) { return c.first == s.kind; });
    if (it == counts.end()) counts.push_back({s.kind, 1});
    else ++it->second;
  }
  std::string out;
  for (std::size_t i = 0; i < counts.size(); ++i) {
    if (i > 0) out += i + 1 == counts.size() ? " and " : ", ";
    out += std::to_string(counts[i].second) + " " + plural(kind_name(counts[i].first), counts[i].second);
  }
  return out;
}

MappingResult map_selection(const OperationSpec& op, const MappingInput& in) {
  bool grid_hint = false;
  for (const auto& combo : combinations(op, in.alternative)) {
    Search s{in, active_fields(op, combo, &in), std::vector<bool>(in.selection.size(), false), {}};
    s.values.resize(s.fields.size());
    const bool ok = s.fill(0);
    grid_hint = grid_hint || s.grid_rows_failed;
    if (s.exhausted) return {std::nullopt, op.name + ": too many objects selected to sort out"};
    if (!ok) continue;
    ordered_json cmd = ordered_json::object();
    cmd["op"] = op.name;
    for (std::size_t k = 0; k < s.fields.size(); ++k) cmd[s.fields[k]->name] = s.values[k];
    return {std::move(cmd), {}};
  }
  std::string msg = op.name + " needs " + describe_inputs(op, in.choice, in.alternative);
  msg += in.selection.empty() ? "; nothing is selected" : "; selected: " + describe_selection(in.selection);
  if (grid_hint) msg += " (for a grid, end each row with the Row button, or select n × n points)";
  return {std::nullopt, msg};
}

}  // namespace c3d::interaction
