#pragma once
// Internal: the OSMesa backend's GLSL 4.50 programs and their compilation.
#include <GL/osmesa.h>

#include <string>

namespace c3d::sim::render::detail {

/// Meshes and lines: per-vertex position, normal, colour and arc length;
/// Blinn-Phong headlight lighting (two-sided), dashes by arc length.
extern const char* const kMeshVertexShader;
extern const char* const kMeshFragmentShader;
/// Textured quads and the background: position (already in clip space for
/// the background), texture coordinate.
extern const char* const kQuadVertexShader;
extern const char* const kQuadFragmentShader;

/// Compiles and links; throws RenderError with the driver's log.
GLuint build_program(const char* vertex_source, const char* fragment_source);

}  // namespace c3d::sim::render::detail
