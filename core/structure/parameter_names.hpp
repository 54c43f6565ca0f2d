// Calibration parameters by name, as `flapsim calibrate --parameters` takes them (docs/structure.md,
// "Calibration"). A name is one or more items joined by '+', which then share one value:
//   ZONE          every out-of-plane term the zone's elements have: beam bending and beam torsion on its
//                 veins, plate bending on its skin with the plate skin (the paper's one factor, by region)
//   ZONE.TERM     one term of the zone: beam_bending, beam_torsion or plate_bending
//   root_springs  the root springs of every clamped node that holds one
// Factors and springs cannot share a value (their units differ).
#pragma once

#include <string>
#include <vector>

#include "core/structure/stiffness_parameters.hpp"

namespace flapsim {

struct ParameterBounds {
  double factor_lower = 10.0, factor_upper = 3000.0;  // 1/30 to 10 times Rees' 300
  double spring_lower = 1e-5, spring_upper = 1.0;     // N m/rad; a moth vein's root is about 1e-2 (4 f EI / L)
};

inline constexpr const char* kRootSpringsName = "root_springs";

// One parameter per name, with the bounds of its kind. Throws InputError "<option>: ..." for an empty
// item, an unknown zone (listing the model's) or term, root_springs on a model without springs, or an
// item named twice.
std::vector<StiffnessParameter> parameters_named(const WingModel& wing, SkinModel skin,
                                                 const std::vector<std::string>& names, const ParameterBounds& bounds,
                                                 const std::string& option);

// What a calibration fits when given no names: each zone that holds elements, and root_springs if a node
// holds a spring. Empty for a model with neither.
std::vector<std::string> default_parameter_names(const WingModel& wing);

}  // namespace flapsim
