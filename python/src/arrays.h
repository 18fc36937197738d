#pragma once
// Reading numpy arguments: every array the module takes is checked here (dtype, shape, finite values)
// and refused with a ValueError naming the argument, never read out of bounds.

#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

namespace srsplan::python {

namespace py = pybind11;

/** A C-contiguous float64 array. */
using DoubleArray = py::array_t<double, py::array::c_style>;

/**
 * `value` as a C-contiguous float64 array (copied only when needed). Refuses with ValueError naming
 * `name`: anything that is not a real number array (strings, objects, complex, bool), a shape that fits
 * none of `shapes` (-1 = any length on that axis) and, unless `allow_nonfinite`, NaN or inf (the
 * message gives the first index). Returns the index of the shape that fits in `*which` when given.
 */
DoubleArray ReadArray(const py::handle& value, const std::string& name, const std::vector<std::vector<py::ssize_t>>& shapes,
                      int* which = nullptr, bool allow_nonfinite = false);

/** "(3, 4)" */
std::string ShapeText(const py::array& a);

/**
 * One 4x4 homogeneous transform at `data` (row-major) as an isometry; ValueError naming `name` when the
 * last row is not [0, 0, 0, 1] or the rotation is not orthonormal to 1e-6 (what IsValidPose accepts).
 */
Eigen::Isometry3d ReadPose(const double* data, const std::string& name);

/** An isometry as a new 4x4 float64 array. */
DoubleArray PoseArray(const Eigen::Isometry3d& X);

/** A new array of `shape`, uninitialised. */
template <class T>
py::array_t<T> NewArray(const std::vector<py::ssize_t>& shape) {
  return py::array_t<T>(shape);
}

}  // namespace srsplan::python
