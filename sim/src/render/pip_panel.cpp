#include "pip_panel.h"

#include <algorithm>

#include "c3d/core/interaction/user_colors.h"
#include "c3d/core/number_text.h"

namespace c3d::sim::render::detail {

namespace {

using interaction::PanelGeometry;
using interaction::Rect;
using interaction::Widget;
using interaction::WidgetType;

struct PixelRect {
  float x0, y0, x1, y1;
};

PixelRect to_pixels(const Rect& r) {
  const double s = kPanelPixelsPerMetre;
  return {static_cast<float>((r.x0 + PanelGeometry::kHalfWidth) * s),
          static_cast<float>((PanelGeometry::kHalfHeight - r.y1) * s),
          static_cast<float>((r.x1 + PanelGeometry::kHalfWidth) * s),
          static_cast<float>((PanelGeometry::kHalfHeight - r.y0) * s)};
}

void frame(Image& im, const PixelRect& r, const Color& c, float w) {
  fill_rect(im, r.x0, r.y0, r.x1, r.y0 + w, c);
  fill_rect(im, r.x0, r.y1 - w, r.x1, r.y1, c);
  fill_rect(im, r.x0, r.y0 + w, r.x0 + w, r.y1 - w, c);
  fill_rect(im, r.x1 - w, r.y0 + w, r.x1, r.y1 - w, c);
}

/// Text shortened with "…" to fit `width` pixels.
std::string with_ellipsis(std::string text) {
  text.append("…");
  return text;
}

std::string fit(FontRasterizer& font, std::string text, float size, float width) {
  if (font.measure(text, size) <= width) return text;
  while (!text.empty() && font.measure(with_ellipsis(text), size) > width) {
    text.pop_back();
    while (!text.empty() && (static_cast<unsigned char>(text.back()) & 0xC0) == 0x80) text.pop_back();
  }
  return with_ellipsis(std::move(text));
}

/// Words wrapped into at most `lines` lines of `width` pixels.
std::vector<std::string> wrap(FontRasterizer& font, const std::string& text, float size, float width,
                              int lines) {
  std::vector<std::string> out;
  std::string line, word;
  auto flush_word = [&] {
    if (word.empty()) return;
    std::string candidate = line;
    if (!candidate.empty()) candidate.append(" ");
    candidate.append(word);
    if (font.measure(candidate, size) <= width || line.empty()) line = candidate;
    else {
      out.push_back(line);
      line = word;
    }
    word.clear();
  };
  for (char c : text) {
    if (c == ' ' || c == '\n') flush_word();
    else word += c;
  }
  flush_word();
  if (!line.empty()) out.push_back(line);
  if (static_cast<int>(out.size()) > lines) {
    out.resize(lines);
    out.back() = fit(font, with_ellipsis(out.back().append(" ")), size, width);
  }
  for (auto& l : out) l = fit(font, l, size, width);
  return out;
}

std::string format_value(double v) { return number_text(v, 3); }

}  // namespace

std::string panel_key(const interaction::UserView& v) {
  // Appended piece by piece: "|" + std::string trips GCC 12's false -Wrestrict (PR 105651).
  std::string k;
  auto add = [&k](const std::string& piece) {
    k += piece;
    k += '|';
  };
  add(std::to_string(v.menu_offset));
  add(v.open_menu ? std::to_string(static_cast<int>(*v.open_menu)) : std::string("-"));
  add(v.hovered);
  add(v.help);
  add(v.status);
  add(v.status_error ? "e" : "");
  add(v.point_mode ? "p" : "");
  add(std::to_string(v.active_layer));
  add(std::to_string(v.selection.size()));
  for (auto h : v.hidden_layers) add(std::to_string(h));
  for (const auto& [f, val] : v.slider_values) {
    add(f);
    add(format_value(val));
  }
  add(v.color);
  add(v.animating ? "a" : "");
  return k;
}

Image render_pip_panel(const interaction::UserView& view, const interaction::PipLayout& layout,
                       FontRasterizer& font) {
  const int w = static_cast<int>(2 * PanelGeometry::kHalfWidth * kPanelPixelsPerMetre + 0.5);
  const int h = static_cast<int>(2 * PanelGeometry::kHalfHeight * kPanelPixelsPerMetre + 0.5);
  Image im(w, h, 4);
  fill_rect(im, 0, 0, static_cast<float>(w), static_cast<float>(h), {0.13f, 0.15f, 0.19f, 0.92f});
  Color user{0.8f, 0.8f, 0.8f, 1};
  try {
    user = Color::from_hex(view.color.empty() ? interaction::user_color(view.user) : view.color);
  } catch (...) {
  }
  frame(im, {0, 0, static_cast<float>(w), static_cast<float>(h)}, user, 6);

  // Help note.
  const PixelRect help = to_pixels(PanelGeometry::kHelp);
  fill_rect(im, help.x0 + 8, help.y0 + 8, help.x1 - 8, help.y1 - 4, {0.98f, 0.95f, 0.75f, 1});
  const auto lines = wrap(font, view.help, 22, help.x1 - help.x0 - 40, 3);
  for (std::size_t i = 0; i < lines.size(); ++i)
    font.draw(im, help.x0 + 20, help.y0 + 38 + 30 * static_cast<float>(i), lines[i], 22,
              {0.1f, 0.1f, 0.1f, 1});

  for (const Widget& wd : layout.widgets(view.menu_offset, view.open_menu)) {
    PixelRect r = to_pixels(wd.rect);
    r = {r.x0 + 3, r.y0 + 3, r.x1 - 3, r.y1 - 3};
    Color fill{0.27f, 0.30f, 0.36f, 1};
    Color text{0.95f, 0.95f, 0.95f, 1};
    switch (wd.type) {
      case WidgetType::MenuTab:
        if (view.open_menu && wd.menu && *wd.menu == *view.open_menu) fill = {0.30f, 0.45f, 0.75f, 1};
        else fill = {0.22f, 0.32f, 0.50f, 1};
        break;
      case WidgetType::MenuLeft:
      case WidgetType::MenuRight: fill = {0.35f, 0.35f, 0.40f, 1}; break;
      case WidgetType::ToolDefine:
      case WidgetType::SystemButton:
        fill = {0.33f, 0.27f, 0.22f, 1};
        if (wd.system == interaction::SystemButton::Point && view.point_mode) {
          fill = {0.20f, 0.65f, 0.25f, 1};
        }
        // A running animation lights both of its buttons (either stops it).
        if ((wd.system == interaction::SystemButton::Animate ||
             wd.system == interaction::SystemButton::AnimateOnce) && view.animating) {
          fill = {0.20f, 0.65f, 0.25f, 1};
        }
        break;
      case WidgetType::Slider: fill = {0.22f, 0.22f, 0.26f, 1}; break;
      case WidgetType::OpButton: break;
    }
    fill_rect(im, r.x0, r.y0, r.x1, r.y1, fill);
    std::string label = wd.label;
    if (wd.type == WidgetType::Slider && wd.slider) {
      auto it = view.slider_values.find(wd.slider->field);
      const double value = it != view.slider_values.end() ? it->second
                                                          : wd.slider->value(wd.slider->initial_step);
      label.append(" = ").append(format_value(value)).append(" ").append(wd.slider->unit);
      // The slider's position.
      const double t = (wd.slider->step_of(value) - wd.slider->min_step) /
                       std::max(1.0, double(wd.slider->max_step - wd.slider->min_step));
      const float x = r.x0 + static_cast<float>(t) * (r.x1 - r.x0);
      fill_rect(im, x - 4, r.y0, x + 4, r.y1, {0.95f, 0.75f, 0.2f, 1});
    }
    const float size = wd.type == WidgetType::OpButton ? 19.0f : 20.0f;
    const std::string shown = fit(font, label, size, r.x1 - r.x0 - 12);
    const float ty = 0.5f * (r.y0 + r.y1) + 0.5f * font.ascent(size);
    font.draw(im, r.x0 + 7, ty, shown, size, text);
    if (wd.name == view.hovered) frame(im, r, {1.0f, 0.85f, 0.1f, 1}, 4);
  }

  // Status line (red for errors), with the active layer.
  const PixelRect st = to_pixels(PanelGeometry::kStatus);
  fill_rect(im, st.x0 + 8, st.y0 + 4, st.x1 - 8, st.y1 - 8,
            view.status_error ? Color{0.45f, 0.10f, 0.10f, 1} : Color{0.08f, 0.08f, 0.10f, 1});
  std::string status = view.status;
  std::string layer("layer ");
  layer.append(std::to_string(view.active_layer));
  const float lw = font.measure(layer, 20);
  font.draw(im, st.x0 + 20, 0.5f * (st.y0 + st.y1) + 8,
            fit(font, status, 22, st.x1 - st.x0 - lw - 60), 22, {0.95f, 0.95f, 0.95f, 1});
  font.draw(im, st.x1 - 20 - lw, 0.5f * (st.y0 + st.y1) + 8, layer, 20, {0.7f, 0.8f, 0.9f, 1});
  return im;
}

}  // namespace c3d::sim::render::detail
