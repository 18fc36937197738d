#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "planner/cartesian_task.h"
#include "scene/collision_world.h"
#include "scene/obstacle.h"

namespace srsplan::planner {

/** Where and how `srsplan bench clearance` places random obstacles around a task. */
struct RandomSceneOptions {
  /** The region: the box spanned by the start configuration's joint points and the tool path, grown by
   *  this on every side (m), cut off below at z_min_m. */
  double region_margin_m{0.3};
  double z_min_m{0.0};
  /** Obstacle sizes: box edges, cylinder radius and length (m). */
  double box_edge_min_m{0.05}, box_edge_max_m{0.30};
  double cylinder_radius_min_m{0.03}, cylinder_radius_max_m{0.12};
  double cylinder_length_min_m{0.20}, cylinder_length_max_m{1.00};
  /** A placement is redrawn while it comes within this of the start configuration (any link) or of the
   *  tool point along the path: the task itself stays possible, so the scene tests the arm's choice
   *  of configuration, not the task (m). */
  double keep_out_m{0.05};
  /** Draws per obstacle before giving up on a placement. */
  int max_draws{1000};
};

/**
 * Draws `count` obstacles (boxes with a random yaw, or vertical cylinders, half each) around the task of
 * `path`, started at `q_start`, from `rng`. Every obstacle keeps RandomSceneOptions::keep_out_m from the
 * start configuration and from the tool path; the same generator state gives the same obstacles. Names
 * are `random_<k>`. Fewer than `count` come back when placements keep failing (max_draws).
 */
std::vector<Obstacle> DrawRandomObstacles(const RobotModel& model, const RobotGeometry& geometry,
                                          const CartesianPath& path, const Eigen::VectorXd& q_start, int count,
                                          std::mt19937_64& rng, const RandomSceneOptions& options = {});

}  // namespace srsplan::planner
