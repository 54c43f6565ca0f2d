#include "core/structure/parameter_names.hpp"

#include <algorithm>
#include <set>

#include "core/common/errors.hpp"
#include "core/common/format.hpp"

namespace flapsim {
namespace {

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (std::size_t end; (end = text.find(separator, start)) != std::string::npos; start = end + 1)
    parts.push_back(text.substr(start, end - start));
  parts.push_back(text.substr(start));
  return parts;
}

int zone_named(const WingModel& wing, const std::string& name, const std::string& option) {
  std::vector<std::string> names;
  for (std::size_t z = 0; z < wing.stiffness_zones.size(); ++z) {
    if (wing.stiffness_zones[z].name == name) return static_cast<int>(z);
    names.push_back(wing.stiffness_zones[z].name);
  }
  throw InputError(option + ": no stiffness zone '" + name + "' in " + model_label(wing) +
                   (names.empty() ? " (it has no zones)" : " (its zones: " + name_list(names) + ")"));
}

bool has_springs(const WingModel& wing) {
  return std::any_of(wing.nodes.begin(), wing.nodes.end(), [](const StructNode& n) { return n.root_spring.has_value(); });
}

}  // namespace

std::vector<StiffnessParameter> parameters_named(const WingModel& wing, SkinModel skin,
                                                 const std::vector<std::string>& names, const ParameterBounds& bounds,
                                                 const std::string& option) {
  std::vector<StiffnessParameter> parameters;
  std::set<std::string> items_seen;
  for (const std::string& name : names) {
    StiffnessParameter p{name, {}, {}, bounds.factor_lower, bounds.factor_upper};
    for (const std::string& item : split(name, '+')) {
      if (item.empty()) throw InputError(option + ": '" + name + "' has an empty item (expected ZONE, ZONE.TERM or root_springs)");
      if (!items_seen.insert(item).second) throw InputError(option + ": '" + item + "' is named twice");
      if (item == kRootSpringsName) {
        if (!has_springs(wing))
          throw InputError(option + ": " + kRootSpringsName + ": no node of " + model_label(wing) +
                           " holds a root spring (nodes.csv column root_spring_N_m_per_rad)");
        const StiffnessParameter springs = root_spring_parameter(wing, bounds.spring_lower, bounds.spring_upper);
        p.spring_nodes.insert(p.spring_nodes.end(), springs.spring_nodes.begin(), springs.spring_nodes.end());
        p.lower = bounds.spring_lower;
        p.upper = bounds.spring_upper;
        continue;
      }
      const std::size_t dot = item.find('.');
      const int zone = zone_named(wing, item.substr(0, dot), option);
      if (dot == std::string::npos) {
        const StiffnessParameter tied = tied_zone_factor(wing, skin, name, {zone}, p.lower, p.upper);
        p.zone_terms.insert(p.zone_terms.end(), tied.zone_terms.begin(), tied.zone_terms.end());
        continue;
      }
      const auto term = value_named(kStiffnessTermNames, item.substr(dot + 1));
      if (!term)
        throw InputError(option + ": '" + item + "': unknown term '" + item.substr(dot + 1) + "' (expected " +
                         joined_names(kStiffnessTermNames) + ")");
      p.zone_terms.push_back({zone, *term});
    }
    parameters.push_back(std::move(p));
  }
  return parameters;
}

std::vector<std::string> default_parameter_names(const WingModel& wing) {
  std::vector<std::string> names;
  for (std::size_t z = 0; z < wing.stiffness_zones.size(); ++z)
    if (std::any_of(wing.elements.begin(), wing.elements.end(), [z](const StructElement& e) { return e.zone == static_cast<int>(z); }))
      names.push_back(wing.stiffness_zones[z].name);
  if (has_springs(wing)) names.push_back(kRootSpringsName);
  return names;
}

}  // namespace flapsim
