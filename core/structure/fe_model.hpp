// The assembled finite-element model of a wing: sparse stiffness and mass matrices over the active dofs.
// Veins are beams (beam_element.hpp); skin elements are membranes (membrane_element.hpp) that also carry
// translational mass in every active direction, plus DKT plate bending with skin = plate. The out-of-plane
// stiffness terms carry the corrugation factors (wing-wide or by zone); clamped nodes may sit on root springs.
#pragma once

#include <string>
#include <vector>

#include <Eigen/SparseCore>

#include "core/model/wing_model.hpp"
#include "core/structure/dof_map.hpp"
#include "core/structure/structure_options.hpp"

namespace flapsim {

using SparseMatrix = Eigen::SparseMatrix<double>;

struct FeModel {
  WingModel wing;
  StructureOptions options;
  DofMap dofs;
  SparseMatrix K;  // stiffness, symmetric, both triangles stored, (n_dof x n_dof)
  SparseMatrix M;  // consistent mass, symmetric, both triangles stored, (n_dof x n_dof)
};

// What one assembly of K takes: per element the multipliers of its out-of-plane stiffness terms, per node
// a root spring, and whether the in-plane terms (EA, in-plane EI, membrane) go in. A model's own scaling
// comes from stiffness_scaling; the calibration (stiffness_parameters.hpp) assembles parts on their own.
struct StiffnessScaling {
  std::vector<TermFactors> element_factors;  // (n_elements), by StiffnessTerm
  std::vector<double> root_springs;          // (n_nodes), N m/rad on theta_x and theta_y; 0: none
  bool in_plane = true;
};

// The model's own scaling: an element's zone factor where its zone sets one, else the wing-wide factor
// (options.factor_for); the nodes' root springs. Throws InputError for a zone that does not exist, a factor
// or spring that is not positive, or a spring on a node that is not clamped.
StiffnessScaling stiffness_scaling(const WingModel& wing, const StructureOptions& options);
// K (symmetric, both triangles, n_dof x n_dof). Springs act only at clamped nodes the dof map supports.
SparseMatrix assemble_stiffness(const WingModel& wing, const DofMap& dofs, SkinModel skin,
                                const StiffnessScaling& scaling);
// M (symmetric, both triangles, n_dof x n_dof): no stiffness factor enters it.
SparseMatrix assemble_mass(const WingModel& wing, const DofMap& dofs, SkinModel skin);

// Builds K and M on the dof set of `options` with the given support.
FeModel assemble_fe_model(const WingModel& wing, const StructureOptions& options,
                          Support support = Support::Clamped);
// Builds K and M on a dof map made by the caller (extra fixed freedoms, e.g. simple supports).
FeModel assemble_fe_model(const WingModel& wing, const StructureOptions& options, DofMap dofs);

// The rigid-body motions the active dofs admit at (numerically) zero strain energy: none for a clamped
// model; 3 (translate in z, rotate about x and y) for a free model on the paper's dofs, 6 on the full set.
std::vector<RigidMotion> free_rigid_motions(const FeModel& model);

}  // namespace flapsim
