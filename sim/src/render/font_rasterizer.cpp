#include "font_rasterizer.h"

#include <algorithm>
#include <cmath>

#include <ft2build.h>
#include FT_FREETYPE_H

#include "c3d/sim/render/renderer.h"

namespace c3d::sim::render::detail {

namespace {
FT_Library lib(void* p) { return static_cast<FT_Library>(p); }
FT_Face face(void* p) { return static_cast<FT_Face>(p); }

uint8_t blend(uint8_t dst, float src, float alpha) {
  const float v = dst * (1.0f - alpha) + src * 255.0f * alpha;
  return static_cast<uint8_t>(std::clamp(std::lround(v), 0L, 255L));
}
}  // namespace

std::vector<uint32_t> decode_utf8(std::string_view s) {
  std::vector<uint32_t> out;
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    int len = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
    if (len == 0 || i + len > s.size()) {
      out.push_back(0xFFFD);
      ++i;
      continue;
    }
    uint32_t cp = len == 1 ? c : c & (0x7F >> len);
    bool ok = true;
    for (int k = 1; k < len; ++k) {
      const auto cc = static_cast<unsigned char>(s[i + k]);
      if ((cc >> 6) != 2) ok = false;
      cp = (cp << 6) | (cc & 0x3F);
    }
    out.push_back(ok ? cp : 0xFFFD);
    i += ok ? len : 1;
  }
  return out;
}

void fill_rect(Image& image, float x0, float y0, float x1, float y1, const Color& color) {
  const int ix0 = std::max(0, static_cast<int>(std::lround(x0)));
  const int iy0 = std::max(0, static_cast<int>(std::lround(y0)));
  const int ix1 = std::min(image.width, static_cast<int>(std::lround(x1)));
  const int iy1 = std::min(image.height, static_cast<int>(std::lround(y1)));
  const int nc = std::min(image.channels, 3);
  const float rgb[3] = {color.r, color.g, color.b};
  for (int y = iy0; y < iy1; ++y)
    for (int x = ix0; x < ix1; ++x) {
      uint8_t* p = image.at(x, y);
      if (image.channels == 1) {
        p[0] = blend(p[0], 0.299f * color.r + 0.587f * color.g + 0.114f * color.b, color.a);
        continue;
      }
      for (int c = 0; c < nc; ++c) p[c] = blend(p[c], rgb[c], color.a);
      if (image.channels == 4) p[3] = blend(p[3], 1.0f, color.a);
    }
}

FontRasterizer::FontRasterizer(const std::string& font_path) {
  FT_Library l = nullptr;
  if (FT_Init_FreeType(&l) != 0) throw RenderError("FreeType could not be initialized");
  library_ = l;
  FT_Face f = nullptr;
  if (FT_New_Face(l, font_path.c_str(), 0, &f) != 0) {
    FT_Done_FreeType(l);
    library_ = nullptr;
    throw RenderError(font_path + ": cannot load the font (install fonts-dejavu-core)");
  }
  face_ = f;
}

FontRasterizer::~FontRasterizer() {
  if (face_) FT_Done_Face(face(face_));
  if (library_) FT_Done_FreeType(lib(library_));
}

