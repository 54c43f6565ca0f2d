// What a validated CaseSpec becomes before a run: the planform and lattice of the right wing (the left wing
// of a symmetric pair is its mirror image, y -> -y) and the prescribed motion. A sectioned wing's planform
// is its sections' outline (the reference area) and its lattice lies on its mean surface.
#pragma once

#include <memory>

#include "core/case/case_spec.hpp"
#include "core/geometry/lattice.hpp"
#include "core/geometry/planform.hpp"
#include "core/kinematics/motion.hpp"

namespace flapsim {

struct CaseModel {
  Planform planform;                     // the right wing in {a}
  Lattice lattice;                       // on `planform`, panels per wing
  std::shared_ptr<const Motion> motion;  // of the right wing
  int wings = 1;

  double reference_area() const { return wings * planform.area(); }  // S of the coefficients, m^2
};

// Throws InputError for what only shows once the geometry is built (a wing model that does not load, a
// panel of zero area, a bad twist profile).
CaseModel build_case_model(const CaseSpec& spec);

}  // namespace flapsim
