#include "python/src/arrays.h"

#include <cmath>
#include <cstdio>

namespace srsplan::python {

namespace {

std::string ShapesText(const std::vector<std::vector<py::ssize_t>>& shapes) {
  std::string out;
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    out += i == 0 ? "" : (i + 1 == shapes.size() ? " or " : ", ");
    out += "(";
    for (std::size_t k = 0; k < shapes[i].size(); ++k) {
      out += (k ? ", " : "") + (shapes[i][k] < 0 ? std::string("N") : std::to_string(shapes[i][k]));
    }
    out += shapes[i].size() == 1 ? ",)" : ")";
  }
  return out;
}

bool Fits(const py::array& a, const std::vector<py::ssize_t>& shape) {
  if (a.ndim() != static_cast<py::ssize_t>(shape.size())) return false;
  for (std::size_t k = 0; k < shape.size(); ++k) {
    if (shape[k] >= 0 && a.shape(static_cast<py::ssize_t>(k)) != shape[k]) return false;
  }
  return true;
}

std::string IndexText(const py::array& a, py::ssize_t flat) {
  std::vector<py::ssize_t> index(static_cast<std::size_t>(a.ndim()));
  for (py::ssize_t k = a.ndim() - 1; k >= 0; --k) {
    index[static_cast<std::size_t>(k)] = flat % a.shape(k);
    flat /= a.shape(k);
  }
  std::string out = "[";
  for (std::size_t k = 0; k < index.size(); ++k) out += (k ? ", " : "") + std::to_string(index[k]);
  return out + "]";
}

}  // namespace

std::string ShapeText(const py::array& a) {
  std::string out = "(";
  for (py::ssize_t k = 0; k < a.ndim(); ++k) out += (k ? ", " : "") + std::to_string(a.shape(k));
  return out + (a.ndim() == 1 ? ",)" : ")");
}

DoubleArray ReadArray(const py::handle& value, const std::string& name, const std::vector<std::vector<py::ssize_t>>& shapes,
                      int* which, bool allow_nonfinite) {
  const py::module_ np = py::module_::import("numpy");
  py::array a;
  try {
    a = np.attr("asarray")(value);
  } catch (const py::error_already_set& e) {
    throw py::value_error(name + ": expected an array of numbers, got " + std::string(py::str(py::type::of(value).attr("__name__"))) +
                          " (" + e.what() + ")");
  }
  const char kind = a.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u') {
    throw py::value_error(name + ": expected an array of real numbers (float64, or a float or integer dtype that converts "
                                 "to it), got dtype " + std::string(py::str(a.dtype())));
  }
  int fit = -1;
  for (std::size_t i = 0; i < shapes.size() && fit < 0; ++i) {
    if (Fits(a, shapes[i])) fit = static_cast<int>(i);
  }
  if (fit < 0) throw py::value_error(name + ": expected shape " + ShapesText(shapes) + ", got " + ShapeText(a));
  DoubleArray d = DoubleArray::ensure(a);
  if (!d) throw py::value_error(name + ": cannot be converted to float64");
  if (!allow_nonfinite) {
    const double* p = d.data();
    for (py::ssize_t i = 0; i < d.size(); ++i) {
      if (!std::isfinite(p[i])) {
        throw py::value_error(name + ": expected finite numbers, got " + (std::isnan(p[i]) ? "nan" : "inf") + " at " +
                              IndexText(d, i));
      }
    }
  }
  if (which) *which = fit;
  return d;
}

Eigen::Isometry3d ReadPose(const double* m, const std::string& name) {
  if (m[12] != 0.0 || m[13] != 0.0 || m[14] != 0.0 || m[15] != 1.0) {
    char buf[160];
    std::snprintf(buf, sizeof buf, ": expected a homogeneous transform (last row [0, 0, 0, 1]), got [%g, %g, %g, %g]",
                  m[12], m[13], m[14], m[15]);
    throw py::value_error(name + buf);
  }
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) X.matrix()(r, c) = m[4 * r + c];
  }
  const double err = (X.linear().transpose() * X.linear() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (!(err <= 1e-6)) {
    char buf[160];
    std::snprintf(buf, sizeof buf, ": expected a rotation (orthonormal to 1e-6), got |R^T R - I| = %.3g", err);
    throw py::value_error(name + buf);
  }
  if (X.linear().determinant() < 0) throw py::value_error(name + ": expected a rotation, got a reflection (det R = -1)");
  return X;
}

DoubleArray PoseArray(const Eigen::Isometry3d& X) {
  DoubleArray a({4, 4});
  double* p = a.mutable_data();
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) p[4 * r + c] = X.matrix()(r, c);
  }
  return a;
}

}  // namespace srsplan::python