const FontRasterizer::Glyph& FontRasterizer::glyph(uint32_t cp, int size) {
  auto key = std::make_pair(cp, size);
  auto it = glyphs_.find(key);
  if (it != glyphs_.end()) return it->second;
  Glyph g;
  FT_Face f = face(face_);
  FT_Set_Pixel_Sizes(f, 0, static_cast<FT_UInt>(size));
  FT_UInt index = FT_Get_Char_Index(f, cp);
  if (index == 0) index = FT_Get_Char_Index(f, '?');
  if (FT_Load_Glyph(f, index, FT_LOAD_DEFAULT) == 0 &&
      FT_Render_Glyph(f->glyph, FT_RENDER_MODE_NORMAL) == 0) {
    const FT_Bitmap& bm = f->glyph->bitmap;
    g.width = static_cast<int>(bm.width);
    g.rows = static_cast<int>(bm.rows);
    g.left = f->glyph->bitmap_left;
    g.top = f->glyph->bitmap_top;
    g.advance = static_cast<float>(f->glyph->advance.x) / 64.0f;
    g.coverage.resize(static_cast<std::size_t>(g.width) * g.rows);
    for (int r = 0; r < g.rows; ++r)
      for (int c = 0; c < g.width; ++c)
        g.coverage[static_cast<std::size_t>(r) * g.width + c] = bm.buffer[r * bm.pitch + c];
    const int rw = g.width + 2, rh = g.rows + 2;
    g.rim.assign(static_cast<std::size_t>(rw) * rh, 0);
    for (int r = 0; r < rh; ++r)
      for (int c = 0; c < rw; ++c) {
        uint8_t m = 0;
        for (int dr = -1; dr <= 1; ++dr)
          for (int dc = -1; dc <= 1; ++dc) {
            const int sr = r - 1 + dr, sc = c - 1 + dc;
            if (sr >= 0 && sr < g.rows && sc >= 0 && sc < g.width)
              m = std::max(m, g.coverage[static_cast<std::size_t>(sr) * g.width + sc]);
          }
        g.rim[static_cast<std::size_t>(r) * rw + c] = m;
      }
  }
  return glyphs_.emplace(key, std::move(g)).first->second;
}

void FontRasterizer::blit(Image& image, int x0, int y0, int w, int h, const uint8_t* coverage,
                          const Color& color) const {
  const float rgb[3] = {color.r, color.g, color.b};
  const int ymin = std::max(0, clip_.y0), ymax = std::min(image.height, clip_.y1);
  const int xmin = std::max(0, clip_.x0), xmax = std::min(image.width, clip_.x1);
  for (int r = 0; r < h; ++r) {
    const int py = y0 + r;
    if (py < ymin || py >= ymax) continue;
    for (int c = 0; c < w; ++c) {
      const int px = x0 + c;
      if (px < xmin || px >= xmax) continue;
      const float a = color.a * coverage[static_cast<std::size_t>(r) * w + c] / 255.0f;
      if (a <= 0) continue;
      uint8_t* p = image.at(px, py);
      if (image.channels == 1) {
        p[0] = blend(p[0], 0.299f * color.r + 0.587f * color.g + 0.114f * color.b, a);
        continue;
      }
      for (int k = 0; k < 3; ++k) p[k] = blend(p[k], rgb[k], a);
      if (image.channels == 4) p[3] = blend(p[3], 1.0f, a);
    }
  }
}

void FontRasterizer::draw(Image& image, float x, float y, std::string_view text, float pixel_size,
                          const Color& color, bool outline) {
  const int size = std::max(4, static_cast<int>(std::lround(pixel_size)));
  const auto cps = decode_utf8(text);
  auto pass = [&](int dx, int dy, const Color& col) {
    float pen = std::round(x);
    const int base = static_cast<int>(std::lround(y));
    for (uint32_t cp : cps) {
      const Glyph& g = glyph(cp, size);
      blit(image, static_cast<int>(pen) + dx + g.left, base + dy - g.top, g.width, g.rows, g.coverage.data(), col);
      pen += std::round(g.advance);
    }
  };
  if (outline) {
    const Color dark{0.0f, 0.0f, 0.0f, 0.8f * color.a};
    float pen = std::round(x);
    const int base = static_cast<int>(std::lround(y));
    for (uint32_t cp : cps) {
      const Glyph& g = glyph(cp, size);
      if (!g.rim.empty())
        blit(image, static_cast<int>(pen) + g.left - 1, base - g.top - 1, g.width + 2, g.rows + 2, g.rim.data(), dark);
      pen += std::round(g.advance);
    }
  }
  pass(0, 0, color);
}

float FontRasterizer::measure(std::string_view text, float pixel_size) {
  const int size = std::max(4, static_cast<int>(std::lround(pixel_size)));
  float w = 0;
  for (uint32_t cp : decode_utf8(text)) w += std::round(glyph(cp, size).advance);
  return w;
}

float FontRasterizer::ascent(float pixel_size) {
  const int size = std::max(4, static_cast<int>(std::lround(pixel_size)));
  return static_cast<float>(glyph('H', size).top);
}

}  // namespace c3d::sim::render::detail
