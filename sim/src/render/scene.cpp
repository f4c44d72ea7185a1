#include "c3d/sim/render/scene.h"

#include <cctype>

#include "c3d/core/errors.h"

namespace c3d::sim::render {

namespace {
int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}
}  // namespace

Color Color::from_hex(std::string_view hex, float alpha) {
  if ((hex.size() != 7 && hex.size() != 9) || hex[0] != '#')
    throw Error("colour '" + std::string(hex) + "' is not #rrggbb");
  float c[4] = {0, 0, 0, alpha};
  for (std::size_t i = 0; i + 1 < hex.size(); i += 2) {
    const int hi = hex_digit(hex[i + 1]), lo = hex_digit(hex[i + 2]);
    if (hi < 0 || lo < 0) throw Error("colour '" + std::string(hex) + "' is not #rrggbb");
    c[i / 2] = static_cast<float>(hi * 16 + lo) / 255.0f;
  }
  return {c[0], c[1], c[2], c[3]};
}

std::size_t Scene::triangle_count() const {
  std::size_t n = 0;
  for (const auto& m : meshes)
    if (m.mesh) n += m.mesh->triangles.size();
  return n;
}

}  // namespace c3d::sim::render
