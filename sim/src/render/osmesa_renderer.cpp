// The OSMesa backend: an OpenGL 4.5 core context on Mesa's llvmpipe without a
// window (shared/notes/stack.md: never link libGL beside OSMesa, glFinish
// before reading, the buffer is bottom-up). Everything is drawn into a
// multisampled framebuffer object, resolved and read back; meshes, line sets
// and textures stay on the "GPU" between frames, keyed by their shared
// objects (a weak_ptr tells a freed one from a new one at the same address).
#include <GL/osmesa.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <memory>
#include <vector>

#include "c3d/sim/render/renderer.h"
#include "font_rasterizer.h"
#include "frame_compositing.h"
#include "gl_matrices.h"
#include "gl_shaders.h"

namespace c3d::sim::render {

namespace {

using detail::FontRasterizer;

struct GpuGeometry {
  std::weak_ptr<const void> owner;
  GLuint vao = 0, vbo = 0, ebo = 0;
  GLsizei count = 0;  // indices (meshes) or vertices (lines)
  bool has_normals = false, has_colors = false;
  Eigen::Vector3f center = Eigen::Vector3f::Zero();
  uint64_t used = 0;
};

struct GpuTexture {
  std::weak_ptr<const void> owner;
  GLuint id = 0;
  uint64_t used = 0;
};

/// One transparent thing to draw, with its distance from the eye.
struct TransparentDraw {
  float depth;
  std::size_t order;
  int kind;  // 0 mesh, 1 line, 2 quad
  std::size_t index;
};

class OsMesaRenderer final : public Renderer {
 public:
  explicit OsMesaRenderer(const RendererOptions& options)
      : options_(options), font_(options.font_path) {
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24,
                           OSMESA_STENCIL_BITS, 0, OSMESA_ACCUM_BITS, 0,
                           OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION, 4, OSMESA_CONTEXT_MINOR_VERSION, 5, 0};
    context_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!context_) throw RenderError("OSMesa could not create an OpenGL 4.5 core context");
    make_current();
    mesh_program_ = detail::build_program(detail::kMeshVertexShader, detail::kMeshFragmentShader);
    quad_program_ = detail::build_program(detail::kQuadVertexShader, detail::kQuadFragmentShader);
    glGenVertexArrays(1, &quad_vao_);
    glGenBuffers(1, &quad_vbo_);
    glBindVertexArray(quad_vao_);
    glBindBuffer(GL_ARRAY_BUFFER, quad_vbo_);
    glBufferData(GL_ARRAY_BUFFER, 4 * 5 * sizeof(float), nullptr, GL_DYNAMIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 5 * sizeof(float), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 5 * sizeof(float),
                          reinterpret_cast<void*>(3 * sizeof(float)));
    glBindVertexArray(0);
    GLint max_samples = 1;
    glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
    samples_ = std::clamp(options.msaa_samples, 1, std::max(1, max_samples));
  }

  ~OsMesaRenderer() override {
    if (!context_) return;
    make_current();
    for (auto& [k, g] : geometry_) free_geometry(g);
    for (auto& [k, t] : textures_) glDeleteTextures(1, &t.id);
    free_framebuffers();
    glDeleteBuffers(1, &quad_vbo_);
    glDeleteVertexArrays(1, &quad_vao_);
    glDeleteProgram(mesh_program_);
    glDeleteProgram(quad_program_);
    OSMesaDestroyContext(context_);
  }

