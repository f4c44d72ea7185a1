#pragma once
// Writing a construction to STEP, STL, OBJ or glTF, chosen by the file name's
// extension. Nothing is printed to standard output.
#include <string>

#include "c3d/core/construction.h"

namespace c3d {

/// Throws c3d::Error for an unknown extension, an empty construction or a
/// failed write.
void export_construction(const Construction& c, const std::string& path,
                         double deflection = 1e-3);

}  // namespace c3d
