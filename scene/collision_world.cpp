// The FCL adapter of the collision world: FCL types stay in this file and fcl_narrowphase.cpp.
#include "scene/collision_world.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <unordered_map>

#include <fcl/fcl.h>

#include "ik/kinematics.h"
#include "scene/fcl_narrowphase_internal.h"
#include "scene/primitive_distance.h"

namespace srsplan {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

using internal::ToFcl;

// A collision object whose box we may set ourselves (a capsule's is the box of its segment grown by
// its radius, tighter than FCL's box of the rotated local box).
class LinkObject : public fcl::CollisionObjectd {
 public:
  using fcl::CollisionObjectd::CollisionObjectd;
  void SetAabb(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) { aabb = fcl::AABBd(lo, hi); }
};

std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> MakeBvh(const std::vector<Eigen::Vector3d>& vertices,
                                                     const std::vector<Eigen::Vector3i>& triangles) {
  auto bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<fcl::Triangle> tris;
  tris.reserve(triangles.size());
  for (const Eigen::Vector3i& t : triangles) {
    tris.emplace_back(static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]), static_cast<std::size_t>(t[2]));
  }
  bvh->beginModel(static_cast<int>(triangles.size()), static_cast<int>(vertices.size()));
  bvh->addSubModel(vertices, tris);
  bvh->endModel();
  bvh->computeLocalAABB();
  return bvh;
}

std::shared_ptr<fcl::Convexd> MakeConvex(const ConvexHull& hull) {
  auto vertices = std::make_shared<std::vector<Eigen::Vector3d>>(hull.vertices);
  auto faces = std::make_shared<std::vector<int>>();
  faces->reserve(4 * hull.triangles.size());
  for (const Eigen::Vector3i& t : hull.triangles) faces->insert(faces->end(), {3, t[0], t[1], t[2]});
  auto convex = std::make_shared<fcl::Convexd>(vertices, static_cast<int>(hull.triangles.size()), faces);
  convex->computeLocalAABB();
  return convex;
}

}  // namespace

std::string to_string(CollisionModel model) {
  switch (model) {
    case CollisionModel::kMesh: return "mesh";
    case CollisionModel::kConvex: return "convex";
    case CollisionModel::kCapsules: return "capsules";
  }
  return "unknown";
}

std::optional<CollisionModel> ParseCollisionModel(const std::string& name) {
  for (CollisionModel m : {CollisionModel::kMesh, CollisionModel::kConvex, CollisionModel::kCapsules}) {
    if (to_string(m) == name) return m;
  }
  return std::nullopt;
}

std::string to_string(ClearanceStatus status) {
  switch (status) {
    case ClearanceStatus::kOk: return "ok";
    case ClearanceStatus::kInvalidInput: return "invalid_input";
  }
  return "unknown";
}

// ---------------------------------------------------------------------------------------------------

struct CollisionWorld::Impl {
  struct ObstacleFcl {
    std::shared_ptr<fcl::CollisionGeometryd> geometry;  // null for planes
    std::unique_ptr<fcl::CollisionObjectd> object;
    Eigen::Vector3d half{Eigen::Vector3d::Zero()};  // boxes
    Eigen::Vector3d c0{Eigen::Vector3d::Zero()}, c1{Eigen::Vector3d::Zero()};  // capsules: segment (base frame)
  };
  struct LinkFcl {
    std::shared_ptr<fcl::Capsuled> capsule;
    Eigen::Isometry3d X_BodyCapsule{Eigen::Isometry3d::Identity()};
    std::shared_ptr<fcl::Convexd> convex;
    std::vector<Eigen::Vector4d> hull_planes;
    std::vector<Eigen::Vector3d> hull_edges;
    std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> mesh;
  };

