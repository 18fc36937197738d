// Timing of the scene queries per configuration: the iiwa against 10 boxes, random configurations,
// median and p99 of each model, with the floors (FK, one FCL capsule-box call) and the plain use of
// FCL for comparison. A timing program, not a test: run it on an idle machine.
//
//   build/bench/srsplan_scene_benchmark [configurations (20000)] [mesh configurations (2000)]
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <fcl/fcl.h>

#include "scene/fcl_narrowphase_internal.h"

#include "ik/kinematics.h"
#include "scene/collision_world.h"
#include "scene/primitive_distance.h"

namespace {

using srsplan::ClearanceResult;
using srsplan::CollisionModel;
using srsplan::CollisionWorld;
using srsplan::Obstacle;

using Clock = std::chrono::steady_clock;

struct Stats {
  double median_us, p99_us, mean_us;
};

Stats Summarise(std::vector<double> t) {
  std::sort(t.begin(), t.end());
  double sum = 0;
  for (double x : t) sum += x;
  return {t[t.size() / 2], t[std::min(t.size() - 1, t.size() * 99 / 100)], sum / static_cast<double>(t.size())};
}

// Times f(i) for i in [0, n), one call per sample.
Stats Time(int n, const std::function<void(int)>& f) {
  for (int i = 0; i < std::min(n, 200); ++i) f(i);  // warm-up
  std::vector<double> t(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const auto a = Clock::now();
    f(i);
    t[static_cast<std::size_t>(i)] = std::chrono::duration<double, std::micro>(Clock::now() - a).count();
  }
  return Summarise(t);
}

void Print(const char* label, const Stats& s, const std::string& extra = "") {
  std::printf("%-62s median %8.2f us   p99 %8.2f us   mean %8.2f us%s\n", label, s.median_us, s.p99_us, s.mean_us,
              extra.c_str());
}

std::string LoadAverage() {
  std::ifstream in("/proc/loadavg");
  std::string one, five, fifteen;
  in >> one >> five >> fifteen;
  return one + " " + five + " " + fifteen;
}

using srsplan::internal::ToFcl;

constexpr const char* kUsage =
    "usage: srsplan_scene_benchmark [CONFIGURATIONS] [MESH_CONFIGURATIONS]\n"
    "  times the scene queries per configuration (the iiwa against 10 boxes), CONFIGURATIONS random\n"
    "  configurations (default 20000) and MESH_CONFIGURATIONS for the mesh model (default 2000)\n";

}  // namespace