  Image render(const Scene& scene, const View& view) override {
    detail::validate_view(view);
    make_current();
    ++frame_;
    stats_ = detail::count_scene(scene, view);
    ensure_framebuffers(view.width, view.height);
    glBindFramebuffer(GL_FRAMEBUFFER, samples_ > 1 ? msaa_fbo_ : resolve_fbo_);
    glViewport(0, 0, view.width, view.height);
    glDisable(GL_SCISSOR_TEST);
    glClearColor(scene.clear_color.r, scene.clear_color.g, scene.clear_color.b, 1.0f);
    glClearDepth(1.0);
    glDepthMask(GL_TRUE);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (scene.background && !scene.background->empty()) draw_background(scene.background);
    for (const auto& vp : view.viewports) draw_viewport(scene, vp, view.height);
    if (samples_ > 1) {
      glBindFramebuffer(GL_READ_FRAMEBUFFER, msaa_fbo_);
      glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_);
      glBlitFramebuffer(0, 0, view.width, view.height, 0, 0, view.width, view.height,
                        GL_COLOR_BUFFER_BIT, GL_NEAREST);
    }
    glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo_);
    glFinish();
    std::vector<uint8_t>& rgba = readback_;  // kept: no fresh pages every frame
    rgba.resize(static_cast<std::size_t>(view.width) * view.height * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, view.width, view.height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    if (GLenum err = glGetError(); err != GL_NO_ERROR)
      throw RenderError("OpenGL error " + std::to_string(err) + " while rendering");
    Image image;
    image.width = view.width;
    image.height = view.height;
    image.channels = 3;
    image.pixels.resize(static_cast<std::size_t>(view.width) * view.height * 3);
    for (int y = 0; y < view.height; ++y) {  // GL rows are bottom-up
      const uint8_t* src = rgba.data() + static_cast<std::size_t>(view.height - 1 - y) * view.width * 4;
      uint8_t* dst = image.row(y);
      for (int x = 0; x < view.width; ++x) std::memcpy(dst + 3 * x, src + 4 * x, 3);
    }
    collect_garbage();
    detail::draw_overlays(image, scene, view, font_);
    return image;
  }

  const RenderStats& last_stats() const override { return stats_; }
  std::string backend_name() const override { return "osmesa"; }

 private:
  void make_current() {
    if (!OSMesaMakeCurrent(context_, dummy_, GL_UNSIGNED_BYTE, 4, 4))
      throw RenderError("OSMesa could not make its context current");
  }

  void free_framebuffers() {
    if (msaa_fbo_) glDeleteFramebuffers(1, &msaa_fbo_);
    if (resolve_fbo_) glDeleteFramebuffers(1, &resolve_fbo_);
    GLuint rbs[] = {msaa_color_, msaa_depth_, resolve_color_, resolve_depth_};
    for (GLuint rb : rbs)
      if (rb) glDeleteRenderbuffers(1, &rb);
    msaa_fbo_ = resolve_fbo_ = msaa_color_ = msaa_depth_ = resolve_color_ = resolve_depth_ = 0;
  }

  void ensure_framebuffers(int w, int h) {
    if (w == fb_width_ && h == fb_height_ && resolve_fbo_) return;
    free_framebuffers();
    auto make = [&](GLuint& fbo, GLuint& color, GLuint& depth, int samples) {
      glGenFramebuffers(1, &fbo);
      glBindFramebuffer(GL_FRAMEBUFFER, fbo);
      glGenRenderbuffers(1, &color);
      glBindRenderbuffer(GL_RENDERBUFFER, color);
      glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, w, h);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
      glGenRenderbuffers(1, &depth);
      glBindRenderbuffer(GL_RENDERBUFFER, depth);
      glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, w, h);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
      if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw RenderError("the offscreen framebuffer (" + std::to_string(w) + " x " +
                          std::to_string(h) + ", " + std::to_string(samples) +
                          " samples) is incomplete");
    };
    if (samples_ > 1) make(msaa_fbo_, msaa_color_, msaa_depth_, samples_);
    make(resolve_fbo_, resolve_color_, resolve_depth_, 0);
    fb_width_ = w;
    fb_height_ = h;
  }

  static void free_geometry(GpuGeometry& g) {
    if (g.ebo) glDeleteBuffers(1, &g.ebo);
    if (g.vbo) glDeleteBuffers(1, &g.vbo);
    if (g.vao) glDeleteVertexArrays(1, &g.vao);
    g = {};
  }

  /// Frees GPU copies of meshes, line sets and textures that are gone.
  void collect_garbage() {
    for (auto it = geometry_.begin(); it != geometry_.end();) {
      if (it->second.owner.expired() || it->second.used + 120 < frame_) {
        free_geometry(it->second);
        it = geometry_.erase(it);
      } else {
        ++it;
      }
    }
    for (auto it = textures_.begin(); it != textures_.end();) {
      if (it->second.owner.expired() || it->second.used + 2 < frame_) {
        glDeleteTextures(1, &it->second.id);
        it = textures_.erase(it);
      } else {
        ++it;
      }
    }
  }

  GpuGeometry* cached(const void* key, const std::shared_ptr<const void>& owner) {
    auto it = geometry_.find(key);
    if (it == geometry_.end()) return nullptr;
    if (it->second.owner.lock() != owner) {  // freed and a new object at the address
      free_geometry(it->second);
      geometry_.erase(it);
      return nullptr;
    }
    it->second.used = frame_;
    return &it->second;
  }

  const GpuGeometry& mesh_geometry(const RenderMeshPtr& mesh) {
    if (GpuGeometry* g = cached(mesh.get(), mesh)) return *g;
    ++stats_.mesh_uploads;
    const RenderMesh& m = *mesh;
    const std::size_t n = m.positions.size();
    GpuGeometry g;
    g.owner = mesh;
    g.used = frame_;
    g.has_normals = m.normals.size() == n;
    g.has_colors = m.colors.size() == n;
    const bool has_arc = m.arc_length.size() == n;
    std::vector<float> data;
    data.reserve(n * 11);
    Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e30f), hi = -lo;
    for (const auto& p : m.positions) {
      data.insert(data.end(), {p.x(), p.y(), p.z()});
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    g.center = n ? Eigen::Vector3f(0.5f * (lo + hi)) : Eigen::Vector3f::Zero();
    const std::size_t normal_offset = data.size();
    if (g.has_normals)
      for (const auto& v : m.normals) data.insert(data.end(), {v.x(), v.y(), v.z()});
    const std::size_t color_offset = data.size();
    if (g.has_colors)
      for (const auto& c : m.colors) data.insert(data.end(), {c.r, c.g, c.b, c.a});
    const std::size_t arc_offset = data.size();
    if (has_arc) data.insert(data.end(), m.arc_length.begin(), m.arc_length.end());
    glGenVertexArrays(1, &g.vao);
    glBindVertexArray(g.vao);
    glGenBuffers(1, &g.vbo);
    glBindBuffer(GL_ARRAY_BUFFER, g.vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(),
                 GL_STATIC_DRAW);
    auto attrib = [](GLuint loc, int size, std::size_t offset) {
      glEnableVertexAttribArray(loc);
      glVertexAttribPointer(loc, size, GL_FLOAT, GL_FALSE, 0,
                            reinterpret_cast<void*>(offset * sizeof(float)));
    };
    attrib(0, 3, 0);
    if (g.has_normals) attrib(1, 3, normal_offset);
    if (g.has_colors) attrib(2, 4, color_offset);
    if (has_arc) attrib(3, 1, arc_offset);
    glGenBuffers(1, &g.ebo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ebo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                 static_cast<GLsizeiptr>(m.triangles.size() * 3 * sizeof(uint32_t)),
                 m.triangles.data(), GL_STATIC_DRAW);
    g.count = static_cast<GLsizei>(m.triangles.size() * 3);
    glBindVertexArray(0);
    return geometry_.emplace(mesh.get(), g).first->second;
  }

  const GpuGeometry& line_geometry(const std::shared_ptr<const std::vector<Eigen::Vector3f>>& seg) {
    if (GpuGeometry* g = cached(seg.get(), seg)) return *g;
    const auto& s = *seg;
    const std::size_t n = s.size() / 2 * 2;
    GpuGeometry g;
    g.owner = seg;
    g.used = frame_;
    std::vector<float> data;
    data.reserve(n * 4);
    Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e30f), hi = -lo;
    for (std::size_t i = 0; i < n; ++i) {
      data.insert(data.end(), {s[i].x(), s[i].y(), s[i].z()});
      lo = lo.cwiseMin(s[i]);
      hi = hi.cwiseMax(s[i]);
    }
    g.center = n ? Eigen::Vector3f(0.5f * (lo + hi)) : Eigen::Vector3f::Zero();
    const std::size_t arc_offset = data.size();
    for (std::size_t i = 0; i < n; i += 2) {
      data.push_back(0.0f);
      data.push_back((s[i + 1] - s[i]).norm());
    }
    glGenVertexArrays(1, &g.vao);
    glBindVertexArray(g.vao);
    glGenBuffers(1, &g.vbo);
    glBindBuffer(GL_ARRAY_BUFFER, g.vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(),
                 GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    glEnableVertexAttribArray(3);
    glVertexAttribPointer(3, 1, GL_FLOAT, GL_FALSE, 0,
                          reinterpret_cast<void*>(arc_offset * sizeof(float)));
    g.count = static_cast<GLsizei>(n);
    glBindVertexArray(0);
    return geometry_.emplace(seg.get(), g).first->second;
  }

  GLuint texture(const std::shared_ptr<const Image>& image) {
    auto it = textures_.find(image.get());
    if (it != textures_.end() && it->second.owner.lock() == image) {
      it->second.used = frame_;
      return it->second.id;
    }
    if (it != textures_.end()) {
      glDeleteTextures(1, &it->second.id);
      textures_.erase(it);
    }
    GpuTexture t;
    t.owner = image;
    t.used = frame_;
    glGenTextures(1, &t.id);
    glBindTexture(GL_TEXTURE_2D, t.id);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    const Image& im = *image;
    GLenum format = im.channels == 1 ? GL_RED : im.channels == 3 ? GL_RGB : GL_RGBA;
    GLenum internal = im.channels == 1 ? GL_R8 : im.channels == 3 ? GL_RGB8 : GL_RGBA8;
    if (im.channels != 1 && im.channels != 3 && im.channels != 4)
      throw RenderError("a texture has " + std::to_string(im.channels) +
                        " channels (1, 3 or 4 are drawn)");
    glTexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(internal), im.width, im.height, 0, format,
                 GL_UNSIGNED_BYTE, im.pixels.data());
    if (im.channels == 1) {
      const GLint swizzle[] = {GL_RED, GL_RED, GL_RED, GL_ONE};
      glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_RGBA, swizzle);
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    return textures_.emplace(image.get(), t).first->second.id;
  }

  void draw_background(const std::shared_ptr<const Image>& background) {
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glUseProgram(quad_program_);
    glUniform1i(glGetUniformLocation(quad_program_, "u_clip_space"), 1);
    glUniform1f(glGetUniformLocation(quad_program_, "u_opacity"), 1.0f);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, texture(background));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glUniform1i(glGetUniformLocation(quad_program_, "u_texture"), 0);
    const float v[] = {-1, 1, 0, 0, 0, 1, 1, 0, 1, 0, 1, -1, 0, 1, 1, -1, -1, 0, 0, 1};
    glBindVertexArray(quad_vao_);
    glBindBuffer(GL_ARRAY_BUFFER, quad_vbo_);
    glBufferSubData(GL_ARRAY_BUFFER, 0, sizeof(v), v);
    glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
    glBindVertexArray(0);
  }

  void set_camera_uniforms(GLuint program) {
    glUniformMatrix4fv(glGetUniformLocation(program, "u_view"), 1, GL_FALSE, view_.data());
    glUniformMatrix4fv(glGetUniformLocation(program, "u_projection"), 1, GL_FALSE,
                       projection_.data());
  }

  void set_pass_state(Pass pass) {
    glEnable(GL_DEPTH_TEST);
    if (pass == Pass::Opaque) {
      glDepthFunc(GL_LESS);
      glDepthMask(GL_TRUE);
      glDisable(GL_BLEND);
    } else {
      glDepthFunc(GL_LEQUAL);
      glDepthMask(GL_FALSE);
      glEnable(GL_BLEND);
      glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    }
    if (pass == Pass::XRay) glDisable(GL_DEPTH_TEST);
    if (pass == Pass::Overlay) {
      glEnable(GL_POLYGON_OFFSET_LINE);
      glEnable(GL_POLYGON_OFFSET_FILL);
      glPolygonOffset(-1.0f, -4.0f);
    } else {
      glDisable(GL_POLYGON_OFFSET_LINE);
      glDisable(GL_POLYGON_OFFSET_FILL);
    }
  }

  void draw_mesh(const MeshItem& item) {
    if (!item.mesh || item.mesh->triangles.empty()) return;
    const GpuGeometry& g = mesh_geometry(item.mesh);
    glUseProgram(mesh_program_);
    glUniform4f(u_color_, item.color.r, item.color.g, item.color.b, item.color.a);
    glUniform1i(u_vertex_colors_, g.has_colors ? 1 : 0);
    glUniform1i(u_lit_, item.lit && g.has_normals && item.style != MeshStyle::Wireframe ? 1 : 0);
    glUniform1f(u_dash_, item.style == MeshStyle::Dashed ? item.dash_length : 0.0f);
    if (item.style == MeshStyle::Wireframe) {
      glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
      glLineWidth(std::max(1.0f, item.line_width));
    }
    glBindVertexArray(g.vao);
    glDrawElements(GL_TRIANGLES, g.count, GL_UNSIGNED_INT, nullptr);
    glBindVertexArray(0);
    if (item.style == MeshStyle::Wireframe) glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  }

  void draw_lines(const LineItem& item) {
    if (!item.segments || item.segments->size() < 2) return;
    const GpuGeometry& g = line_geometry(item.segments);
    glUseProgram(mesh_program_);
    glUniform4f(u_color_, item.color.r, item.color.g, item.color.b, item.color.a);
    glUniform1i(u_vertex_colors_, 0);
    glUniform1i(u_lit_, 0);
    glUniform1f(u_dash_, item.dashed ? item.dash_length : 0.0f);
    glLineWidth(std::max(1.0f, item.width));
    glBindVertexArray(g.vao);
    glDrawArrays(GL_LINES, 0, g.count);
    glBindVertexArray(0);
  }

  void draw_quad(const TexturedQuad& q) {
    if (!q.texture || q.texture->empty()) return;
    glUseProgram(quad_program_);
    set_camera_uniforms(quad_program_);
    glUniform1i(glGetUniformLocation(quad_program_, "u_clip_space"), 0);
    glUniform1f(glGetUniformLocation(quad_program_, "u_opacity"), q.opacity);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, texture(q.texture));
    const GLint filter = q.nearest ? GL_NEAREST : GL_LINEAR;
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
    glUniform1i(glGetUniformLocation(quad_program_, "u_texture"), 0);
    const float uv[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    float v[20];
    for (int i = 0; i < 4; ++i) {
      v[5 * i + 0] = static_cast<float>(q.corners[i].x());
      v[5 * i + 1] = static_cast<float>(q.corners[i].y());
      v[5 * i + 2] = static_cast<float>(q.corners[i].z());
      v[5 * i + 3] = uv[i][0];
      v[5 * i + 4] = uv[i][1];
    }
    if (!q.two_sided) {
      // Front = the side x × y faces: corners run clockwise seen from there in
      // image order, so GL's winding (counter-clockwise front) is reversed.
      glEnable(GL_CULL_FACE);
      glFrontFace(GL_CW);
      glCullFace(GL_BACK);
    }
    glBindVertexArray(quad_vao_);
    glBindBuffer(GL_ARRAY_BUFFER, quad_vbo_);
    glBufferSubData(GL_ARRAY_BUFFER, 0, sizeof(v), v);
    glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
    glBindVertexArray(0);
    glDisable(GL_CULL_FACE);
    glFrontFace(GL_CCW);
  }

  float eye_depth(const Eigen::Vector3f& world) const {
    return -(view_ * world.homogeneous())(2);
  }

  void draw_viewport(const Scene& scene, const Viewport& vp, int image_height) {
    const auto& in = vp.camera.intrinsics;
    const int gl_y = image_height - vp.y - in.height;
    glViewport(vp.x, gl_y, in.width, in.height);
    glEnable(GL_SCISSOR_TEST);
    glScissor(vp.x, gl_y, in.width, in.height);
    glDepthMask(GL_TRUE);
    glClear(GL_DEPTH_BUFFER_BIT);
    view_ = detail::gl_view_matrix(vp.camera);
    projection_ = detail::gl_projection_matrix(vp.camera);
    glUseProgram(mesh_program_);
    set_camera_uniforms(mesh_program_);
    u_color_ = glGetUniformLocation(mesh_program_, "u_color");
    u_vertex_colors_ = glGetUniformLocation(mesh_program_, "u_vertex_colors");
    u_lit_ = glGetUniformLocation(mesh_program_, "u_lit");
    u_dash_ = glGetUniformLocation(mesh_program_, "u_dash");
    const Eigen::Vector3f light(scene.light_direction.x(), -scene.light_direction.y(),
                                -scene.light_direction.z());  // camera -> GL eye axes
    glUniform3f(glGetUniformLocation(mesh_program_, "u_light"), light.x(), light.y(), light.z());
    glVertexAttrib3f(1, 0, 0, 1);
    glVertexAttrib4f(2, 1, 1, 1, 1);
    glVertexAttrib1f(3, 0);

    set_pass_state(Pass::Opaque);
    for (const auto& m : scene.meshes)
      if (m.pass == Pass::Opaque) draw_mesh(m);
    for (const auto& l : scene.lines)
      if (l.pass == Pass::Opaque) draw_lines(l);
    for (const auto& q : scene.quads)
      if (q.pass == Pass::Opaque) draw_quad(q);

    std::vector<TransparentDraw> order;
    std::size_t k = 0;
    for (std::size_t i = 0; i < scene.meshes.size(); ++i, ++k)
      if (scene.meshes[i].pass == Pass::Transparent && scene.meshes[i].mesh &&
          !scene.meshes[i].mesh->triangles.empty())
        order.push_back({eye_depth(mesh_geometry(scene.meshes[i].mesh).center), k, 0, i});
    for (std::size_t i = 0; i < scene.lines.size(); ++i, ++k)
      if (scene.lines[i].pass == Pass::Transparent && scene.lines[i].segments &&
          scene.lines[i].segments->size() >= 2)
        order.push_back({eye_depth(line_geometry(scene.lines[i].segments).center), k, 1, i});
    for (std::size_t i = 0; i < scene.quads.size(); ++i, ++k)
      if (scene.quads[i].pass == Pass::Transparent) {
        Vec3 c = Vec3::Zero();
        for (const auto& p : scene.quads[i].corners) c += p / 4.0;
        order.push_back({eye_depth(c.cast<float>()), k, 2, i});
      }
    std::stable_sort(order.begin(), order.end(), [](const TransparentDraw& a, const TransparentDraw& b) {
      return a.depth > b.depth;  // farthest first
    });
    set_pass_state(Pass::Transparent);
    glUseProgram(mesh_program_);
    for (const auto& d : order) {
      if (d.kind == 0) draw_mesh(scene.meshes[d.index]);
      else if (d.kind == 1) draw_lines(scene.lines[d.index]);
      else draw_quad(scene.quads[d.index]);
    }

    set_pass_state(Pass::XRay);
    for (const auto& m : scene.meshes)
      if (m.pass == Pass::XRay) draw_mesh(m);
    for (const auto& l : scene.lines)
      if (l.pass == Pass::XRay) draw_lines(l);

    set_pass_state(Pass::Overlay);
    for (const auto& m : scene.meshes)
      if (m.pass == Pass::Overlay) draw_mesh(m);
    for (const auto& l : scene.lines)
      if (l.pass == Pass::Overlay) draw_lines(l);
    for (const auto& q : scene.quads)
      if (q.pass == Pass::Overlay) draw_quad(q);
    set_pass_state(Pass::Opaque);
    glDisable(GL_SCISSOR_TEST);
  }

  RendererOptions options_;
  FontRasterizer font_;
  OSMesaContext context_ = nullptr;
  uint8_t dummy_[4 * 4 * 4] = {};
  GLuint mesh_program_ = 0, quad_program_ = 0, quad_vao_ = 0, quad_vbo_ = 0;
  GLint u_color_ = -1, u_vertex_colors_ = -1, u_lit_ = -1, u_dash_ = -1;
  int samples_ = 1;
  int fb_width_ = 0, fb_height_ = 0;
  GLuint msaa_fbo_ = 0, msaa_color_ = 0, msaa_depth_ = 0;
  GLuint resolve_fbo_ = 0, resolve_color_ = 0, resolve_depth_ = 0;
  std::map<const void*, GpuGeometry> geometry_;
  std::map<const void*, GpuTexture> textures_;
  Eigen::Matrix4f view_ = Eigen::Matrix4f::Identity(), projection_ = Eigen::Matrix4f::Identity();
  uint64_t frame_ = 0;
  RenderStats stats_;
  std::vector<uint8_t> readback_;
};

}  // namespace

std::unique_ptr<Renderer> make_osmesa_renderer(const RendererOptions& options) {
  return std::make_unique<OsMesaRenderer>(options);
}

}  // namespace c3d::sim::render
