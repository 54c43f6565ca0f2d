// Corrugation by region (Smith 1996's future work 3): a zone is a named set of elements (veins and/or skin)
// whose out-of-plane stiffness terms carry their own factors instead of the wing-wide corrugation factor.
// Elements name their zone (StructElement::zone), so zones cannot overlap. docs/structure.md.
#pragma once

#include <array>
#include <optional>
#include <string>

#include "core/common/enum_names.hpp"

namespace flapsim {

// The three stiffness terms against out-of-plane deflection that a corrugation factor multiplies.
enum class StiffnessTerm {
  BeamBending,   // vein EI about its in-plane axis (the bending that deflects w)
  BeamTorsion,   // vein GJ
  PlateBending,  // skin D = t^3/12 Q (skin = plate only)
};
inline constexpr int kStiffnessTerms = 3;
inline constexpr std::array<StiffnessTerm, kStiffnessTerms> kAllStiffnessTerms{
    StiffnessTerm::BeamBending, StiffnessTerm::BeamTorsion, StiffnessTerm::PlateBending};
const char* stiffness_term_name(StiffnessTerm term);  // "beam bending", "beam torsion", "plate bending"
// The terms' names in files and on the command line; a zone's factor of a term is the key <name>_factor.
inline constexpr EnumNames<StiffnessTerm, kStiffnessTerms> kStiffnessTermNames{{{"beam_bending", StiffnessTerm::BeamBending},
                                                                                {"beam_torsion", StiffnessTerm::BeamTorsion},
                                                                                {"plate_bending", StiffnessTerm::PlateBending}}};

// Multipliers of the three terms, indexed by StiffnessTerm.
using TermFactors = std::array<double, kStiffnessTerms>;

struct StiffnessZone {
  std::string name;
  std::array<std::optional<double>, kStiffnessTerms> factors{};  // by StiffnessTerm; unset: the wing-wide factor

  std::optional<double>& factor(StiffnessTerm term) { return factors[static_cast<int>(term)]; }
  const std::optional<double>& factor(StiffnessTerm term) const { return factors[static_cast<int>(term)]; }
};

}  // namespace flapsim