// A count argument: a whole number in [1, 10,000,000]; anything else ends the program with the usage.
int Count(const char* text, const char* what) {
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text, &end, 10);
  if (*text == '\0' || *end != '\0' || errno != 0 || v < 1 || v > 10'000'000) {
    std::fprintf(stderr, "srsplan_scene_benchmark: %s: expected a whole number in [1, 10000000], got %s\n%s", what, text,
                 kUsage);
    std::exit(2);
  }
  return static_cast<int>(v);
}

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) {
      std::fputs(kUsage, stdout);
      return 0;
    }
  }
  if (argc > 3) {
    std::fprintf(stderr, "srsplan_scene_benchmark: at most two arguments\n%s", kUsage);
    return 2;
  }
  const int n = argc > 1 ? Count(argv[1], "configurations") : 20000;
  const int n_mesh = argc > 2 ? Count(argv[2], "mesh configurations") : 2000;
  const std::string load_before = LoadAverage();
  const srsplan::RobotModel model = srsplan::RobotModel::FromUrdfFile(SRSPLAN_SOURCE_DIR "/meshes/iiwa14/urdf/iiwa14.urdf");
  const srsplan::RobotGeometry geometry = srsplan::RobotGeometry::FromModel(model);

  // The scene: 10 boxes of 0.1-0.3 m edges at random orientations, centres 0.45-0.9 m from the base
  // axis at heights 0.1-1.2 m (seed 42).
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Obstacle> boxes;
  for (int i = 0; i < 10; ++i) {
    Obstacle o;
    o.name = "box" + std::to_string(i);
    o.shape = srsplan::ObstacleShape::kBox;
    o.size_m = Eigen::Vector3d(0.1 + 0.2 * u(rng), 0.1 + 0.2 * u(rng), 0.1 + 0.2 * u(rng));
    const double radius = 0.45 + 0.45 * u(rng), angle = 2 * M_PI * u(rng);
    o.X_BO.translation() = Eigen::Vector3d(radius * std::cos(angle), radius * std::sin(angle), 0.1 + 1.1 * u(rng));
    o.X_BO.linear() = Eigen::Quaterniond(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5).normalized().toRotationMatrix();
    boxes.push_back(o);
  }
  // Configurations uniform inside the joint limits (seed 7).
  std::mt19937_64 qrng(7);
  std::vector<Eigen::VectorXd> qs;
  for (int k = 0; k < std::max(n, n_mesh); ++k) {
    Eigen::VectorXd q(model.num_joints());
    for (int i = 0; i < model.num_joints(); ++i) {
      q[i] = std::uniform_real_distribution<double>(model.joint(i).lower_rad, model.joint(i).upper_rad)(qrng);
    }
    qs.push_back(q);
  }
  std::printf("scene benchmark: %s, %d links against 10 boxes (seed 42), %d random configurations (seed 7), %d for meshes\n",
              model.name().c_str(), geometry.num_links(), n, n_mesh);
  std::printf("load average before: %s\n", load_before.c_str());

  // Floors.
  std::vector<Eigen::Isometry3d> frames;
  Print("floor: FK of every joint frame (JointFrames)", Time(n, [&](int i) { srsplan::JointFrames(model, qs[static_cast<std::size_t>(i)], &frames); }));
  {
    const fcl::Capsuled cap(0.065, 0.17);
    const fcl::Boxd box(boxes[0].size_m);
    const fcl::Transform3d Xb = ToFcl(boxes[0].X_BO);
    std::vector<fcl::Transform3d> Xc;
    std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> seg;
    for (int i = 0; i < n; ++i) {
      Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
      X.translation() = boxes[0].X_BO.translation() + Eigen::Vector3d(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5) * 0.8;
      X.linear() = Eigen::Quaterniond(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5).normalized().toRotationMatrix();
      Xc.push_back(ToFcl(X));
      seg.emplace_back(X * Eigen::Vector3d(0, 0, -0.085), X * Eigen::Vector3d(0, 0, 0.085));
    }
    fcl::DistanceRequestd request(true, true);
    Print("floor: one FCL capsule-box distance (libccd, signed)", Time(n, [&](int i) {
            fcl::DistanceResultd result;
            fcl::distance(&cap, Xc[static_cast<std::size_t>(i)], &box, Xb, request, result);
          }));
    const Eigen::Vector3d half = 0.5 * boxes[0].size_m;
    Print("       one closed-form capsule-box distance (ours)", Time(n, [&](int i) {
            const auto& s = seg[static_cast<std::size_t>(i)];
            volatile double d = srsplan::CapsuleBoxDistance(s.first, s.second, 0.065, boxes[0].X_BO, half).distance_m;
            (void)d;
          }));
  }

  // srsplan, per model; obstacles only, then with self-collision.
  struct Run {
    const char* label;
    CollisionModel model;
    bool closed_form;
    bool self;
    int count;
  };
  const Run runs[] = {
      {"srsplan capsules: FCL tree + our callback + closed forms", CollisionModel::kCapsules, true, false, n},
      {"srsplan capsules, every pair through FCL GJK (no closed forms)", CollisionModel::kCapsules, false, false, n},
      {"srsplan convex hulls (FCL Convex, capsule bounds)", CollisionModel::kConvex, true, false, n},
      {"srsplan meshes (FCL BVH OBBRSS, capsule bounds)", CollisionModel::kMesh, true, false, n_mesh},
      {"srsplan capsules + self-collision", CollisionModel::kCapsules, true, true, n},
      {"srsplan convex hulls + self-collision", CollisionModel::kConvex, true, true, n},
  };
  for (const Run& run : runs) {
    srsplan::CollisionWorldOptions options;
    options.model = run.model;
    options.closed_form_capsules = run.closed_form;
    options.self_collision.enabled = run.self;
    const CollisionWorld world(model, geometry, boxes, options);
    auto ws = world.MakeWorkspace();
    ClearanceResult r;
    int collisions = 0;
    const Stats s = Time(run.count, [&](int i) { world.Evaluate(qs[static_cast<std::size_t>(i)], *ws, &r); });
    for (int i = 0; i < run.count; ++i) {
      world.Evaluate(qs[static_cast<std::size_t>(i)], *ws, &r);
      collisions += r.collision ? 1 : 0;
    }
    char extra[64];
    std::snprintf(extra, sizeof extra, "   in collision %5.1f%%", 100.0 * collisions / run.count);
    Print(run.label, s, extra);
  }

  // Plain FCL, as the issue measured it: 8 link capsules (ours) against the 10 boxes.
  {
    std::vector<std::shared_ptr<fcl::CollisionGeometryd>> geoms;
    std::vector<std::unique_ptr<fcl::CollisionObjectd>> obstacles;
    fcl::DynamicAABBTreeCollisionManagerd manager;
    for (const Obstacle& o : boxes) {
      geoms.push_back(std::make_shared<fcl::Boxd>(o.size_m));
      obstacles.push_back(std::make_unique<fcl::CollisionObjectd>(geoms.back(), ToFcl(o.X_BO)));
      manager.registerObject(obstacles.back().get());
    }
    manager.setup();
    std::vector<std::unique_ptr<fcl::CollisionObjectd>> links;
    std::vector<Eigen::Isometry3d> X_body_capsule;
    for (const auto& l : geometry.links()) {
      const Eigen::Vector3d axis = l.capsule.b_m - l.capsule.a_m;
      links.push_back(std::make_unique<fcl::CollisionObjectd>(std::make_shared<fcl::Capsuled>(l.capsule.radius_m, axis.norm())));
      Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
      X.translation() = 0.5 * (l.capsule.a_m + l.capsule.b_m);
      if (axis.norm() > 0) X.linear() = srsplan::RotationBetween(Eigen::Vector3d::UnitZ(), axis);
      X_body_capsule.push_back(X);
    }
    auto place = [&](const Eigen::VectorXd& q) {
      srsplan::JointFrames(model, q, &frames);
      for (std::size_t k = 0; k < links.size(); ++k) {
        const int body = geometry.link(static_cast<int>(k)).body;
        const Eigen::Isometry3d X_B = body == 0 ? Eigen::Isometry3d::Identity() : frames[static_cast<std::size_t>(body - 1)];
        links[k]->setTransform(ToFcl(X_B * X_body_capsule[k]));
        links[k]->computeAABB();
      }
    };
    Print("plain FCL: 8 capsules vs 10 boxes, DynamicAABBTree + default callback", Time(n, [&](int i) {
            place(qs[static_cast<std::size_t>(i)]);
            for (auto& l : links) {
              fcl::DefaultDistanceData<double> data;
              data.request.enable_signed_distance = true;
              data.request.enable_nearest_points = true;
              manager.distance(l.get(), &data, fcl::DefaultDistanceFunction);
            }
          }));
    Print("plain FCL: 80 direct fcl::distance calls (signed, libccd)", Time(n, [&](int i) {
            place(qs[static_cast<std::size_t>(i)]);
            fcl::DistanceRequestd request(true, true);
            for (auto& l : links) {
              for (auto& o : obstacles) {
                fcl::DistanceResultd result;
                fcl::distance(l.get(), o.get(), request, result);
              }
            }
          }));
    // Link meshes (BVH OBBRSS, 128-256 triangles) against one box mesh, as the issue measured.
    std::vector<std::unique_ptr<fcl::CollisionObjectd>> meshes;
    for (const auto& l : geometry.links()) {
      auto bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
      std::vector<fcl::Triangle> tris;
      for (const auto& t : l.mesh.triangles) tris.emplace_back(t[0], t[1], t[2]);
      bvh->beginModel();
      bvh->addSubModel(l.mesh.vertices, tris);
      bvh->endModel();
      meshes.push_back(std::make_unique<fcl::CollisionObjectd>(bvh));
    }
    auto box_mesh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
    {
      const Eigen::Vector3d h = 0.5 * boxes[0].size_m;
      std::vector<Eigen::Vector3d> v;
      for (int i = 0; i < 8; ++i) v.emplace_back((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z());
      const int f[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
      std::vector<fcl::Triangle> tris;
      for (const auto& q : f) {
        tris.emplace_back(q[0], q[1], q[2]);
        tris.emplace_back(q[0], q[2], q[3]);
      }
      box_mesh->beginModel();
      box_mesh->addSubModel(v, tris);
      box_mesh->endModel();
    }
    const fcl::CollisionObjectd box_object(box_mesh, ToFcl(boxes[0].X_BO));
    Print("plain FCL: 8 link meshes vs one box mesh (unsigned)", Time(n_mesh, [&](int i) {
            srsplan::JointFrames(model, qs[static_cast<std::size_t>(i)], &frames);
            fcl::DistanceRequestd request(true, false);
            for (std::size_t k = 0; k < meshes.size(); ++k) {
              const int body = geometry.link(static_cast<int>(k)).body;
              meshes[k]->setTransform(ToFcl(body == 0 ? Eigen::Isometry3d::Identity() : frames[static_cast<std::size_t>(body - 1)]));
              fcl::DistanceResultd result;
              fcl::distance(meshes[k].get(), &box_object, request, result);
            }
          }));
  }
  std::printf("load average after: %s\n", LoadAverage().c_str());
  return 0;
}
