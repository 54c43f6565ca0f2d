#include "core/case/structure_snapshot.hpp"

namespace flapsim {

WingStructure wing_structure(const WingModel& model) {
  WingStructure s;
  s.nodes.reserve(model.nodes.size());
  for (const StructNode& n : model.nodes) s.nodes.emplace_back(n.xy.x(), n.xy.y(), 0.0);
  for (const StructElement& e : model.elements)
    if (e.is_beam()) s.veins.push_back({e.nodes[0], e.nodes[1]});
  return s;
}

std::vector<Vec3> prescribed_displacement(const WingStructure& structure, const Motion& motion, double t) {
  if (motion.rigid()) return {};
  std::vector<PointMotion> moved(structure.nodes.size());
  motion.shape(structure.nodes, t, moved);
  std::vector<Vec3> d(moved.size());
  for (std::size_t n = 0; n < d.size(); ++n) d[n] = moved[n].position - structure.nodes[n];
  return d;
}

}  // namespace flapsim
