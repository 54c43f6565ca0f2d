// The wing's structure in a case run's snapshots (WingSnapshot::structure, node_displacement): the vein
// network at rest, and per step how far the nodes have moved in {a}: the elastic translation of a free
// wing (FlexibleWing::node_translation), or the shape change the prescribed motion gives the lattice too
// (the twist of a forced wing), so the veins stay on the surface the solver saw.
#pragma once

#include <vector>

#include "core/aero/snapshot.hpp"
#include "core/kinematics/motion.hpp"
#include "core/model/wing_model.hpp"

namespace flapsim {

// The model's nodes at rest (z = 0 in {a}) and its beam elements, in the model's order.
WingStructure wing_structure(const WingModel& model);

// The displacement in {a} that `motion` gives each of the structure's nodes at time t, as Motion::shape
// gives it the lattice's corners, (n_nodes); empty for a rigid motion.
std::vector<Vec3> prescribed_displacement(const WingStructure& structure, const Motion& motion, double t);

}  // namespace flapsim