  RobotModel model;
  RobotGeometry geometry;
  std::vector<Obstacle> obstacles;
  CollisionWorldOptions options;
  std::vector<ObstacleFcl> obstacle_fcl;
  std::vector<int> planes;
  fcl::DynamicAABBTreeCollisionManagerd tree;
  std::size_t tree_size{0};
  std::vector<LinkFcl> links;
  std::vector<char> ignored;  // [link * obstacles + obstacle]
  SelfCollisionMatrix self;
  std::vector<std::pair<int, int>> self_pairs;

  Impl(const RobotModel& m, const RobotGeometry& g, std::vector<Obstacle> o, const CollisionWorldOptions& opt)
      : model(m), geometry(g), obstacles(std::move(o)), options(opt) {}

  bool Ignored(int link, int obstacle) const {
    return ignored[static_cast<std::size_t>(link) * obstacles.size() + static_cast<std::size_t>(obstacle)] != 0;
  }
};

struct CollisionWorld::Workspace::State {
  explicit State(const CollisionWorld::Impl& w)
      : narrowphase(w.options.gjk_max_iterations, w.options.gjk_tolerance_m) {
    const std::size_t n = w.links.size();
    X_B_body.assign(static_cast<std::size_t>(w.model.num_joints()) + 1, Eigen::Isometry3d::Identity());
    joint_frames.reserve(X_B_body.size());
    a_B.resize(n);
    b_B.resize(n);
    for (const auto& l : w.links) {
      capsule.push_back(std::make_unique<LinkObject>(l.capsule));
      convex.push_back(std::make_unique<LinkObject>(l.convex));
      mesh.push_back(std::make_unique<LinkObject>(l.mesh));
    }
    order.reserve(w.self_pairs.size());
  }

  LinkObject& Object(CollisionModel model, int link) {
    auto& v = model == CollisionModel::kCapsules ? capsule : (model == CollisionModel::kConvex ? convex : mesh);
    return *v[static_cast<std::size_t>(link)];
  }

  internal::FclNarrowphase narrowphase;
  std::vector<Eigen::Isometry3d> joint_frames;
  std::vector<Eigen::Isometry3d> X_B_body;
  std::vector<Eigen::Vector3d> a_B, b_B;  // capsule segments in the base frame
  std::vector<std::unique_ptr<LinkObject>> capsule, convex, mesh;
  std::vector<std::pair<double, int>> order;  // self pairs by their capsule bound
};

