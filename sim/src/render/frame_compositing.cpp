#include "frame_compositing.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace c3d::sim::render::detail {

namespace {
uint8_t to_byte(float v) {
  return static_cast<uint8_t>(std::clamp(std::lround(v * 255.0f), 0L, 255L));
}
}  // namespace

void validate_view(const View& view) {
  if (view.width <= 0 || view.height <= 0)
    throw RenderError("the view has no size (" + std::to_string(view.width) + " x " +
                      std::to_string(view.height) + " pixels)");
  if (view.width > 16384 || view.height > 16384)
    throw RenderError("the view is larger than 16384 pixels on a side");
  if (view.viewports.empty()) throw RenderError("the view has no camera");
  for (const auto& vp : view.viewports) {
    const auto& in = vp.camera.intrinsics;
    if (in.width <= 0 || in.height <= 0 || vp.x < 0 || vp.y < 0 || vp.x + in.width > view.width ||
        vp.y + in.height > view.height)
      throw RenderError("a viewport (" + std::to_string(in.width) + " x " +
                        std::to_string(in.height) + " at " + std::to_string(vp.x) + ", " +
                        std::to_string(vp.y) + ") does not fit the " + std::to_string(view.width) +
                        " x " + std::to_string(view.height) + " image");
    if (!(in.fx > 0) || !(in.fy > 0) || !std::isfinite(in.cx) || !std::isfinite(in.cy))
      throw RenderError("a camera has no valid intrinsics (fx and fy must be positive)");
    if (!vp.camera.rotation.allFinite() || !vp.camera.translation.allFinite())
      throw RenderError("a camera pose is not finite");
    if (!(vp.camera.near_clip > 0) || !(vp.camera.far_clip > vp.camera.near_clip))
      throw RenderError("a camera's clipping range is empty");
  }
}

Image scaled_rgb(const Image& source, int width, int height) {
  Image rgb = source;
  if (source.channels != 3) {
    cv::Mat in(source.height, source.width, CV_8UC(source.channels),
               const_cast<uint8_t*>(source.pixels.data()), source.stride());
    cv::Mat out;
    cv::cvtColor(in, out, source.channels == 1 ? cv::COLOR_GRAY2RGB : cv::COLOR_RGBA2RGB);
    rgb = Image(out.cols, out.rows, 3);
    for (int y = 0; y < out.rows; ++y) std::memcpy(rgb.row(y), out.ptr(y), rgb.stride());
  }
  if (rgb.width == width && rgb.height == height) return rgb;
  cv::Mat in(rgb.height, rgb.width, CV_8UC3, rgb.pixels.data(), rgb.stride());
  cv::Mat out;
  cv::resize(in, out, cv::Size(width, height), 0, 0, cv::INTER_LINEAR);
  Image result(width, height, 3);
  for (int y = 0; y < height; ++y) std::memcpy(result.row(y), out.ptr(y), result.stride());
  return result;
}

Image background_image(const Scene& scene, int width, int height) {
  if (scene.background && !scene.background->empty())
    return scaled_rgb(*scene.background, width, height);
  Image image(width, height, 3);
  const uint8_t c[3] = {to_byte(scene.clear_color.r), to_byte(scene.clear_color.g),
                        to_byte(scene.clear_color.b)};
  for (std::size_t i = 0; i < image.pixels.size(); i += 3) std::memcpy(&image.pixels[i], c, 3);
  return image;
}

void draw_overlays(Image& image, const Scene& scene, const View& view, FontRasterizer& font) {
  if (!scene.labels.empty()) {
    for (const auto& vp : view.viewports) {
      const auto& in = vp.camera.intrinsics;
      font.clip(vp.x, vp.y, vp.x + in.width, vp.y + in.height);
      for (const auto& label : scene.labels) {
        Vec2 px;
        if (!vp.camera.project(label.anchor, px)) continue;
        if (vp.camera.to_camera(label.anchor).z() > vp.camera.far_clip) continue;
        font.draw(image, vp.x + static_cast<float>(px.x()) + label.offset.x(),
                  vp.y + static_cast<float>(px.y()) - label.offset.y(), label.text, label.pixel_size,
                  label.color, label.outline);
      }
      font.no_clip();
    }
  }
  for (const auto& r : scene.overlay_rects) fill_rect(image, r.x0, r.y0, r.x1, r.y1, r.color);
  for (const auto& t : scene.overlay_texts)
    font.draw(image, t.x, t.y, t.text, t.pixel_size, t.color, t.outline);
}

RenderStats count_scene(const Scene& scene, const View& view) {
  RenderStats s;
  const std::size_t n = view.viewports.size();
  for (const auto& m : scene.meshes)
    if (m.mesh && !m.mesh->triangles.empty()) {
      s.meshes += n;
      s.triangles += n * m.mesh->triangles.size();
    }
  for (const auto& l : scene.lines)
    if (l.segments) s.lines += n * (l.segments->size() / 2);
  s.quads = n * scene.quads.size();
  s.labels = n * scene.labels.size();
  return s;
}

}  // namespace c3d::sim::render::detail
