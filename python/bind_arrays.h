#pragma once
// NumPy arrays in and out. Inputs are checked here so a wrong shape or dtype
// is one InputError line naming the argument, not pybind11's overload dump.
// Outputs are of three kinds, none of which can outlive the memory it reads:
// a view of memory that never changes while its owner lives (the Rig's base
// cages; the owner is the array's base, kept alive by it), a C++ result moved
// into a capsule the array owns, or a read-only copy of memory that can be
// replaced or freed (a cage's positions, an instance's shape): a view of those
// would dangle once the array it views is reassigned.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>
#include <algorithm>
#include <string>
#include <utility>

#include "base/error.h"
#include "cage/cage.h"

namespace squashpose::python {

namespace py = pybind11;

inline std::string describeArray(const py::array& a) {
  std::string shape = "(";
  for (py::ssize_t d = 0; d < a.ndim(); ++d) shape += (d ? ", " : "") + std::to_string(a.shape(d));
  if (a.ndim() == 1) shape += ",";
  shape += ")";
  return std::string(py::str(a.dtype())) + " array of shape " + shape;
}

/// `value` as a (rows, 3) array of T; rows < 0 accepts any row count. Converts
/// dtype and layout when needed (a copy the caller's data does not see).
template <typename T>
py::array_t<T, py::array::c_style> rows3(const py::handle& value, py::ssize_t rows, const std::string& name) {
  auto a = py::array_t<T, py::array::c_style | py::array::forcecast>::ensure(value);
  if (!a) throw InputError(name + ": expected an array of numbers");
  if (a.ndim() != 2 || a.shape(1) != 3 || (rows >= 0 && a.shape(0) != rows))
    throw InputError(name + ": expected shape (" + (rows >= 0 ? std::to_string(rows) : std::string("N")) +
                     ", 3), got " + describeArray(a));
  return a;
}

/// A caller's output array that is written in place: it must already be
/// (rows, 3), dtype T, C-contiguous and writeable (nothing is converted, as a
/// converted copy would be written instead of the caller's array).
template <typename T>
Eigen::Map<Eigen::Matrix<T, Eigen::Dynamic, 3, Eigen::RowMajor>> outputRows3(py::array& out, py::ssize_t rows,
                                                                             const std::string& name) {
  const bool right = py::isinstance<py::array_t<T>>(out) && out.ndim() == 2 && out.shape(0) == rows &&
                     out.shape(1) == 3 && (out.flags() & py::array::c_style) && out.writeable();
  if (!right)
    throw InputError(name + ": expected a writeable C-contiguous " + std::string(py::str(py::dtype::of<T>())) +
                     " array of shape (" + std::to_string(rows) + ", 3), got " + describeArray(out) +
                     (out.writeable() ? "" : " (read-only)"));
  return {static_cast<T*>(out.mutable_data()), rows, 3};
}

/// A new (rows, 3) C-contiguous array of T, uninitialised.
template <typename T>
py::array newRows3(py::ssize_t rows) {
  return py::array_t<T, py::array::c_style>({rows, py::ssize_t{3}});
}

/// Moves `matrix` to the heap and returns an array over it that owns it (no copy).
template <typename Matrix>
py::array adoptMatrix(Matrix&& matrix) {
  using Scalar = typename std::decay_t<Matrix>::Scalar;
  auto* owned = new std::decay_t<Matrix>(std::forward<Matrix>(matrix));
  py::capsule owner(owned, [](void* p) { delete static_cast<std::decay_t<Matrix>*>(p); });
  const py::ssize_t rows = owned->rows(), cols = owned->cols();
  const py::ssize_t s = sizeof(Scalar);
  const bool rowMajor = std::decay_t<Matrix>::IsRowMajor;
  std::vector<py::ssize_t> strides =
      rowMajor ? std::vector<py::ssize_t>{cols * s, s} : std::vector<py::ssize_t>{s, rows * s};
  return py::array_t<Scalar>({rows, cols}, strides, owned->data(), owner);
}

/// A vector moved into a 1-D array (no copy).
inline py::array adoptVector(Eigen::VectorXd&& v) {
  auto* owned = new Eigen::VectorXd(std::move(v));
  py::capsule owner(owned, [](void* p) { delete static_cast<Eigen::VectorXd*>(p); });
  return py::array_t<double>({owned->size()}, {py::ssize_t{sizeof(double)}}, owned->data(), owner);
}

inline void makeReadOnly(py::array& a) {
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
}

/// A read-only (rows, 3) view of memory owned by `owner` (no copy), which keeps
/// `owner` alive. Only for memory that stays in place for the owner's life.
template <typename T>
py::array viewRows3(const T* data, py::ssize_t rows, py::handle owner) {
  py::array a(py::dtype::of<T>(), {rows, py::ssize_t{3}}, {py::ssize_t{3 * sizeof(T)}, py::ssize_t{sizeof(T)}}, data,
              owner);
  makeReadOnly(a);
  return a;
}

/// A read-only copy of `points` as a (rows, 3) float64 array that owns its memory.
inline py::array readOnlyCopy(const cage::Points3d& points) {
  py::array a = py::array_t<double, py::array::c_style>({static_cast<py::ssize_t>(points.rows()), py::ssize_t{3}});
  if (points.size() > 0)
    std::copy(points.data(), points.data() + points.size(), static_cast<double*>(a.mutable_data()));
  makeReadOnly(a);
  return a;
}

inline cage::Points3d toPoints3d(const py::handle& value, py::ssize_t rows, const std::string& name) {
  const auto a = rows3<double>(value, rows, name);
  return Eigen::Map<const cage::Points3d>(a.data(), a.shape(0), 3);
}

}  // namespace squashpose::python