namespace {

using Impl = CollisionWorld::Impl;
using State = CollisionWorld::Workspace::State;

internal::FclSolid LinkSolid(const Impl& w, State& ws, CollisionModel model, int link) {
  const auto& l = w.links[static_cast<std::size_t>(link)];
  const LinkObject& o = ws.Object(model, link);
  internal::FclSolid s;
  s.geometry = o.collisionGeometry().get();
  s.X = o.getTransform();
  if (model == CollisionModel::kConvex) {
    s.planes = &l.hull_planes;
    s.edges = &l.hull_edges;
  }
  if (model == CollisionModel::kMesh) {
    s.hull = l.convex.get();
    s.hull_planes = &l.hull_planes;
    s.hull_edges = &l.hull_edges;
  }
  return s;
}

internal::FclSolid ObstacleSolid(const Impl& w, int obstacle) {
  const auto& o = w.obstacle_fcl[static_cast<std::size_t>(obstacle)];
  internal::FclSolid s;
  s.geometry = o.geometry.get();
  s.X = o.object->getTransform();
  return s;
}

// Capsule of `link` against `obstacle` in closed form, when there is one.
bool CapsuleClosedForm(const Impl& w, const State& ws, int link, int obstacle, PairDistance* d) {
  const auto k = static_cast<std::size_t>(link);
  const double r = w.geometry.link(link).capsule.radius_m;
  const Obstacle& o = w.obstacles[static_cast<std::size_t>(obstacle)];
  const auto& f = w.obstacle_fcl[static_cast<std::size_t>(obstacle)];
  switch (o.shape) {
    case ObstacleShape::kBox: *d = CapsuleBoxDistance(ws.a_B[k], ws.b_B[k], r, o.X_BO, f.half); return true;
    case ObstacleShape::kSphere: *d = CapsuleSphereDistance(ws.a_B[k], ws.b_B[k], r, o.X_BO.translation(), o.radius_m); return true;
    case ObstacleShape::kCapsule: *d = CapsuleCapsuleDistance(ws.a_B[k], ws.b_B[k], r, f.c0, f.c1, o.radius_m); return true;
    case ObstacleShape::kPlane: *d = CapsuleHalfspaceDistance(ws.a_B[k], ws.b_B[k], r, o.X_BO); return true;
    default: return false;
  }
}

// Signed distance of `link` (in `model`) to `obstacle`. `bound`: a pair known to be at least this far
// may be skipped (returns false then).
bool LinkObstacleDistance(const Impl& w, State& ws, CollisionModel model, int link, int obstacle, double bound,
                          PairDistance* d, int* fallbacks) {
  const Obstacle& o = w.obstacles[static_cast<std::size_t>(obstacle)];
  if (model == CollisionModel::kCapsules) {
    if (w.options.closed_form_capsules && CapsuleClosedForm(w, ws, link, obstacle, d)) return true;
    if (o.shape == ObstacleShape::kPlane) return CapsuleClosedForm(w, ws, link, obstacle, d);
  } else {
    // The capsule contains the link's mesh: its distance is a lower bound of the mesh's and the hull's.
    PairDistance lower;
    if (CapsuleClosedForm(w, ws, link, obstacle, &lower) && lower.distance_m >= bound) return false;
    if (o.shape == ObstacleShape::kPlane) {
      *d = VerticesHalfspaceDistance(w.geometry.link(link).hull.vertices,
                                     ws.X_B_body[static_cast<std::size_t>(w.geometry.link(link).body)], o.X_BO);
      return true;
    }
  }
  *d = internal::GuardedDistance(LinkSolid(w, ws, model, link), ObstacleSolid(w, obstacle), ws.narrowphase, fallbacks);
  return true;
}

struct LinkSearch {
  const Impl* world;
  State* ws;
  CollisionModel model;
  int link;
  LinkClearance* out;
  int* fallbacks;
};

bool SearchCallback(fcl::CollisionObjectd* tree_object, fcl::CollisionObjectd* /*query*/, void* data, double& dist) {
  auto& s = *static_cast<LinkSearch*>(data);
  const int obstacle = static_cast<int>(reinterpret_cast<std::intptr_t>(tree_object->getUserData()));
  if (!s.world->Ignored(s.link, obstacle)) {
    PairDistance d;
    if (LinkObstacleDistance(*s.world, *s.ws, s.model, s.link, obstacle, s.out->distance_m, &d, s.fallbacks) &&
        d.distance_m < s.out->distance_m) {
      s.out->distance_m = d.distance_m;
      s.out->obstacle = obstacle;
      s.out->p_link_B = d.p_a;
      s.out->p_obstacle_B = d.p_b;
    }
  }
  // The tree visits boxes nearer than `dist`. Once the link penetrates, keep visiting every box it
  // overlaps (distance 0): one of them may hold a deeper penetration.
  dist = s.out->distance_m > 0.0 ? s.out->distance_m : std::numeric_limits<double>::min();
  return false;
}

// Poses of every body and of the link objects of `model` at q.
void Place(const Impl& w, State& ws, const Eigen::Ref<const Eigen::VectorXd>& q, CollisionModel model) {
  JointFrames(w.model, q, &ws.joint_frames);
  for (int i = 1; i <= w.model.num_joints(); ++i) {
    ws.X_B_body[static_cast<std::size_t>(i)] = ws.joint_frames[static_cast<std::size_t>(i - 1)];
  }
  for (int k = 0; k < w.geometry.num_links(); ++k) {
    const auto kk = static_cast<std::size_t>(k);
    const LinkGeometry& g = w.geometry.link(k);
    const Eigen::Isometry3d& X = ws.X_B_body[static_cast<std::size_t>(g.body)];
    ws.a_B[kk] = X * g.capsule.a_m;
    ws.b_B[kk] = X * g.capsule.b_m;
    LinkObject& o = ws.Object(model, k);
    if (model == CollisionModel::kCapsules) {
      o.setTransform(ToFcl(X * w.links[kk].X_BodyCapsule));
      const Eigen::Vector3d r = Eigen::Vector3d::Constant(g.capsule.radius_m);
      o.SetAabb(ws.a_B[kk].cwiseMin(ws.b_B[kk]) - r, ws.a_B[kk].cwiseMax(ws.b_B[kk]) + r);
    } else {
      o.setTransform(ToFcl(X));
      o.computeAABB();
    }
  }
}

PairDistance LinkLinkDistance(const Impl& w, State& ws, CollisionModel model, int a, int b, int* fallbacks) {
  if (model == CollisionModel::kCapsules) {
    const auto ka = static_cast<std::size_t>(a), kb = static_cast<std::size_t>(b);
    return CapsuleCapsuleDistance(ws.a_B[ka], ws.b_B[ka], w.geometry.link(a).capsule.radius_m, ws.a_B[kb], ws.b_B[kb],
                                  w.geometry.link(b).capsule.radius_m);
  }
  return internal::GuardedDistance(LinkSolid(w, ws, model, a), LinkSolid(w, ws, model, b), ws.narrowphase, fallbacks);
}

// The nearest checked self pair; pairs are visited by increasing capsule distance (a lower bound of the
// hull's and the mesh's) and the visit stops once that bound exceeds the best pair.
void SelfQuery(const Impl& w, State& ws, CollisionModel model, const std::vector<std::pair<int, int>>& pairs,
               SelfClearance* out, int* fallbacks) {
  *out = SelfClearance{};
  ws.order.clear();
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    const int a = pairs[p].first, b = pairs[p].second;
    const PairDistance c = LinkLinkDistance(w, ws, CollisionModel::kCapsules, a, b, fallbacks);
    if (model == CollisionModel::kCapsules) {
      if (c.distance_m < out->distance_m) *out = SelfClearance{a, b, c.distance_m, c.p_a, c.p_b};
    } else {
      ws.order.emplace_back(c.distance_m, static_cast<int>(p));
    }
  }
  if (model == CollisionModel::kCapsules) return;
  std::sort(ws.order.begin(), ws.order.end());
  for (const auto& [bound, p] : ws.order) {
    if (bound >= out->distance_m) break;
    const int a = pairs[static_cast<std::size_t>(p)].first, b = pairs[static_cast<std::size_t>(p)].second;
    const PairDistance d = LinkLinkDistance(w, ws, model, a, b, fallbacks);
    if (d.distance_m < out->distance_m) *out = SelfClearance{a, b, d.distance_m, d.p_a, d.p_b};
  }
}

