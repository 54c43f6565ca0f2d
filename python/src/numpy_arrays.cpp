#include "python/src/numpy_arrays.hpp"

#include <algorithm>

namespace flapsim::python {

py::array_t<double> float_array(const std::vector<double>& values, const std::vector<py::ssize_t>& shape) {
  py::array_t<double> a(shape);
  std::copy(values.begin(), values.end(), a.mutable_data());
  return a;
}

py::array_t<double> point_array(const std::vector<Vec3>& points, std::vector<py::ssize_t> shape) {
  shape.push_back(3);
  py::array_t<double> a(shape);
  double* out = a.mutable_data();
  for (const Vec3& p : points) out = std::copy(p.data(), p.data() + 3, out);
  return a;
}

py::array_t<double> vector_array(const Vec3& v) { return point_array({v}, {}); }

}  // namespace flapsim::python
