#pragma once
// A canonical serialization of the whole construction (objects, their inputs,
// their computed geometry bit for bit, the undo position) and its SHA-256.
#include <string>

#include "c3d/core/construction.h"

namespace c3d {

std::string canonical_serialization(const Construction& c);
/// Lower-case hex SHA-256 of canonical_serialization().
std::string state_hash(const Construction& c);
/// Lower-case hex SHA-256 of any bytes.
std::string sha256_hex(const std::string& bytes);

}  // namespace c3d
