#include "core/model/moth_zones.hpp"

#include <algorithm>
#include <numeric>

namespace flapsim {
namespace {

std::vector<int> id_range(int first, int last) {
  std::vector<int> ids(static_cast<std::size_t>(last - first + 1));
  std::iota(ids.begin(), ids.end(), first);
  return ids;
}

ZoneDefinition zone(const char* name, std::vector<int> ids) { return {{name, {}}, std::move(ids)}; }

}  // namespace

std::vector<ZoneDefinition> moth_venation_zones() {
  // Hindwing skin: the elements with a node on a hindwing vein off the anal vein (nodes 43, 44, 46-48,
  // 50-57, 59, 60, 64); the rest of the skin is the forewing's.
  const std::vector<int> hindwing_skin{109, 110, 111, 112, 113, 114, 115, 116, 117,
                                       118, 120, 121, 126, 128, 129, 132, 136};
  std::vector<int> forewing_skin;
  for (int id : id_range(101, 177))
    if (std::find(hindwing_skin.begin(), hindwing_skin.end(), id) == hindwing_skin.end()) forewing_skin.push_back(id);
  return {zone("leading-edge veins", id_range(1, 13)), zone("forewing veins", id_range(14, 40)),
          zone("anal vein", id_range(41, 44)),         zone("hindwing veins", id_range(45, 60)),
          zone("forewing field", forewing_skin),        zone("hindwing field", hindwing_skin)};
}

std::vector<ZoneDefinition> moth_span_zones(const WingModel& moth) {
  std::vector<ZoneDefinition> thirds{zone("inner third", {}), zone("middle third", {}), zone("outer third", {})};
  const double span = moth.planform.span();
  for (const auto& e : moth.elements) {
    double y = 0.0;
    for (int k = 0; k < e.node_count(); ++k) y += moth.nodes[e.nodes[k]].xy.y() / e.node_count();
    thirds[std::min(2, static_cast<int>(3.0 * y / span))].element_ids.push_back(e.id);
  }
  return thirds;
}

}  // namespace flapsim
