#include "core/model/zone_definitions.hpp"

#include <map>

#include "core/common/errors.hpp"

namespace flapsim {

WingModel with_stiffness_zones(WingModel wing, const std::vector<ZoneDefinition>& zones) {
  const std::string where = model_label(wing);
  std::map<int, int> by_id;  // element id -> index
  for (std::size_t k = 0; k < wing.elements.size(); ++k) by_id[wing.elements[k].id] = static_cast<int>(k);
  for (const auto& definition : zones) {
    const int zone = static_cast<int>(wing.stiffness_zones.size());
    wing.stiffness_zones.push_back(definition.zone);
    for (int id : definition.element_ids) {
      const auto it = by_id.find(id);
      if (it == by_id.end())
        throw InputError(where + ": stiffness zone '" + definition.zone.name + "': no element has id " + std::to_string(id));
      StructElement& e = wing.elements[it->second];
      if (e.zone >= 0)
        throw InputError(where + ": stiffness zone '" + definition.zone.name + "': element " + std::to_string(id) +
                         " is already in zone '" + wing.stiffness_zones[e.zone].name + "' (zones may not overlap)");
      e.zone = zone;
    }
  }
  return wing;
}

}  // namespace flapsim
