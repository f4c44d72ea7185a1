#pragma once
// The output of `c3d eval` (construction.md "Output"): every live object in
// creation order with the fields of its kind.
#include <nlohmann/json.hpp>

#include "c3d/core/construction.h"

namespace c3d {

/// {"objects": [...]}.
nlohmann::ordered_json construction_to_json(const Construction& c);
/// The same document as text: one object per line, for reading and diffing.
std::string construction_to_text(const Construction& c);
/// One object's JSON.
nlohmann::ordered_json object_to_json(const Construction& c, const ObjectView& o);
/// The fields of a value's kind, including bbox where the kind has one.
void value_to_json(const Value& v, nlohmann::ordered_json& out);

}  // namespace c3d