Eigen::VectorXd SampleJoints(const RobotModel& model, std::mt19937_64& rng) {
  Eigen::VectorXd q(model.num_joints());
  for (int i = 0; i < model.num_joints(); ++i) {
    const Joint& j = model.joint(i);
    const double lo = std::isfinite(j.lower_rad) ? j.lower_rad : -M_PI;
    const double hi = std::isfinite(j.upper_rad) ? j.upper_rad : M_PI;
    q[i] = std::uniform_real_distribution<double>(lo, hi)(rng);
  }
  return q;
}

std::string KnownNames(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

}  // namespace

// ---------------------------------------------------------------------------------------------------

CollisionWorld::CollisionWorld(const RobotModel& model, const RobotGeometry& geometry, std::vector<Obstacle> obstacles,
                               const CollisionWorldOptions& options)
    : impl_(std::make_unique<Impl>(model, geometry, std::move(obstacles), options)) {
  Impl& w = *impl_;
  if (geometry.num_bodies() != model.num_joints() + 1) {
    throw ModelError("collision world: the geometry has " + std::to_string(geometry.num_bodies()) +
                     " bodies, the model " + std::to_string(model.num_joints() + 1));
  }
  std::vector<std::string> obstacle_names, link_names;
  for (std::size_t i = 0; i < w.obstacles.size(); ++i) {
    const Obstacle& o = w.obstacles[i];
    if (auto message = ValidateObstacle(o)) {
      throw ModelError("obstacle '" + o.name + "' (" + std::to_string(i) + "): " + *message);
    }
    if (std::find(obstacle_names.begin(), obstacle_names.end(), o.name) != obstacle_names.end()) {
      throw ModelError("obstacle '" + o.name + "': the name is used twice");
    }
    obstacle_names.push_back(o.name);
  }
  for (const LinkGeometry& l : geometry.links()) link_names.push_back(l.name);

  // Obstacles: FCL geometry in the base frame; planes stay beside the tree (unbounded boxes).
  std::vector<fcl::CollisionObjectd*> in_tree;
  for (std::size_t i = 0; i < w.obstacles.size(); ++i) {
    const Obstacle& o = w.obstacles[i];
    Impl::ObstacleFcl f;
    switch (o.shape) {
      case ObstacleShape::kBox:
        f.geometry = std::make_shared<fcl::Boxd>(o.size_m);
        f.half = 0.5 * o.size_m;
        break;
      case ObstacleShape::kSphere: f.geometry = std::make_shared<fcl::Sphered>(o.radius_m); break;
      case ObstacleShape::kCylinder: f.geometry = std::make_shared<fcl::Cylinderd>(o.radius_m, o.length_m); break;
      case ObstacleShape::kCapsule:
        f.geometry = std::make_shared<fcl::Capsuled>(o.radius_m, o.length_m);
        f.c0 = o.X_BO * Eigen::Vector3d(0, 0, -0.5 * o.length_m);
        f.c1 = o.X_BO * Eigen::Vector3d(0, 0, 0.5 * o.length_m);
        break;
      case ObstacleShape::kPlane: w.planes.push_back(static_cast<int>(i)); break;
      case ObstacleShape::kMesh: f.geometry = MakeBvh(o.mesh.vertices, o.mesh.triangles); break;
    }
    if (f.geometry) {
      f.geometry->computeLocalAABB();
      f.object = std::make_unique<fcl::CollisionObjectd>(f.geometry, ToFcl(o.X_BO));
      f.object->setUserData(reinterpret_cast<void*>(static_cast<std::intptr_t>(i)));
      f.object->computeAABB();
      in_tree.push_back(f.object.get());
    }
    w.obstacle_fcl.push_back(std::move(f));
  }
  if (!in_tree.empty()) {
    w.tree.registerObjects(in_tree);
    w.tree.setup();
  }
  w.tree_size = in_tree.size();

  // Links: the capsule centred on its segment along its z axis, the hull, the BVH mesh.
  for (const LinkGeometry& l : geometry.links()) {
    Impl::LinkFcl f;
    const Eigen::Vector3d axis = l.capsule.b_m - l.capsule.a_m;
    f.capsule = std::make_shared<fcl::Capsuled>(l.capsule.radius_m, axis.norm());
    f.X_BodyCapsule.translation() = 0.5 * (l.capsule.a_m + l.capsule.b_m);
    if (axis.norm() > 0.0) {
      f.X_BodyCapsule.linear() = RotationBetween(Eigen::Vector3d::UnitZ(), axis);
    }
    f.capsule->computeLocalAABB();
    f.convex = MakeConvex(l.hull);
    f.hull_planes = internal::FacePlanes(l.hull.vertices, l.hull.triangles);
    f.hull_edges = internal::EdgeDirections(l.hull.vertices, l.hull.triangles);
    f.mesh = MakeBvh(l.mesh.vertices, l.mesh.triangles);
    w.links.push_back(std::move(f));
  }

  w.ignored.assign(w.links.size() * w.obstacles.size(), 0);
  for (const LinkObstaclePair& p : options.ignored_pairs) {
    const int link = geometry.LinkIndex(p.link);
    const int obstacle = ObstacleIndex(p.obstacle);
    if (link < 0) {
      throw ModelError("ignored pair: unknown link '" + p.link + "' (links: " + KnownNames(link_names) + ")");
    }
    if (obstacle < 0) {
      throw ModelError("ignored pair: unknown obstacle '" + p.obstacle + "' (obstacles: " + KnownNames(obstacle_names) + ")");
    }
    w.ignored[static_cast<std::size_t>(link) * w.obstacles.size() + static_cast<std::size_t>(obstacle)] = 1;
  }

  // Self-collision pairs: adjacent links skipped, then N random configurations decide which pairs
  // never or always collide (in the world's model), then the user's lists.
  const int n = geometry.num_links();
  w.self = SelfCollisionMatrix(n);
  const SelfCollisionOptions& sc = options.self_collision;
  auto find_link = [&](const std::string& name, const char* list) {
    const int i = geometry.LinkIndex(name);
    if (i < 0) {
      throw ModelError(std::string("self_collision.") + list + ": unknown link '" + name + "' (links: " +
                       KnownNames(link_names) + ")");
    }
    return i;
  };
  std::vector<std::pair<int, int>> skip, check;
  for (const auto& [a, b] : sc.skip) skip.emplace_back(find_link(a, "skip"), find_link(b, "skip"));
  for (const auto& [a, b] : sc.check) check.emplace_back(find_link(a, "check"), find_link(b, "check"));
  if (sc.enabled && sc.samples > 0) {
    const std::vector<std::pair<int, int>> candidates = w.self.CheckedPairs();
    std::vector<int> counts(candidates.size(), 0);
    auto ws = std::make_unique<State>(w);
    std::mt19937_64 rng(sc.seed);
    int ignored_fallbacks = 0;
    for (int s = 0; s < sc.samples; ++s) {
      Place(w, *ws, SampleJoints(model, rng), options.model);
      for (std::size_t p = 0; p < candidates.size(); ++p) {
        const auto [a, b] = candidates[p];
        // The capsules contain the meshes: capsules apart means no collision in any model.
        const PairDistance c = LinkLinkDistance(w, *ws, CollisionModel::kCapsules, a, b, &ignored_fallbacks);
        if (c.distance_m > options.clearance_margin_m) continue;
        const PairDistance d = options.model == CollisionModel::kCapsules
                                   ? c
                                   : LinkLinkDistance(w, *ws, options.model, a, b, &ignored_fallbacks);
        if (d.distance_m <= options.clearance_margin_m) ++counts[p];
      }
    }
    for (std::size_t p = 0; p < candidates.size(); ++p) {
      const auto [a, b] = candidates[p];
      w.self.set_sampling(sc.samples, a, b, counts[p]);
      if (counts[p] == 0) w.self.set(a, b, PairCheck::kNeverColliding);
      if (counts[p] == sc.samples) w.self.set(a, b, PairCheck::kAlwaysColliding);
    }
  }
  for (const auto& [a, b] : skip) w.self.set(a, b, PairCheck::kSkippedByUser);
  for (const auto& [a, b] : check) w.self.set(a, b, PairCheck::kCheckedByUser);
  if (sc.enabled) w.self_pairs = w.self.CheckedPairs();
}

