#include "core/model/stiffness_zones.hpp"

namespace flapsim {

const char* stiffness_term_name(StiffnessTerm term) {
  static constexpr std::array<const char*, kStiffnessTerms> names{"beam bending", "beam torsion", "plate bending"};
  return names[static_cast<int>(term)];
}

}  // namespace flapsim
