// The `scene` section: obstacles, self-collision and how paths are checked against them.
#include "planner/scenario/field_table_internal.h"

#include <set>
#include "scene/motion_check.h"
#include "scene/obstacle.h"

namespace srsplan::scenario::internal {

// An obstacle being read.
struct ObstacleBuild {
  Obstacle obstacle;
  int shapes{0};  // shape keys given (exactly one is allowed)
  std::string shape_field;
};

namespace {

template <ObstacleShape kShape>
void SetShape(Ctx& c, const std::string& f, ObstacleBuild* b) {
  if (++b->shapes > 1) {
    c.doc.Fail(f, "expected one shape per obstacle, but " + b->shape_field + " was given too");
  }
  b->shape_field = f;
  b->obstacle.shape = kShape;
}

const Section<ObstacleBuild>& RadiusLengthSection(bool with_length) {
  static const Section<ObstacleBuild> radius{{
      {"radius_m", "required", "> 0",
       [](Ctx& c, const YAML::Node& n, const std::string& f, ObstacleBuild* b) {
         b->obstacle.radius_m = internal::NumberIn(c.doc, n, f, planner::kSizeRange);
       },
       "a positive number"},
  }};
  static const Section<ObstacleBuild> radius_length{{
      radius.fields[0],
      {"length_m", "required", "> 0, along the obstacle's z axis (a capsule's segment; its caps add the radius)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, ObstacleBuild* b) {
         b->obstacle.length_m = internal::NumberIn(c.doc, n, f, planner::kSizeRange);
       },
       "a positive number"},
  }};
  return with_length ? radius_length : radius;
}

std::vector<std::string> ShapeKeys() { return {"box", "sphere", "cylinder", "capsule", "plane", "mesh"}; }

Obstacle ReadObstacle(Ctx& ctx, const YAML::Node& node, const std::string& field) {
  ObstacleBuild b;
  ObstacleSection().Read(ctx, node, field, &b);
  if (b.shapes == 0) ctx.doc.Fail(field, "expected a shape: one of " + Joined(ShapeKeys()));
  b.obstacle.X_BO.linear() = internal::Orientation(ctx.doc, node, field).toRotationMatrix();
  if (const auto problem = ValidateObstacle(b.obstacle)) ctx.doc.Fail(b.shape_field, *problem);
  return b.obstacle;
}

std::pair<std::string, std::string> NamePair(Ctx& c, const YAML::Node& n, const std::string& f) {
  const auto names = n.IsSequence() && n.size() == 2 ? std::vector<std::string>{internal::Text(c.doc, n[0], Index(f, 0)),
                                                                                 internal::Text(c.doc, n[1], Index(f, 1))}
                                                     : std::vector<std::string>{};
  if (names.empty()) c.doc.Fail(f, "expected a pair of link names [a, b], got " + internal::Describe(n));
  return {names[0], names[1]};
}

std::vector<std::pair<std::string, std::string>> NamePairs(Ctx& c, const YAML::Node& n, const std::string& f) {
  if (!n.IsSequence()) c.doc.Fail(f, "expected a list of link-name pairs [[a, b], ...], got " + internal::Describe(n));
  std::vector<std::pair<std::string, std::string>> out;
  for (std::size_t i = 0; i < n.size(); ++i) out.push_back(NamePair(c, n[i], Index(f, i)));
  return out;
}

}  // namespace