CollisionWorld::Workspace::Workspace(std::unique_ptr<State> state) : state_(std::move(state)) {}
CollisionWorld::Workspace::~Workspace() = default;

CollisionWorld::~CollisionWorld() = default;
CollisionWorld::CollisionWorld(CollisionWorld&&) noexcept = default;
CollisionWorld& CollisionWorld::operator=(CollisionWorld&&) noexcept = default;

std::unique_ptr<CollisionWorld::Workspace> CollisionWorld::MakeWorkspace() const {
  return std::make_unique<Workspace>(std::make_unique<Workspace::State>(*impl_));
}

void CollisionWorld::Evaluate(const Eigen::Ref<const Eigen::VectorXd>& q, Workspace& ws, ClearanceResult* result) const {
  Evaluate(q, impl_->options.model, ws, result);
}

void CollisionWorld::Evaluate(const Eigen::Ref<const Eigen::VectorXd>& q, CollisionModel model, Workspace& workspace,
                              ClearanceResult* r) const {
  const Impl& w = *impl_;
  State& ws = workspace.state();
  const int n = w.geometry.num_links();
  r->model = model;
  r->links.resize(static_cast<std::size_t>(n));
  for (LinkClearance& l : r->links) l = LinkClearance{};
  r->min_clearance_m = r->elbow_clearance_m = kInf;
  r->closest_link = r->closest_obstacle = r->elbow_link = -1;
  r->obstacle_collision = r->self_collision = r->collision = false;
  r->penetration_depth_m = 0.0;
  r->self_checked = false;
  r->self = SelfClearance{};
  r->fcl_fallbacks = 0;
  if (q.size() != w.model.num_joints() || !q.allFinite()) {
    r->status = ClearanceStatus::kInvalidInput;
    return;
  }
  r->status = ClearanceStatus::kOk;
  Place(w, ws, q, model);
  const double margin = w.options.clearance_margin_m;
  for (int k = 0; k < n; ++k) {
    LinkClearance& out = r->links[static_cast<std::size_t>(k)];
    LinkSearch search{&w, &ws, model, k, &out, &r->fcl_fallbacks};
    if (w.tree_size > 0) w.tree.distance(&ws.Object(model, k), &search, SearchCallback);
    for (int p : w.planes) {
      if (w.Ignored(k, p)) continue;
      PairDistance d;
      if (LinkObstacleDistance(w, ws, model, k, p, out.distance_m, &d, &r->fcl_fallbacks) && d.distance_m < out.distance_m) {
        out = LinkClearance{d.distance_m, p, d.p_a, d.p_b};
      }
    }
    if (out.distance_m < r->min_clearance_m) {
      r->min_clearance_m = out.distance_m;
      r->closest_link = k;
      r->closest_obstacle = out.obstacle;
    }
  }
  for (int k : w.geometry.elbow_links()) {
    if (r->links[static_cast<std::size_t>(k)].distance_m < r->elbow_clearance_m) {
      r->elbow_clearance_m = r->links[static_cast<std::size_t>(k)].distance_m;
      r->elbow_link = k;
    }
  }
  r->obstacle_collision = r->min_clearance_m <= margin;
  r->penetration_depth_m = std::max(0.0, -r->min_clearance_m);
  if (w.options.self_collision.enabled) {
    r->self_checked = true;
    SelfQuery(w, ws, model, w.self_pairs, &r->self, &r->fcl_fallbacks);
    r->self_collision = r->self.distance_m <= margin;
  }
  r->collision = r->obstacle_collision || r->self_collision;
}

const RobotModel& CollisionWorld::model() const { return impl_->model; }
const RobotGeometry& CollisionWorld::geometry() const { return impl_->geometry; }
const std::vector<Obstacle>& CollisionWorld::obstacles() const { return impl_->obstacles; }
const CollisionWorldOptions& CollisionWorld::options() const { return impl_->options; }
const SelfCollisionMatrix& CollisionWorld::self_collision() const { return impl_->self; }

int CollisionWorld::ObstacleIndex(const std::string& name) const {
  for (std::size_t i = 0; i < impl_->obstacles.size(); ++i) {
    if (impl_->obstacles[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace srsplan
