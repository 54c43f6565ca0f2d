// Stiffness zones given as lists of element ids (the form the model files carry them in), and their
// assignment to a wing model's elements.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "core/model/wing_model.hpp"

namespace flapsim {

struct ZoneDefinition {
  StiffnessZone zone;            // name and factors
  std::vector<int> element_ids;  // the ids of WingModel::elements in the zone
};

// Puts elements, by id, into zones of a wing, one at a time, so that a reader can name the line of a bad id.
class ZoneAssignment {
 public:
  explicit ZoneAssignment(WingModel& wing);
  // Appends a zone to the wing's stiffness zones; returns its index.
  int add_zone(StiffnessZone zone);
  // Puts the element with this id into zone `zone`. Returns what is wrong ("no element has id 7", "element 7
  // is already in zone 'a' (zones may not overlap)"), or an empty string once done.
  std::string assign(int zone, int element_id);

 private:
  WingModel& wing_;
  std::map<int, int> element_of_id_;  // element id -> index into wing.elements
};

// The wing with `zones` appended to its stiffness zones and each listed element set to its zone. Throws
// InputError naming the zone for an id no element has, or an element already in a zone.
WingModel with_stiffness_zones(WingModel wing, const std::vector<ZoneDefinition>& zones);

}  // namespace flapsim
