#include "python/src/overrides.hpp"

#include "core/common/errors.hpp"

namespace flapsim::python {
namespace {

// `file`: the case file, named first in every message as the case file's own rules name it.
toml::array toml_array(const py::handle& items, const std::string& key, const std::string& file);
toml::table toml_table(const py::dict& items, const std::string& key, const std::string& file);

// The value as a node of `into` under `name` (a table) or appended (an array).
template <class Into, class... Name>
void put(Into& into, const py::handle& value, const std::string& key, const std::string& file, Name&&... name) {
  const auto insert = [&](auto&& v) {
    if constexpr (sizeof...(Name) == 0)
      into.push_back(std::move(v));
    else
      into.insert_or_assign(name..., std::move(v));
  };
  if (py::isinstance<py::bool_>(value))  // before int: a bool is an int in Python
    insert(value.cast<bool>());
  else if (py::isinstance<py::int_>(value))
    insert(value.cast<std::int64_t>());
  else if (py::isinstance<py::float_>(value))
    insert(value.cast<double>());
  else if (py::isinstance<py::str>(value))
    insert(value.cast<std::string>());
  else if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value))
    insert(toml_array(value, key, file));
  else if (py::isinstance<py::dict>(value))
    insert(toml_table(value.cast<py::dict>(), key, file));
  else
    throw InputError(file, 0, "override " + key + ": expected a number, string, boolean, list or dict, got a Python " +
                     std::string(py::str(value.get_type().attr("__name__"))));
}

toml::array toml_array(const py::handle& items, const std::string& key, const std::string& file) {
  toml::array a;
  for (const py::handle item : items) put(a, item, key, file);
  return a;
}

toml::table toml_table(const py::dict& items, const std::string& key, const std::string& file) {
  toml::table t;
  for (const auto& [name, value] : items) {
    if (!py::isinstance<py::str>(name)) throw py::type_error("override " + key + ": a table's keys are strings");
    put(t, value, key + "." + name.cast<std::string>(), file, name.cast<std::string>());
  }
  return t;
}

}  // namespace

CaseOverrides case_overrides(const py::dict& overrides, const std::string& file) {
  CaseOverrides t;
  for (const auto& [key, value] : overrides) {
    if (!py::isinstance<py::str>(key)) throw py::type_error("overrides: the keys are dotted case keys, strings such as \"flow.speed\"");
    put(t, value, key.cast<std::string>(), file, key.cast<std::string>());
  }
  return t;
}

}  // namespace flapsim::python
