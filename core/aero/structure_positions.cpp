#include "core/aero/structure_positions.hpp"

#include <stdexcept>
#include <string>

namespace flapsim {

std::vector<Vec3> structure_positions(const WingSnapshot& wing) {
  if (!wing.structure) return {};
  const std::vector<Vec3>& rest = wing.structure->nodes;
  const std::vector<Vec3>& d = wing.node_displacement;
  if (!d.empty() && d.size() != rest.size())
    throw std::invalid_argument("structure_positions: " + std::to_string(d.size()) + " displacements for " +
                                std::to_string(rest.size()) + " nodes");
  std::vector<Vec3> at(rest.size());
  for (std::size_t n = 0; n < rest.size(); ++n) at[n] = wing.placement.to_inertial(d.empty() ? rest[n] : Vec3(rest[n] + d[n]));
  return at;
}

}  // namespace flapsim
