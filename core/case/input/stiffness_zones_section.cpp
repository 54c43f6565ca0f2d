#include "core/case/input/stiffness_zones_section.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "core/model/zone_definitions.hpp"

namespace flapsim {
namespace {

// Zone names appear in `flapsim calibrate --parameters`, joined by '+', ',' and '.'.
bool plain_name(const std::string& name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](unsigned char c) {
    return std::isalnum(c) || c == '_' || c == '-';
  });
}

std::vector<int> element_ids(const TomlSection& zone) {
  if (!zone.has("elements")) zone.fail("elements", "missing: the ids of the zone's elements, e.g. [1, 2, 3]");
  std::vector<int> ids;
  for (double id : zone.numbers_or_empty("elements")) {
    if (id != std::floor(id) || std::abs(id) > 1e9)
      zone.fail("elements", "expected element ids (integers), got " + format_number(id));
    ids.push_back(static_cast<int>(id));
  }
  if (ids.empty()) zone.fail("elements", "expected at least one element id");
  return ids;
}

}  // namespace

void read_stiffness_zones(const TomlSection& zones, const toml::table& table, WingModel& model) {
  ZoneAssignment assignment(model);
  for (const auto& [key, node] : table) {
    const std::string name(key.str());
    if (!node.is_table()) zones.fail(name, "expected a table [zones." + name + "] with the zone's elements");
    const TomlSection zone = zones.table(name);
    if (!plain_name(name))
      zones.fail(name, "a zone name is letters, digits, '_' and '-' (it is named on the command line)");
    StiffnessZone z{name, {}};
    for (const auto& term : kStiffnessTermNames)
      z.factor(term.value) = zone.optional_positive(std::string(term.name) + "_factor", "a factor");
    const std::vector<int> ids = element_ids(zone);
    zone.reject_unknown_keys();
    const int index = assignment.add_zone(std::move(z));
    for (int id : ids)
      if (const std::string problem = assignment.assign(index, id); !problem.empty())
        zone.fail("elements", problem);
  }
  zones.reject_unknown_keys();
}

}  // namespace flapsim
