#include "gl_shaders.h"

#include <vector>

#include "c3d/sim/render/renderer.h"

namespace c3d::sim::render::detail {

const char* const kMeshVertexShader = R"(#version 450 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_color;
layout(location = 3) in float a_arc;
uniform mat4 u_view;        // world -> GL eye
uniform mat4 u_projection;
uniform vec4 u_color;
uniform int u_vertex_colors;
out vec3 v_normal;
out vec3 v_eye;
out vec4 v_color;
out float v_arc;
void main() {
  vec4 eye = u_view * vec4(a_position, 1.0);
  v_eye = eye.xyz;
  v_normal = mat3(u_view) * a_normal;
  v_color = u_vertex_colors != 0 ? vec4(a_color.rgb, a_color.a * u_color.a) : u_color;
  v_arc = a_arc;
  gl_Position = u_projection * eye;
}
)";

const char* const kMeshFragmentShader = R"(#version 450 core
in vec3 v_normal;
in vec3 v_eye;
in vec4 v_color;
in float v_arc;
uniform int u_lit;
uniform vec3 u_light;   // direction the light travels, GL eye coordinates
uniform float u_dash;   // dash length in metres, 0: solid
out vec4 frag_color;
void main() {
  if (u_dash > 0.0 && mod(v_arc, 2.0 * u_dash) > u_dash) discard;
  vec4 c = v_color;
  if (u_lit != 0) {
    vec3 n = normalize(v_normal);
    if (!gl_FrontFacing) n = -n;
    vec3 l = normalize(-u_light);
    vec3 v = normalize(-v_eye);
    if (dot(n, v) < 0.0) n = -n;  // meshes of either orientation light the same
    float diffuse = max(dot(n, l), 0.0);
    vec3 h = normalize(l + v);
    float specular = pow(max(dot(n, h), 0.0), 40.0) * 0.3;
    c.rgb = c.rgb * (0.32 + 0.68 * diffuse) + vec3(specular);
  }
  frag_color = vec4(clamp(c.rgb, 0.0, 1.0), c.a);
}
)";

const char* const kQuadVertexShader = R"(#version 450 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec2 a_uv;
uniform mat4 u_view;
uniform mat4 u_projection;
uniform int u_clip_space;  // the background: positions are clip coordinates
out vec2 v_uv;
void main() {
  v_uv = a_uv;
  gl_Position = u_clip_space != 0 ? vec4(a_position, 1.0)
                                  : u_projection * (u_view * vec4(a_position, 1.0));
}
)";

const char* const kQuadFragmentShader = R"(#version 450 core
in vec2 v_uv;
uniform sampler2D u_texture;
uniform float u_opacity;
out vec4 frag_color;
void main() {
  vec4 c = texture(u_texture, v_uv);
  frag_color = vec4(c.rgb, c.a * u_opacity);
}
)";

namespace {
GLuint compile(GLenum type, const char* source) {
  GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    GLint len = 0;
    glGetShaderiv(s, GL_INFO_LOG_LENGTH, &len);
    std::vector<char> log(static_cast<std::size_t>(len) + 1, 0);
    glGetShaderInfoLog(s, len, nullptr, log.data());
    glDeleteShader(s);
    throw RenderError(std::string("a shader did not compile: ") + log.data());
  }
  return s;
}
}  // namespace

GLuint build_program(const char* vertex_source, const char* fragment_source) {
  GLuint vs = compile(GL_VERTEX_SHADER, vertex_source);
  GLuint fs = compile(GL_FRAGMENT_SHADER, fragment_source);
  GLuint p = glCreateProgram();
  glAttachShader(p, vs);
  glAttachShader(p, fs);
  glLinkProgram(p);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint len = 0;
    glGetProgramiv(p, GL_INFO_LOG_LENGTH, &len);
    std::vector<char> log(static_cast<std::size_t>(len) + 1, 0);
    glGetProgramInfoLog(p, len, nullptr, log.data());
    glDeleteProgram(p);
    throw RenderError(std::string("a shader program did not link: ") + log.data());
  }
  return p;
}

}  // namespace c3d::sim::render::detail
