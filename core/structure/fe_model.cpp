#include "core/structure/fe_model.hpp"

#include <algorithm>
#include <vector>

#include "core/common/errors.hpp"
#include "core/common/format.hpp"
#include "core/structure/beam_element.hpp"
#include "core/structure/membrane_element.hpp"
#include "core/structure/plate_element.hpp"

namespace flapsim {
namespace {

using Triplets = std::vector<Eigen::Triplet<double>>;

// Active indices of the listed freedoms of each element node, node-major, (n_nodes * n_freedoms).
std::vector<int> element_dofs(const DofMap& dofs, const StructElement& e, std::initializer_list<Dof> freedoms) {
  std::vector<int> index;
  for (int k = 0; k < e.node_count(); ++k)
    for (Dof d : freedoms) index.push_back(dofs.index(e.nodes[k], d));
  return index;
}

std::vector<int> all_element_dofs(const DofMap& dofs, const StructElement& e) {
  return element_dofs(dofs, e, {Dof::U, Dof::V, Dof::W, Dof::ThetaX, Dof::ThetaY, Dof::ThetaZ});
}

template <typename Matrix>
void scatter(Triplets& out, const std::vector<int>& index, const Matrix& m) {
  for (int i = 0; i < static_cast<int>(index.size()); ++i) {
    if (index[i] < 0) continue;
    for (int j = 0; j < static_cast<int>(index.size()); ++j)
      if (index[j] >= 0 && m(i, j) != 0.0) out.emplace_back(index[i], index[j], m(i, j));
  }
}

// Entries of a matrix over the active dofs of all elements: at most (active dofs of the element)^2 each.
std::size_t triplet_bound(const WingModel& wing, const DofMap& dofs) {
  std::size_t bound = 0;
  for (const auto& e : wing.elements) {
    const auto index = all_element_dofs(dofs, e);
    const auto active = static_cast<std::size_t>(std::count_if(index.begin(), index.end(), [](int i) { return i >= 0; }));
    bound += active * active;
  }
  return bound;
}

SparseMatrix from_triplets(const Triplets& t, int n) {
  SparseMatrix m(n, n);
  m.setFromTriplets(t.begin(), t.end());
  return m;
}

SkinPatch skin_patch(const WingModel& wing, const StructElement& e) {
  SkinPatch patch;
  patch.corners = e.node_count();
  for (int k = 0; k < patch.corners; ++k) patch.xy[k] = wing.nodes[e.nodes[k]].xy;
  patch.thickness = [&section = wing.skin_sections[e.section], span = wing.span()](double y) {
    return section.thickness(y, span);
  };
  return patch;
}

BeamRigidity rigidity_of(const WingModel& wing, const StructElement& e, const TermFactors& factors) {
  const BeamSection& section = wing.beam_sections[e.section];
  return beam_rigidity(section, wing.materials[section.material],
                       factors[static_cast<int>(StiffnessTerm::BeamBending)],
                       factors[static_cast<int>(StiffnessTerm::BeamTorsion)]);
}

void add_beam_stiffness(Triplets& k, const WingModel& wing, const DofMap& dofs, const StructElement& e,
                        const TermFactors& factors, bool in_plane) {
  BeamRigidity rigidity = rigidity_of(wing, e, factors);
  if (!in_plane) rigidity.EA = rigidity.EI_in_plane = 0.0;
  scatter(k, all_element_dofs(dofs, e), beam_stiffness(wing.nodes[e.nodes[0]].xy, wing.nodes[e.nodes[1]].xy, rigidity));
}

void add_skin_stiffness(Triplets& k, const WingModel& wing, const DofMap& dofs, const StructElement& e,
                        SkinModel skin, double plate_factor, bool in_plane) {
  const SkinSection& section = wing.skin_sections[e.section];
  const SkinPatch patch = skin_patch(wing, e);
  const Mat3 Q = plane_stress_matrix(wing.materials[section.material], section.fibre_angle);
  if (in_plane) scatter(k, element_dofs(dofs, e, {Dof::U, Dof::V}), membrane_stiffness(patch, Q));
  if (skin == SkinModel::Plate && plate_factor != 0.0)
    scatter(k, element_dofs(dofs, e, {Dof::W, Dof::ThetaX, Dof::ThetaY}), plate_stiffness(patch, Q, plate_factor));
}

void add_beam_mass(Triplets& m, const WingModel& wing, const DofMap& dofs, const StructElement& e) {
  const BeamRigidity rigidity = rigidity_of(wing, e, {1.0, 1.0, 1.0});  // the mass terms take no factor
  scatter(m, all_element_dofs(dofs, e), beam_mass(wing.nodes[e.nodes[0]].xy, wing.nodes[e.nodes[1]].xy, rigidity));
}

void add_skin_mass(Triplets& m, const WingModel& wing, const DofMap& dofs, const StructElement& e, SkinModel skin) {
  const SkinPatch patch = skin_patch(wing, e);
  const double density = wing.materials[wing.skin_sections[e.section].material].density;
  const Eigen::MatrixXd mass = skin_mass(patch, density);
  for (Dof d : {Dof::U, Dof::V, Dof::W}) scatter(m, element_dofs(dofs, e, {d}), mass);
  if (skin != SkinModel::Plate) return;
  const Eigen::MatrixXd rotary = plate_rotary_inertia(patch, density).asDiagonal();
  for (Dof d : {Dof::ThetaX, Dof::ThetaY}) scatter(m, element_dofs(dofs, e, {d}), rotary);
}

}  // namespace

StiffnessScaling stiffness_scaling(const WingModel& wing, const StructureOptions& options) {
  const std::string where = model_label(wing);
  const double wing_wide = options.factor_for(wing);
  StiffnessScaling scaling;
  scaling.element_factors.assign(wing.elements.size(), {wing_wide, wing_wide, wing_wide});
  for (std::size_t k = 0; k < wing.elements.size(); ++k) {
    const StructElement& e = wing.elements[k];
    if (e.zone < 0) continue;
    if (e.zone >= static_cast<int>(wing.stiffness_zones.size()))
      throw InputError(where, e.source_line, "element " + std::to_string(e.id) + " names stiffness zone " +
                                                 std::to_string(e.zone) + ", but the model has " +
                                                 std::to_string(wing.stiffness_zones.size()) + " zones");
    const StiffnessZone& zone = wing.stiffness_zones[e.zone];
    for (StiffnessTerm term : kAllStiffnessTerms) {
      const auto& factor = zone.factor(term);
      if (!factor) continue;
      if (!(*factor > 0.0))
        throw InputError(where, 0, "stiffness zone '" + zone.name + "': " + stiffness_term_name(term) +
                                       " factor must be positive, got " + format_number(*factor));
      scaling.element_factors[k][static_cast<int>(term)] = *factor;
    }
  }
  scaling.root_springs.assign(wing.nodes.size(), 0.0);
  for (std::size_t n = 0; n < wing.nodes.size(); ++n) {
    const StructNode& node = wing.nodes[n];
    if (!node.root_spring) continue;
    if (!node.clamped)
      throw InputError(where, node.source_line, "node " + std::to_string(node.id) +
                                                    " has a root spring but is not clamped (springs hold root nodes)");
    if (!(*node.root_spring > 0.0))
      throw InputError(where, node.source_line, "node " + std::to_string(node.id) +
                                                    ": root spring must be positive, got " +
                                                    format_number(*node.root_spring) + " N m/rad");
    scaling.root_springs[n] = *node.root_spring;
  }
  return scaling;
}

SparseMatrix assemble_stiffness(const WingModel& wing, const DofMap& dofs, SkinModel skin,
                                const StiffnessScaling& scaling) {
  Triplets k;
  k.reserve(triplet_bound(wing, dofs) + 2 * wing.nodes.size());
  for (std::size_t i = 0; i < wing.elements.size(); ++i) {
    const StructElement& e = wing.elements[i];
    const TermFactors& factors = scaling.element_factors[i];
    if (e.is_beam())
      add_beam_stiffness(k, wing, dofs, e, factors, scaling.in_plane);
    else
      add_skin_stiffness(k, wing, dofs, e, skin, factors[static_cast<int>(StiffnessTerm::PlateBending)],
                         scaling.in_plane);
  }
  for (int n = 0; n < dofs.node_count(); ++n) {
    const double spring = scaling.root_springs[n];
    if (spring == 0.0 || !wing.nodes[n].clamped || !dofs.supported(n)) continue;
    for (Dof d : {Dof::ThetaX, Dof::ThetaY})
      if (const int i = dofs.index(n, d); i >= 0) k.emplace_back(i, i, spring);
  }
  return from_triplets(k, dofs.size());
}

SparseMatrix assemble_mass(const WingModel& wing, const DofMap& dofs, SkinModel skin) {
  Triplets m;
  m.reserve(triplet_bound(wing, dofs));
  for (const auto& e : wing.elements) {
    if (e.is_beam())
      add_beam_mass(m, wing, dofs, e);
    else
      add_skin_mass(m, wing, dofs, e, skin);
  }
  return from_triplets(m, dofs.size());
}

FeModel assemble_fe_model(const WingModel& wing, const StructureOptions& options, Support support) {
  return assemble_fe_model(wing, options, DofMap(wing, options.dofs, support));
}

FeModel assemble_fe_model(const WingModel& wing, const StructureOptions& options, DofMap dofs) {
  SparseMatrix K = assemble_stiffness(wing, dofs, options.skin_for(wing), stiffness_scaling(wing, options));
  SparseMatrix M = assemble_mass(wing, dofs, options.skin_for(wing));
  return {wing, options, std::move(dofs), std::move(K), std::move(M)};
}

std::vector<RigidMotion> free_rigid_motions(const FeModel& fe) {
  std::vector<RigidMotion> motions;
  const Eigen::VectorXd diagonal = fe.K.diagonal();
  for (RigidMotion motion : kRigidMotions) {
    const Eigen::VectorXd r = fe.dofs.gather(rigid_motion_field(fe.wing, motion));
    const double scale = diagonal.dot(r.cwiseAbs2());  // energy scale of r if its entries were uncoupled
    if (scale > 0 && r.dot(fe.K * r) <= 1e-9 * scale) motions.push_back(motion);
  }
  return motions;
}

}  // namespace flapsim
