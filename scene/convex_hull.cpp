// Qhull adapter for convex hulls: Qhull types stay in this file.
#include "scene/convex_hull.h"

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include <Eigen/Geometry>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

namespace srsplan {
namespace {

// Qhull's state and its error stream, freed on every path out.
class QhullRun {
 public:
  QhullRun() : errors_(open_memstream(&text_, &size_)) { qh_zero(&qh_, errors_); }
  ~QhullRun() {
    qh_freeqhull(&qh_, !qh_ALL);
    int curlong = 0, totlong = 0;
    qh_memfreeshort(&qh_, &curlong, &totlong);
    if (errors_) std::fclose(errors_);
    std::free(text_);
  }
  QhullRun(const QhullRun&) = delete;
  QhullRun& operator=(const QhullRun&) = delete;

  qhT* qh() { return &qh_; }
  FILE* errors() { return errors_; }
  std::string ErrorText() {
    if (errors_) std::fflush(errors_);
    return text_ ? std::string(text_, size_) : std::string();
  }

 private:
  qhT qh_;
  char* text_{nullptr};
  std::size_t size_{0};
  FILE* errors_;
};

}  // namespace

ConvexHull ComputeConvexHull(const std::vector<Eigen::Vector3d>& points) {
  if (points.size() < 4) {
    throw std::invalid_argument("convex hull: expected at least 4 points, got " + std::to_string(points.size()));
  }
  std::vector<coordT> coords;
  coords.reserve(3 * points.size());
  for (const Eigen::Vector3d& p : points) {
    if (!p.allFinite()) throw std::invalid_argument("convex hull: a point is not finite");
    coords.insert(coords.end(), {p.x(), p.y(), p.z()});
  }
  QhullRun run;
  // Qt: triangulated output (Qhull merges coplanar facets within its precision first).
  char command[] = "qhull Qt";
  const int code = qh_new_qhull(run.qh(), 3, static_cast<int>(points.size()), coords.data(), False, command,
                                nullptr, run.errors());
  if (code != 0) {
    const std::string text = run.ErrorText();
    if (text.find("QH6154") != std::string::npos || text.find("flat") != std::string::npos) {
      throw std::invalid_argument("convex hull: the " + std::to_string(points.size()) +
                                  " points lie in one plane (the hull has no volume)");
    }
    throw std::invalid_argument("convex hull: Qhull failed: " + text.substr(0, text.find('\n')));
  }
  qhT* qh = run.qh();
  ConvexHull hull;
  std::unordered_map<int, int> index;  // input point -> hull vertex
  auto vertex_index = [&](vertexT* v) {
    const int id = qh_pointid(qh, v->point);
    const auto [it, added] = index.emplace(id, static_cast<int>(hull.vertices.size()));
    if (added) hull.vertices.push_back(points[static_cast<std::size_t>(id)]);
    return it->second;
  };
  facetT* facet = nullptr;
  FORALLfacets {
    if (facet->upperdelaunay || qh_setsize(qh, facet->vertices) != 3) continue;
    int ids[3];
    int k = 0;
    vertexT* vertex = nullptr;
    vertexT** vertexp = nullptr;
    FOREACHvertex_(facet->vertices) ids[k++] = vertex_index(vertex);
    const Eigen::Vector3d& a = hull.vertices[static_cast<std::size_t>(ids[0])];
    const Eigen::Vector3d n = (hull.vertices[static_cast<std::size_t>(ids[1])] - a)
                                  .cross(hull.vertices[static_cast<std::size_t>(ids[2])] - a);
    const Eigen::Vector3d outward(facet->normal[0], facet->normal[1], facet->normal[2]);
    if (n.dot(outward) >= 0.0) {
      hull.triangles.emplace_back(ids[0], ids[1], ids[2]);
    } else {
      hull.triangles.emplace_back(ids[0], ids[2], ids[1]);
    }
  }
  return hull;
}

}  // namespace srsplan
