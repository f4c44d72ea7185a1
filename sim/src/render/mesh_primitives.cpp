#include "mesh_primitives.h"

#include <array>
#include <cmath>
#include <numbers>

namespace c3d::sim::render::detail {

namespace {
Eigen::Vector3f f(const Vec3& v) { return v.cast<float>(); }
constexpr double kPi = std::numbers::pi;
}  // namespace

void orthonormal_basis(const Vec3& n, Vec3& u, Vec3& v) {
  const Vec3 a = std::abs(n.x()) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
  u = n.cross(a).normalized();
  v = n.cross(u);
}

RenderMesh sphere_mesh(const Vec3& c, double r, int slices, int stacks) {
  RenderMesh m;
  for (int i = 0; i <= stacks; ++i) {
    const double th = kPi * i / stacks;
    for (int j = 0; j <= slices; ++j) {
      const double ph = 2 * kPi * j / slices;
      const Vec3 n(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
      m.positions.push_back(f(c + r * n));
      m.normals.push_back(f(n));
    }
  }
  const auto row = static_cast<uint32_t>(slices + 1);
  for (int i = 0; i < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      const uint32_t a = i * row + j, b = a + row;
      if (i != 0) m.triangles.push_back({a, b, a + 1});
      if (i != stacks - 1) m.triangles.push_back({a + 1, b, b + 1});
    }
  return m;
}

RenderMesh tube_mesh(const std::vector<Vec3>& in, double radius, int sides, bool closed) {
  RenderMesh m;
  std::vector<Vec3> path;
  for (const auto& p : in)
    if (path.empty() || (p - path.back()).norm() > 1e-9) path.push_back(p);
  if (closed && path.size() > 2 && (path.front() - path.back()).norm() <= 1e-9) path.pop_back();
  if (path.size() < 2) return m;
  const std::size_t n = path.size();
  const std::size_t rings = closed ? n + 1 : n;
  auto at = [&](std::size_t i) -> const Vec3& { return path[i % n]; };
  auto tangent = [&](std::size_t i) {
    if (closed) return (at(i + 1) - at(i + n - 1)).normalized();
    if (i == 0) return (path[1] - path[0]).normalized();
    if (i == n - 1) return (path[n - 1] - path[n - 2]).normalized();
    return (path[i + 1] - path[i - 1]).normalized();
  };
  Vec3 t = tangent(0), u, v;
  orthonormal_basis(t, u, v);
  double arc = 0;
  for (std::size_t i = 0; i < rings; ++i) {
    if (i > 0) {
      arc += (at(i) - at(i - 1)).norm();
      const Vec3 t2 = tangent(i % n);
      // Parallel transport: rotate u by the rotation taking t to t2.
      const Vec3 axis = t.cross(t2);
      const double s = axis.norm(), c = t.dot(t2);
      if (s > 1e-12) {
        const Eigen::AngleAxisd rot(std::atan2(s, c), axis / s);
        u = rot * u;
      }
      u = (u - u.dot(t2) * t2).normalized();
      t = t2;
      v = t.cross(u);
    }
    const Vec3& p = at(i);
    for (int k = 0; k < sides; ++k) {
      const double a = 2 * kPi * k / sides;
      const Vec3 d = std::cos(a) * u + std::sin(a) * v;
      m.positions.push_back(f(p + radius * d));
      m.normals.push_back(f(d));
      m.arc_length.push_back(static_cast<float>(arc));
    }
  }
  const auto s = static_cast<uint32_t>(sides);
  for (uint32_t i = 0; i + 1 < rings; ++i)
    for (uint32_t k = 0; k < s; ++k) {
      const uint32_t a = i * s + k, b = i * s + (k + 1) % s, c = a + s, d = b + s;
      m.triangles.push_back({a, b, d});
      m.triangles.push_back({a, d, c});
    }
  if (!closed) {  // end caps
    for (int end = 0; end < 2; ++end) {
      const uint32_t ring = end == 0 ? 0 : static_cast<uint32_t>(rings - 1) * s;
      const Vec3 c = end == 0 ? path.front() : path.back();
      const Vec3 tn = end == 0 ? -tangent(0) : tangent(n - 1);
      const auto center = static_cast<uint32_t>(m.positions.size());
      m.positions.push_back(f(c));
      m.normals.push_back(f(tn));
      m.arc_length.push_back(m.arc_length[ring]);
      for (uint32_t k = 0; k < s; ++k) {
        m.positions.push_back(m.positions[ring + k]);
        m.normals.push_back(f(tn));
        m.arc_length.push_back(m.arc_length[ring]);
      }
      for (uint32_t k = 0; k < s; ++k) {
        const uint32_t a = center + 1 + k, b = center + 1 + (k + 1) % s;
        if (end == 0) m.triangles.push_back({center, b, a});
        else m.triangles.push_back({center, a, b});
      }
    }
  }
  return m;
}

RenderMesh cone_mesh(const Vec3& base, const Vec3& tip, double radius, int sides) {
  RenderMesh m;
  const Vec3 axis = tip - base;
  const double h = axis.norm();
  if (h <= 1e-12) return m;
  const Vec3 t = axis / h;
  Vec3 u, v;
  orthonormal_basis(t, u, v);
  const double slope = radius / h;
  for (int k = 0; k < sides; ++k) {
    const double a0 = 2 * kPi * k / sides, a1 = 2 * kPi * (k + 1) / sides, am = 0.5 * (a0 + a1);
    const Vec3 d0 = std::cos(a0) * u + std::sin(a0) * v, d1 = std::cos(a1) * u + std::sin(a1) * v;
    const Vec3 dm = std::cos(am) * u + std::sin(am) * v;
    const auto i = static_cast<uint32_t>(m.positions.size());
    m.positions.push_back(f(base + radius * d0));
    m.normals.push_back(f((d0 + slope * t).normalized()));
    m.positions.push_back(f(base + radius * d1));
    m.normals.push_back(f((d1 + slope * t).normalized()));
    m.positions.push_back(f(tip));
    m.normals.push_back(f((dm + slope * t).normalized()));
    m.triangles.push_back({i, i + 1, i + 2});
    const auto j = static_cast<uint32_t>(m.positions.size());  // base cap
    m.positions.push_back(f(base));
    m.positions.push_back(f(base + radius * d0));
    m.positions.push_back(f(base + radius * d1));
    for (int q = 0; q < 3; ++q) m.normals.push_back(f(-t));
    m.triangles.push_back({j, j + 2, j + 1});
  }
  return m;
}

RenderMesh arrow_mesh(const Vec3& from, const Vec3& to, double radius, int sides) {
  const Vec3 mid = from + 0.8 * (to - from);
  RenderMesh m = tube_mesh({from, mid}, radius, sides);
  append(m, cone_mesh(mid, to, radius * 2.6, sides));
  return m;
}

RenderMesh disc_mesh(const Vec3& c, const Vec3& normal, double r, int segments) {
  RenderMesh m;
  Vec3 u, v;
  const Vec3 n = normal.normalized();
  orthonormal_basis(n, u, v);
  m.positions.push_back(f(c));
  m.normals.push_back(f(n));
  for (int k = 0; k < segments; ++k) {
    const double a = 2 * kPi * k / segments;
    m.positions.push_back(f(c + r * (std::cos(a) * u + std::sin(a) * v)));
    m.normals.push_back(f(n));
  }
  for (uint32_t k = 0; k < static_cast<uint32_t>(segments); ++k)
    m.triangles.push_back({0, 1 + k, 1 + (k + 1) % static_cast<uint32_t>(segments)});
  return m;
}

RenderMesh box_mesh(const Vec3& c, const Vec3& x, const Vec3& y, const Vec3& z, const Vec3& h) {
  RenderMesh m;
  const Vec3 axes[3] = {x, y, z};
  for (int a = 0; a < 3; ++a)
    for (int sgn = -1; sgn <= 1; sgn += 2) {
      const Vec3 n = sgn * axes[a];
      const Vec3 p = axes[(a + 1) % 3] * h[(a + 1) % 3], q = axes[(a + 2) % 3] * h[(a + 2) % 3];
      const Vec3 fc = c + n * h[a];
      const auto i = static_cast<uint32_t>(m.positions.size());
      for (const Vec3& corner : std::array<Vec3, 4>{fc - p - q, fc + p - q, fc + p + q, fc - p + q}) {
        m.positions.push_back(f(corner));
        m.normals.push_back(f(n));
      }
      if (sgn > 0) {
        m.triangles.push_back({i, i + 1, i + 2});
        m.triangles.push_back({i, i + 2, i + 3});
      } else {
        m.triangles.push_back({i, i + 2, i + 1});
        m.triangles.push_back({i, i + 3, i + 2});
      }
    }
  return m;
}

RenderMesh from_triangle_mesh(const TriangleMesh& t) {
  RenderMesh m;
  m.positions.reserve(t.vertices.size());
  for (const auto& v : t.vertices) m.positions.push_back(f(v));
  if (t.normals.size() == t.vertices.size())
    for (const auto& n : t.normals) m.normals.push_back(f(n));
  m.triangles = t.triangles;
  return m;
}

void append(RenderMesh& to, const RenderMesh& from) {
  const auto offset = static_cast<uint32_t>(to.positions.size());
  const bool normals = to.normals.size() == to.positions.size() && from.normals.size() == from.positions.size();
  const bool arcs = to.arc_length.size() == to.positions.size() && from.arc_length.size() == from.positions.size();
  const bool colors = to.colors.size() == to.positions.size() && from.colors.size() == from.positions.size();
  to.positions.insert(to.positions.end(), from.positions.begin(), from.positions.end());
  if (normals) to.normals.insert(to.normals.end(), from.normals.begin(), from.normals.end());
  else to.normals.clear();
  if (arcs) to.arc_length.insert(to.arc_length.end(), from.arc_length.begin(), from.arc_length.end());
  else to.arc_length.clear();
  if (colors) to.colors.insert(to.colors.end(), from.colors.begin(), from.colors.end());
  else to.colors.clear();
  for (auto t : from.triangles) to.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
}

void append_polyline(std::vector<Eigen::Vector3f>& s, const std::vector<Vec3>& p, bool closed) {
  for (std::size_t i = 0; i + 1 < p.size(); ++i) {
    s.push_back(f(p[i]));
    s.push_back(f(p[i + 1]));
  }
  if (closed && p.size() > 2) {
    s.push_back(f(p.back()));
    s.push_back(f(p.front()));
  }
}

}  // namespace c3d::sim::render::detail
