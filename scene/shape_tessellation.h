#pragma once

#include <Eigen/Core>

#include "scene/mesh_loader.h"

namespace srsplan {

/** The 8 corners and 12 outward triangles of a box of full edge lengths `size_m`, centred on the
 *  origin. */
TriangleMesh TessellateBox(const Eigen::Vector3d& size_m);

/** A closed prism of `segments` sides (>= 3) about the z axis, from z = -length_m / 2 to +length_m / 2,
 *  circumscribing the cylinder of `radius_m` (its flat sides touch the cylinder), so it contains it. */
TriangleMesh TessellateCylinder(double radius_m, double length_m, int segments);

/** A closed latitude-longitude polyhedron with `segments` (>= 4, even) meridians and segments / 2
 *  bands about the origin, scaled so that every face plane is at least `radius_m` from the centre: it
 *  contains the sphere of that radius and touches it. */
TriangleMesh TessellateSphere(double radius_m, int segments);

}  // namespace srsplan
