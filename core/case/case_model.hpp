// What a validated CaseSpec becomes before a run: the planform and lattice of the right wing (the left wing
// of a symmetric pair is its mirror image, y -> -y) and the prescribed motion; with [[wing]] tables, the
// same for every wing, each lattice and motion placed at its root (a side = "left" wing mirrored). A sectioned wing's planform
// is its sections' outline (the reference area) and its lattice lies on its mean surface.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/aero/aero_config.hpp"
#include "core/case/case_spec.hpp"
#include "core/geometry/lattice.hpp"
#include "core/geometry/planform.hpp"
#include "core/kinematics/motion.hpp"

namespace flapsim {

struct CaseModel {
  std::string name = "right";            // of the (first) wing
  Planform planform;                     // the (first) right wing in {a}
  Lattice lattice;                       // on `planform`, panels per wing
  std::shared_ptr<const Motion> motion;  // of the (first) right wing, placed at its root
  int wings = 1;                         // 2 for a symmetric pair
  bool first_mirrored = false;           // the first wing is a side = "left" wing (AeroWing::mirrored)
  WingParts first_parts;                 // of the first wing (AeroWing::parts)
  std::vector<AeroWing> more_wings;      // the case's other [[wing]] tables, placed at their roots
  double more_area = 0;                  // their planform area, mirror images included, m^2

  double reference_area() const { return wings * planform.area() + more_area; }  // S of the coefficients, m^2
  std::vector<AeroWing> aero_wings() const;  // every wing for the solver, the first first
};

// Throws InputError for what only shows once the geometry is built (a wing model that does not load, a
// panel of zero area, a bad twist profile).
CaseModel build_case_model(const CaseSpec& spec);

}  // namespace flapsim
