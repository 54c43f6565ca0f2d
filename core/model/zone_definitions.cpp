#include "core/model/zone_definitions.hpp"

#include "core/common/errors.hpp"

namespace flapsim {

ZoneAssignment::ZoneAssignment(WingModel& wing) : wing_(wing) {
  for (std::size_t k = 0; k < wing.elements.size(); ++k) element_of_id_[wing.elements[k].id] = static_cast<int>(k);
}

int ZoneAssignment::add_zone(StiffnessZone zone) {
  wing_.stiffness_zones.push_back(std::move(zone));
  return static_cast<int>(wing_.stiffness_zones.size()) - 1;
}

std::string ZoneAssignment::assign(int zone, int element_id) {
  const auto it = element_of_id_.find(element_id);
  if (it == element_of_id_.end()) return "no element has id " + std::to_string(element_id);
  StructElement& e = wing_.elements[it->second];
  if (e.zone >= 0)
    return "element " + std::to_string(element_id) + " is already in zone '" + wing_.stiffness_zones[e.zone].name +
           "' (zones may not overlap)";
  e.zone = zone;
  return "";
}

WingModel with_stiffness_zones(WingModel wing, const std::vector<ZoneDefinition>& zones) {
  const std::string where = model_label(wing);
  ZoneAssignment assignment(wing);
  for (const auto& definition : zones) {
    const int zone = assignment.add_zone(definition.zone);
    for (int id : definition.element_ids)
      if (const std::string problem = assignment.assign(zone, id); !problem.empty())
        throw InputError(where + ": stiffness zone '" + definition.zone.name + "': " + problem);
  }
  return wing;
}

}  // namespace flapsim
