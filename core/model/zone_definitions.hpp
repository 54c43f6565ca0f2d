// Stiffness zones given as lists of element ids (the form a model file will carry them in), and their
// assignment to a wing model's elements.
#pragma once

#include <vector>

#include "core/model/wing_model.hpp"

namespace flapsim {

struct ZoneDefinition {
  StiffnessZone zone;            // name and factors
  std::vector<int> element_ids;  // the ids of WingModel::elements in the zone
};

// The wing with `zones` appended to its stiffness zones and each listed element set to its zone. Throws
// InputError naming the zone for an id no element has, or an element already in a zone.
WingModel with_stiffness_zones(WingModel wing, const std::vector<ZoneDefinition>& zones);

}  // namespace flapsim
