#pragma once
// urdfdom parsing shared by the URDF loaders (ik/'s robot model, scene/physics' parts); not API.

#include <string>

#include <Eigen/Geometry>

#include <urdf_world/types.h>
#include <urdf_model/model.h>

namespace srsplan::internal {

/** Parses URDF text with urdfdom while holding the one process-wide lock on console_bridge's output
 *  handler, collecting urdfdom's warnings and errors into *messages instead of stderr. Null on failure. */
urdf::ModelInterfaceSharedPtr ParseUrdf(const std::string& xml, std::string* messages);

/** A URDF origin (xyz, rpy read as a quaternion by urdfdom) as an isometry. */
Eigen::Isometry3d ToIsometry(const urdf::Pose& pose);

}  // namespace srsplan::internal
