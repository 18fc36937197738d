#include "scene/shape_tessellation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Geometry>

namespace srsplan {

TriangleMesh TessellateBox(const Eigen::Vector3d& size_m) {
  TriangleMesh m;
  const Eigen::Vector3d h = 0.5 * size_m;
  for (int i = 0; i < 8; ++i) {
    m.vertices.emplace_back((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z());
  }
  // Two triangles per face, counter-clockwise seen from outside.
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    m.triangles.emplace_back(f[0], f[1], f[2]);
    m.triangles.emplace_back(f[0], f[2], f[3]);
  }
  return m;
}

TriangleMesh TessellateCylinder(double radius_m, double length_m, int segments) {
  if (segments < 3) throw std::invalid_argument("cylinder tessellation: expected at least 3 segments");
  TriangleMesh m;
  const double R = radius_m / std::cos(M_PI / segments);
  const double z = 0.5 * length_m;
  for (int k = 0; k < segments; ++k) {
    const double a = 2.0 * M_PI * k / segments;
    m.vertices.emplace_back(R * std::cos(a), R * std::sin(a), -z);
    m.vertices.emplace_back(R * std::cos(a), R * std::sin(a), z);
  }
  const int bottom = static_cast<int>(m.vertices.size());
  m.vertices.emplace_back(0.0, 0.0, -z);
  m.vertices.emplace_back(0.0, 0.0, z);
  for (int k = 0; k < segments; ++k) {
    const int b0 = 2 * k, t0 = 2 * k + 1, b1 = 2 * ((k + 1) % segments), t1 = b1 + 1;
    m.triangles.emplace_back(b0, b1, t1);
    m.triangles.emplace_back(b0, t1, t0);
    m.triangles.emplace_back(bottom, b1, b0);
    m.triangles.emplace_back(bottom + 1, t0, t1);
  }
  return m;
}

TriangleMesh TessellateSphere(double radius_m, int segments) {
  if (segments < 4 || segments % 2 != 0) {
    throw std::invalid_argument("sphere tessellation: expected an even number of segments >= 4");
  }
  const int bands = segments / 2;
  TriangleMesh m;
  m.vertices.emplace_back(0.0, 0.0, -1.0);
  for (int i = 1; i < bands; ++i) {
    const double polar = M_PI * i / bands;
    for (int k = 0; k < segments; ++k) {
      const double a = 2.0 * M_PI * k / segments;
      m.vertices.emplace_back(std::sin(polar) * std::cos(a), std::sin(polar) * std::sin(a), -std::cos(polar));
    }
  }
  m.vertices.emplace_back(0.0, 0.0, 1.0);
  const int top = static_cast<int>(m.vertices.size()) - 1;
  auto ring = [segments](int i, int k) { return 1 + (i - 1) * segments + (k % segments); };
  for (int k = 0; k < segments; ++k) {
    m.triangles.emplace_back(0, ring(1, k + 1), ring(1, k));
    m.triangles.emplace_back(top, ring(bands - 1, k), ring(bands - 1, k + 1));
    for (int i = 1; i + 1 < bands; ++i) {
      m.triangles.emplace_back(ring(i, k), ring(i, k + 1), ring(i + 1, k + 1));
      m.triangles.emplace_back(ring(i, k), ring(i + 1, k + 1), ring(i + 1, k));
    }
  }
  // Scale the unit polyhedron so that its nearest face plane is at radius_m.
  double nearest = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3i& t : m.triangles) {
    const Eigen::Vector3d& a = m.vertices[static_cast<std::size_t>(t[0])];
    const Eigen::Vector3d n = (m.vertices[static_cast<std::size_t>(t[1])] - a)
                                  .cross(m.vertices[static_cast<std::size_t>(t[2])] - a)
                                  .normalized();
    nearest = std::min(nearest, a.dot(n));
  }
  for (Eigen::Vector3d& v : m.vertices) v *= radius_m / nearest;
  return m;
}

}  // namespace srsplan