const Section<ObstacleBuild>& ObstacleSection() {
  static const Section<ObstacleBuild> s{{
      {"name", "required", "names the obstacle in results and messages (unique)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, ObstacleBuild* b) { b->obstacle.name = internal::Name(c.doc, n, f); },
       "a name"},
      Ranged(planner::kPositionRange,
             Field<ObstacleBuild>{"position_m", "[0, 0, 0]", "the obstacle frame's origin in the base frame (each coordinate)",
                                  [](Ctx& c, const YAML::Node& n, const std::string& f, ObstacleBuild* b) {
                                    b->obstacle.X_BO.translation() = internal::Vector3In(c.doc, n, f, planner::kPositionRange);
                                  }}),
      {"rpy_rad", "[0, 0, 0]", "its orientation, URDF's R = Rz(yaw) Ry(pitch) Rx(roll) (or `quaternion_wxyz`)", nullptr},
      {"quaternion_wxyz", "[1, 0, 0, 0]", "its orientation as a quaternion (or `rpy_rad`)", nullptr},
      Ranged(planner::kSizeRange,
             Field<ObstacleBuild>{"box", "", "`{size_m: [x, y, z]}`: full edge lengths (each in the range), centred on the frame",
                                  [](Ctx& c, const YAML::Node& n, const std::string& f, ObstacleBuild* b) {
                                    SetShape<ObstacleShape::kBox>(c, f, b);
                                    internal::CheckMap(c.doc, n, f, {"size_m"});
                                    if (!Has(n, "size_m")) c.doc.Fail(Join(f, "size_m"), "missing (expected [x, y, z])");
                                    b->obstacle.size_m =
                                        internal::Vector3In(c.doc, Child(n, "size_m"), Join(f, "size_m"), planner::kSizeRange);
                                  }}),
      Ranged(planner::kSizeRange, Field<ObstacleBuild>{"sphere", "", "`{radius_m}`",
       [](Ctx& c, const YAML::Node& n, const std::string& f, ObstacleBuild* b) {
         SetShape<ObstacleShape::kSphere>(c, f, b);
         RadiusLengthSection(false).Read(c, n, f, b);
       }}),
      Ranged(planner::kSizeRange, Field<ObstacleBuild>{"cylinder", "", "`{radius_m, length_m}` along the frame's z axis",
       [](Ctx& c, const YAML::Node& n, const std::string& f, ObstacleBuild* b) {
         SetShape<ObstacleShape::kCylinder>(c, f, b);
         RadiusLengthSection(true).Read(c, n, f, b);
       }}),
      Ranged(planner::kSizeRange, Field<ObstacleBuild>{"capsule", "", "`{radius_m, length_m}` along the frame's z axis",
       [](Ctx& c, const YAML::Node& n, const std::string& f, ObstacleBuild* b) {
         SetShape<ObstacleShape::kCapsule>(c, f, b);
         RadiusLengthSection(true).Read(c, n, f, b);
       }}),
      {"plane", "", "`{}`: the half-space below the frame's x-y plane (normal +z), e.g. a table top",
       [](Ctx& c, const YAML::Node& n, const std::string& f, ObstacleBuild* b) {
         SetShape<ObstacleShape::kPlane>(c, f, b);
         if (!n.IsNull()) internal::CheckMap(c.doc, n, f, {});
       }},
      Ranged(planner::kMeshScaleRange, Field<ObstacleBuild>{"mesh", "", "`{file, scale: [sx, sy, sz]}`: STL, OBJ or DAE through assimp, the file relative to the scenario; the scaled mesh within 100 m of its frame",
       [](Ctx& c, const YAML::Node& n, const std::string& f, ObstacleBuild* b) {
         SetShape<ObstacleShape::kMesh>(c, f, b);
         internal::CheckMap(c.doc, n, f, {"file", "scale"});
         if (!Has(n, "file")) c.doc.Fail(Join(f, "file"), "missing (expected a mesh file)");
         b->obstacle.mesh_file = c.doc.Resolve(internal::Text(c.doc, Child(n, "file"), Join(f, "file")));
         if (Has(n, "scale")) {
           b->obstacle.scale = internal::Vector3In(c.doc, Child(n, "scale"), Join(f, "scale"), planner::kMeshScaleRange);
         }
         try {
           LoadObstacleMesh(&b->obstacle);
         } catch (const ModelError& e) {
           c.doc.Fail(Join(f, "file"), e.what());
         }
         // The scaled mesh is a size like any other: every vertex within the position range of its frame.
         for (const Eigen::Vector3d& v : b->obstacle.mesh.vertices) {
           if (v.cwiseAbs().maxCoeff() > planner::kPositionRange.max) {
             c.doc.Fail(Join(f, "scale"), "expected the scaled mesh within " + Fmt(planner::kPositionRange.max) +
                                              " m of its frame, got a vertex at [" + Fmt(v.x()) + ", " + Fmt(v.y()) + ", " +
                                              Fmt(v.z()) + "] m");
           }
         }
       }}),
  }};
  return s;
}

const Section<planner::SceneSpec>& SelfCollisionSection() {
  using S = SelfCollisionOptions;
  static const Section<planner::SceneSpec> s{{
      {"enabled", YesNo(S{}.enabled), "check the robot against itself",
       [](Ctx& c, const YAML::Node& n, const std::string& f, planner::SceneSpec* b) {
         b->world.self_collision.enabled = internal::Bool(c.doc, n, f);
       }},
      Ranged(planner::kSelfCollisionSamplesRange,
             Field<planner::SceneSpec>{"samples", Int(S{}.samples),
                                       "random configurations that find the pairs never or always in contact (skipped)",
                                       [](Ctx& c, const YAML::Node& n, const std::string& f, planner::SceneSpec* b) {
                                         b->world.self_collision.samples = static_cast<int>(
                                             internal::NumberIn(c.doc, n, f, planner::kSelfCollisionSamplesRange));
                                       }}),
      {"seed", Int(static_cast<long long>(S{}.seed)), "seed of those samples",
       [](Ctx& c, const YAML::Node& n, const std::string& f, planner::SceneSpec* b) {
         b->world.self_collision.seed = static_cast<std::uint64_t>(internal::Integer(c.doc, n, f, 0, 0x7FFFFFFFFFFFFFFFLL));
       }},
      {"skip", "[]", "link pairs `[[a, b], ...]` never checked",
       [](Ctx& c, const YAML::Node& n, const std::string& f, planner::SceneSpec* b) {
         b->world.self_collision.skip = NamePairs(c, n, f);
       }},
      {"check", "[]", "link pairs always checked (adjacent ones included)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, planner::SceneSpec* b) {
         b->world.self_collision.check = NamePairs(c, n, f);
       }},
  }};
  return s;
}

