// The [zones.<name>] tables of a model.toml (docs/wing-model-format.md, "Stiffness zones"): each a set of
// elements by id with optional factors on its out-of-plane stiffness terms.
#pragma once

#include "core/case/input/toml_section.hpp"
#include "core/model/wing_model.hpp"

namespace flapsim {

// Appends the zones of `zones` (the model.toml's [zones] table) to the model's stiffness zones, in the
// order of their names, and sets each listed element's zone. Throws InputError naming the file, line and
// key for a name that is not letters, digits, '_' and '-', an empty or non-integer id list, an id no
// element has, an element in two zones, a factor that is not positive, or an unknown key.
void read_stiffness_zones(const TomlSection& zones, const toml::table& table, WingModel& model);

}  // namespace flapsim
