#pragma once

#include <random>

#include <Eigen/Core>

#include "ik/robot_model.h"

namespace srsplan {

/** Lower and upper end of joint i's sampling range: its limits shrunk by margin_rad at each end, or
 *  [-pi, pi] for a continuous joint. */
double SampleRangeLow(const Joint& joint, double margin_rad = 0.0);
double SampleRangeHigh(const Joint& joint, double margin_rad = 0.0);

/** Fills q (resized once) with joints drawn uniformly in their sampling ranges, one draw per joint in
 *  chain order from `rng` (the same generator state gives the same bits). */
void SampleJointsUniform(const RobotModel& model, std::mt19937_64& rng, Eigen::VectorXd* q, double margin_rad = 0.0);

/** The same, returned. */
Eigen::VectorXd SampleJointsUniform(const RobotModel& model, std::mt19937_64& rng, double margin_rad = 0.0);

/** The middle of every joint's sampling range. */
Eigen::VectorXd MidRangeJoints(const RobotModel& model);

}  // namespace srsplan