const Section<planner::SceneSpec>& SceneSection() {
  static const Section<planner::SceneSpec> s{{
      {"obstacles", "[]", "obstacles (fields below), in the base frame",
       [](Ctx& c, const YAML::Node& n, const std::string& f, planner::SceneSpec* b) {
         if (!n.IsSequence()) c.doc.Fail(f, "expected a list of obstacles, got " + internal::Describe(n));
         for (std::size_t i = 0; i < n.size(); ++i) b->obstacles.push_back(ReadObstacle(c, n[i], Index(f, i)));
       }},
      Ranged(planner::kLengthRange,
             Field<planner::SceneSpec>{"margin_m", Num(CollisionWorldOptions{}.clearance_margin_m),
                                       "a link within this of an obstacle counts as a collision (and is drawn red in the report)",
                                       [](Ctx& c, const YAML::Node& n, const std::string& f, planner::SceneSpec* b) {
                                         b->world.clearance_margin_m = internal::NumberIn(c.doc, n, f, planner::kLengthRange);
                                       }}),
      {"ignore", "[]", "link-obstacle pairs `[{link, obstacle}, ...]` never checked (e.g. the base on the table)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, planner::SceneSpec* b) {
         if (!n.IsSequence()) c.doc.Fail(f, "expected a list of {link, obstacle}, got " + internal::Describe(n));
         for (std::size_t i = 0; i < n.size(); ++i) {
           const std::string pf = Index(f, i);
           internal::CheckMap(c.doc, n[i], pf, {"link", "obstacle"});
           if (!Has(n[i], "link") || !Has(n[i], "obstacle")) c.doc.Fail(pf, "expected {link, obstacle}");
           b->world.ignored_pairs.push_back({internal::Text(c.doc, Child(n[i], "link"), Join(pf, "link")),
                                             internal::Text(c.doc, Child(n[i], "obstacle"), Join(pf, "obstacle"))});
         }
       }},
      {"self_collision", "", "self-collision (fields below)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, planner::SceneSpec* b) { SelfCollisionSection().Read(c, n, f, b); }},
      Ranged(planner::kMotionStepRange,
             Field<planner::SceneSpec>{"motion_step_rad", Num(MotionCheckOptions{}.max_step_rad),
                                       "between path points the motion is checked at this largest joint step, so a "
                                       "collision between two samples is not missed",
                                       [](Ctx& c, const YAML::Node& n, const std::string& f, planner::SceneSpec* b) {
                                         b->check.motion.max_step_rad = internal::NumberIn(c.doc, n, f, planner::kMotionStepRange);
                                       }}),
      {"mesh_at_closest", YesNo(TrajectoryCheckOptions{}.mesh_at_closest),
       "also report the exact mesh distance at each path's closest point (`mesh_min_clearance_m`)",
       [](Ctx& c, const YAML::Node& n, const std::string& f, planner::SceneSpec* b) {
         b->check.mesh_at_closest = internal::Bool(c.doc, n, f);
       }},
      {"q0_coarse_samples", Int(planner::Q0SearchOptions{}.coarse_samples), "`q0: auto`: swivel angles tried around the turn",
       [](Ctx& c, const YAML::Node& n, const std::string& f, planner::SceneSpec* b) {
         b->q0_search.coarse_samples = static_cast<int>(internal::Integer(c.doc, n, f, 1, 3600));
       }},
      {"q0_refine_steps", Int(planner::Q0SearchOptions{}.refine_steps), "`q0: auto`: golden-section steps around the best",
       [](Ctx& c, const YAML::Node& n, const std::string& f, planner::SceneSpec* b) {
         b->q0_search.refine_steps = static_cast<int>(internal::Integer(c.doc, n, f, 0, 1000));
       }},
  }};
  return s;
}

planner::SceneSpec ReadScene(Ctx& ctx, const YAML::Node& node, const std::string& field, CollisionModel model) {
  planner::SceneSpec scene;
  scene.world.model = model;
  SceneSection().Read(ctx, node, field, &scene);
  std::set<std::string> names;
  for (std::size_t i = 0; i < scene.obstacles.size(); ++i) {
    if (!names.insert(scene.obstacles[i].name).second) {
      ctx.doc.Fail(Join(Index(Join(field, "obstacles"), i), "name"), "duplicate obstacle name '" + scene.obstacles[i].name + "'");
    }
  }
  return scene;
}

}  // namespace srsplan::scenario::internal
