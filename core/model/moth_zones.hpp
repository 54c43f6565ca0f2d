// Stiffness zones of the shipped Manduca sexta model (assets/moth), defined here until the model files
// carry zones (docs/structure.md, "The moth's zones"). Each zoning partitions the wing: every element is
// in exactly one of its zones. A wing takes one zoning at a time (zones may not overlap).
#pragma once

#include <vector>

#include "core/model/zone_definitions.hpp"

namespace flapsim {

// By the venation of assets/moth/README.md, in this order, all factors unset (the wing-wide factor):
//   leading-edge veins  C, Sc, R (the stout type-1 veins, Table 2), elements 1-13;
//   forewing veins      R1, Rs, R5, the M stem and branches, the discocellular, the CuA stem and branches, 14-40;
//   anal vein           the forewing's 1A+2A, 41-44, on which the hindwing's veins branch (the wings' junction);
//   hindwing veins      every "HW" vein, 45-60;
//   forewing field      skin elements with no node on a hindwing vein (other than the anal vein's), 60 elements;
//   hindwing field      the other 17 skin elements.
std::vector<ZoneDefinition> moth_venation_zones();

// Along the span: "inner third", "middle third", "outer third", each the veins and skin whose centroid y
// lies in that third of the span (the hindwing falls in the inner third), for a stiffness that varies from
// the base to the tip (Combes & Daniel, J. Exp. Biol. 206, 2003).
std::vector<ZoneDefinition> moth_span_zones(const WingModel& moth);

}  // namespace flapsim
