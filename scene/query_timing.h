#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "ik/robot_model.h"
#include "scene/obstacle.h"
#include "scene/robot_geometry.h"

namespace srsplan {

/** One timed query: median and p99 over the configurations (µs per configuration). */
struct QueryTiming {
  std::string name;
  double median_us{0.0};
  double p99_us{0.0};
  double mean_us{0.0};
  /** Configurations where the query reported a collision (the world rows), else 0. */
  double collision_share{0.0};
};

/** The timings of TimeQueries, with the machine's load average while they ran. */
struct QueryTimings {
  std::vector<QueryTiming> rows;
  std::string load;
};

/**
 * Times the clearance queries of one configuration (issue 9's speed figures; a measurement, never a
 * test verdict): the floors (FK of every joint frame, one FCL capsule-box signed distance, our closed
 * form of it), then CollisionWorld::Evaluate with the capsule, convex and mesh models against
 * `obstacles` (self-collision off), each over `configurations` (the mesh model over at most
 * `max_mesh_configurations` of them). Each query runs once per configuration after a warm-up.
 */
QueryTimings TimeQueries(const RobotModel& model, const RobotGeometry& geometry, const std::vector<Obstacle>& obstacles,
                         const std::vector<Eigen::VectorXd>& configurations, int max_mesh_configurations = 2000);

}  // namespace srsplan
