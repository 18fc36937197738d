#pragma once

#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "ik/robot_model.h"
#include "scene/obstacle.h"
#include "scene/robot_geometry.h"
#include "scene/self_collision.h"

namespace srsplan {

/** Which shape stands for each robot link in distance queries. */
enum class CollisionModel {
  kMesh,      ///< the link's merged collision mesh (FCL BVHModel<OBBRSS>)
  kConvex,    ///< its convex hull (FCL Convex)
  kCapsules,  ///< its fitted capsule (closed forms; FCL for cylinder and mesh obstacles)
};

/** "mesh", "convex", "capsules" (the names of results_formats.md). */
std::string to_string(CollisionModel model);
std::optional<CollisionModel> ParseCollisionModel(const std::string& name);

/** A link and an obstacle, by name. */
struct LinkObstaclePair {
  std::string link;
  std::string obstacle;
};

/** Options of a CollisionWorld. */
struct CollisionWorldOptions {
  /** The model used by Evaluate unless a query names another. */
  CollisionModel model{CollisionModel::kCapsules};
  /** A link counts as in collision when its signed distance is <= this (m); also for self pairs. */
  double clearance_margin_m{0.0};
  /** Link-obstacle pairs never checked (e.g. the base standing on the table). */
  std::vector<LinkObstaclePair> ignored_pairs;
  SelfCollisionOptions self_collision;
  /** Closed forms for capsule links against boxes, spheres, capsules and planes; false sends those
   *  pairs through FCL's GJK/EPA as well (for comparison). */
  bool closed_form_capsules{true};
  /** FCL libccd GJK settings: iteration cap and the distance change at which it stops (m). FCL's own
   *  GJK, the second opinion, keeps FCL's cap (128) with this tolerance. */
  int gjk_max_iterations{1000};
  double gjk_tolerance_m{1e-9};
};

/** The nearest obstacle of one link. */
struct LinkClearance {
  /** Signed distance (m): > 0 apart, <= 0 touching or penetrating (minus the depth); +inf when the link
   *  has no obstacle to be checked against. */
  double distance_m{std::numeric_limits<double>::infinity()};
  /** Index into CollisionWorld::obstacles(), or -1. */
  int obstacle{-1};
  /** Witness points in the base frame: the closest pair when apart; when penetrating, the link's
   *  deepest point and the obstacle surface point it must be moved to (see PairDistance). */
  Eigen::Vector3d p_link_B{Eigen::Vector3d::Zero()};
  Eigen::Vector3d p_obstacle_B{Eigen::Vector3d::Zero()};
};

/** The nearest checked self-collision pair. */
struct SelfClearance {
  int link_a{-1};
  int link_b{-1};
  double distance_m{std::numeric_limits<double>::infinity()};
  Eigen::Vector3d p_a_B{Eigen::Vector3d::Zero()};
  Eigen::Vector3d p_b_B{Eigen::Vector3d::Zero()};
};

enum class ClearanceStatus {
  kOk,
  kInvalidInput,  ///< wrong joint count or a non-finite joint value; nothing else is filled in
};
std::string to_string(ClearanceStatus status);

/** Everything one configuration's query reports. */
struct ClearanceResult {
  ClearanceStatus status{ClearanceStatus::kOk};
  CollisionModel model{CollisionModel::kCapsules};
  /** One entry per RobotGeometry link, in its order. */
  std::vector<LinkClearance> links;
  /** Minimum over the links, with its link (index into links) and obstacle; +inf / -1 without
   *  obstacles. */
  double min_clearance_m{std::numeric_limits<double>::infinity()};
  int closest_link{-1};
  int closest_obstacle{-1};
  /** Minimum over the elbow links (RobotGeometry::elbow_links) and the one reaching it. */
  double elbow_clearance_m{std::numeric_limits<double>::infinity()};
  int elbow_link{-1};
  /** min_clearance_m <= clearance_margin_m, and the deepest penetration max(0, -min_clearance_m).
   *  Exact over every candidate pair: a penetrating pair never hides a deeper one. */
  bool obstacle_collision{false};
  double penetration_depth_m{0.0};
  /** Self-collision over the checked pairs (when the world checks self-collision). */
  bool self_checked{false};
  SelfClearance self;
  bool self_collision{false};
  /** obstacle_collision || self_collision. */
  bool collision{false};
  /** Pairs where FCL's answer failed a check (an exception, an inconsistent or off-surface witness, a
   *  GJK iteration limit) and a fallback (MPR, the other GJK) gave the figure. */
  int fcl_fallbacks{0};
};

/**
 * The robot, its collision geometry and the obstacles, for distance and collision queries (the FCL
 * adapter; FCL types stay in the .cpp files).
 *
 * Immutable after construction: every query is const and takes a Workspace (one per thread) holding
 * the FCL objects it moves. The obstacles sit in FCL's DynamicAABBTreeCollisionManager (planes,
 * unbounded, are handled beside it in closed form); per link, the tree is searched with a callback
 * that keeps that link's minimum, and keeps visiting overlapping boxes once the minimum is negative,
 * so the deepest penetration is found. Obstacle pairs of the convex and mesh models are skipped when
 * the link's capsule (which contains the mesh) is already farther than the best pair found.
 */
class CollisionWorld {
 public:
  class Workspace;
  /** Opaque: the world's FCL state. */
  struct Impl;

  /** Builds the FCL objects and samples the self-collision pairs. Throws ModelError when an
   *  obstacle fails ValidateObstacle ("obstacle 'pillar': radius_m: expected ..."), two obstacles share
   *  a name, or a pair names an unknown link or obstacle. */
  CollisionWorld(const RobotModel& model, const RobotGeometry& geometry, std::vector<Obstacle> obstacles,
                 const CollisionWorldOptions& options = {});
  ~CollisionWorld();
  CollisionWorld(CollisionWorld&&) noexcept;
  CollisionWorld& operator=(CollisionWorld&&) noexcept;
  CollisionWorld(const CollisionWorld&) = delete;
  CollisionWorld& operator=(const CollisionWorld&) = delete;

  /** Scratch space for one thread: all allocation happens here. */
  std::unique_ptr<Workspace> MakeWorkspace() const;

  /** Queries configuration q (URDF joint convention, rad) with the world's model. */
  void Evaluate(const Eigen::Ref<const Eigen::VectorXd>& q, Workspace& workspace, ClearanceResult* result) const;
  /** The same with another model, e.g. the exact mesh distance at a path's closest point. */
  void Evaluate(const Eigen::Ref<const Eigen::VectorXd>& q, CollisionModel model, Workspace& workspace,
                ClearanceResult* result) const;

  const RobotModel& model() const;
  const RobotGeometry& geometry() const;
  const std::vector<Obstacle>& obstacles() const;
  const CollisionWorldOptions& options() const;
  const SelfCollisionMatrix& self_collision() const;
  /** Index of the obstacle named `name`, or -1. */
  int ObstacleIndex(const std::string& name) const;

 private:
  std::unique_ptr<Impl> impl_;
};

/** Scratch space of one thread for one world (its FCL link objects, solvers and buffers). Made by
 *  CollisionWorld::MakeWorkspace; not shared between threads. */
class CollisionWorld::Workspace {
 public:
  struct State;
  explicit Workspace(std::unique_ptr<State> state);
  ~Workspace();
  Workspace(const Workspace&) = delete;
  Workspace& operator=(const Workspace&) = delete;
  State& state() { return *state_; }

 private:
  std::unique_ptr<State> state_;
};

}  // namespace srsplan
