// The solver's arrays as NumPy arrays (float64, C order), copied: the result owns them.
#pragma once

#include <vector>

#include <pybind11/numpy.h>

#include "core/common/types.hpp"

namespace flapsim::python {

namespace py = pybind11;

// `values` laid out as `shape` (row-major; the product of shape must be values.size()).
py::array_t<double> float_array(const std::vector<double>& values, const std::vector<py::ssize_t>& shape);
// Points as (shape..., 3).
py::array_t<double> point_array(const std::vector<Vec3>& points, std::vector<py::ssize_t> shape);
// A vector as (3,).
py::array_t<double> vector_array(const Vec3& v);

}  // namespace flapsim::python
