#pragma once
// Internal: text drawn into an Image on the CPU with FreeType (labels, the
// PIP's help note and status line, overlays). Glyphs are placed at whole
// pixels and blended by their coverage, so text draws the same on every run.
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "c3d/sim/render/image.h"
#include "c3d/sim/render/scene.h"

namespace c3d::sim::render::detail {

class FontRasterizer {
 public:
  /// Throws RenderError if the font cannot be loaded.
  explicit FontRasterizer(const std::string& font_path);
  ~FontRasterizer();
  FontRasterizer(const FontRasterizer&) = delete;
  FontRasterizer& operator=(const FontRasterizer&) = delete;

  /// Draws UTF-8 text with its baseline starting at (x, y) (pixels, y down)
  /// into a 3- or 4-channel image; with an outline, a dark rim first.
  void draw(Image& image, float x, float y, std::string_view text, float pixel_size,
            const Color& color, bool outline = false);
  /// Limits drawing to [x0, x1) x [y0, y1) (a viewport); no_clip() lifts it.
  void clip(int x0, int y0, int x1, int y1) { clip_ = {x0, y0, x1, y1}; }
  void no_clip() { clip_ = {0, 0, 1 << 30, 1 << 30}; }
  /// Advance width of the text in pixels.
  float measure(std::string_view text, float pixel_size);
  /// Height from the baseline to the top of capitals, in pixels.
  float ascent(float pixel_size);

 private:
  struct Glyph {
    int width = 0, rows = 0, left = 0, top = 0;
    float advance = 0;
    std::vector<uint8_t> coverage;
    // The coverage dilated by one pixel (3 x 3 maximum), one pixel larger on
    // every side: the outline is one blit of it under the glyph.
    std::vector<uint8_t> rim;
  };
  const Glyph& glyph(uint32_t codepoint, int pixel_size);
  /// Blends a coverage bitmap (w x h) whose top-left is at (x, y).
  void blit(Image& image, int x, int y, int w, int h, const uint8_t* coverage, const Color& color) const;

  void* library_ = nullptr;  // FT_Library
  void* face_ = nullptr;     // FT_Face
  std::map<std::pair<uint32_t, int>, Glyph> glyphs_;
  struct {
    int x0, y0, x1, y1;
  } clip_{0, 0, 1 << 30, 1 << 30};
};

/// Code points of UTF-8 text (invalid bytes become U+FFFD).
std::vector<uint32_t> decode_utf8(std::string_view text);

/// Blends a rectangle [x0, x1) x [y0, y1) of a colour into the image.
void fill_rect(Image& image, float x0, float y0, float x1, float y1, const Color& color);

}  // namespace c3d::sim::render::detail
