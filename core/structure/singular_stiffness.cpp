#include "core/structure/singular_stiffness.hpp"

#include <algorithm>
#include <numeric>
#include <vector>

#include "core/common/errors.hpp"
#include "core/model/vein_network.hpp"

namespace flapsim {
namespace {

std::string join(const std::vector<std::string>& items, const std::string& last_separator) {
  std::string out;
  for (std::size_t k = 0; k < items.size(); ++k) {
    if (k > 0) out += (k + 1 == items.size()) ? last_separator : ", ";
    out += items[k];
  }
  return out;
}

std::string node_list(const WingModel& wing, const std::vector<int>& nodes) {
  constexpr std::size_t kShown = 8;
  std::vector<std::string> ids;
  for (std::size_t k = 0; k < std::min(nodes.size(), kShown); ++k) ids.push_back(std::to_string(wing.nodes[nodes[k]].id));
  std::string out = (nodes.size() == 1 ? "node " : "nodes ") + join(ids, ", ");
  if (nodes.size() > kShown) out += " and " + std::to_string(nodes.size() - kShown) + " more";
  return out;
}

// Nodes of element-connected groups that hold no support (union-find over the elements).
std::vector<int> nodes_not_connected_to_support(const WingModel& wing, const DofMap& dofs) {
  std::vector<int> parent(wing.nodes.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](int n) {
    while (parent[n] != n) n = parent[n] = parent[parent[n]];
    return n;
  };
  for (const auto& e : wing.elements)
    for (int k = 1; k < e.node_count(); ++k) parent[root(e.nodes[k])] = root(e.nodes[0]);
  std::vector<bool> anchored(wing.nodes.size(), false);
  for (std::size_t n = 0; n < wing.nodes.size(); ++n)
    if (dofs.supported(static_cast<int>(n))) anchored[root(static_cast<int>(n))] = true;
  std::vector<int> loose;
  for (std::size_t n = 0; n < wing.nodes.size(); ++n)
    if (!anchored[root(static_cast<int>(n))]) loose.push_back(static_cast<int>(n));
  return loose;
}

// "no stiffness in w at nodes 12, 13": the first freedom kind found without any diagonal stiffness.
std::string unstiffened_freedoms(const FeModel& fe) {
  for (int d = 0; d < kNodeDofs; ++d) {
    std::vector<int> nodes;
    for (int k = 0; k < fe.dofs.size(); ++k)
      if (static_cast<int>(fe.dofs.dof_of(k)) == d && fe.K.coeff(k, k) == 0.0) nodes.push_back(fe.dofs.node_of(k));
    if (nodes.empty()) continue;
    return std::string("no stiffness in ") + dof_name(static_cast<Dof>(d)) + " at " + node_list(fe.wing, nodes);
  }
  return "";
}

// The membrane skin carries no out-of-plane stiffness, so only veins (beams) hold a node out of plane: every
// free node must lie on a vein and every vein network must reach a clamped node. Throws naming the first
// node or beam that does not, at its line of the model's files if it was read from them.
void require_veins_hold_membrane(const WingModel& wing) {
  const std::string remedy = " (use the plate skin: skin = \"plate\" in [structure] or the model, or --skin plate)";
  if (const auto off = free_nodes_off_veins(wing); !off.empty()) {
    const StructNode& n = wing.nodes[off.front()];
    if (wing.files.nodes.empty())
      throw InputError(model_label(wing), 0, "free " + node_list(wing, off) + (off.size() == 1 ? " lies" : " lie") +
                                                 " on no vein (beam element): the membrane skin gives no " +
                                                 "out-of-plane stiffness" + remedy);
    throw InputError(wing.files.nodes.string(), n.source_line,
                     "free node " + std::to_string(n.id) +
                         " lies on no vein (beam element): the membrane skin gives it no out-of-plane stiffness" + remedy);
  }
  if (const auto detached = beams_detached_from_root(wing); !detached.empty()) {
    const StructElement& e = wing.elements[detached.front()];
    const std::string problem = "beam " + std::to_string(e.id) +
                                " belongs to a vein network that reaches no clamped node, and the membrane skin " +
                                "does not hold it out of plane" + remedy;
    if (wing.files.elements.empty()) throw InputError(model_label(wing), 0, problem);
    throw InputError(wing.files.elements.string(), e.source_line, problem);
  }
}

}  // namespace

void require_supported(const FeModel& fe) {
  const std::string where = model_label(fe.wing);
  const std::string singular = "stiffness matrix is singular: ";
  bool any_support = false;
  for (int n = 0; n < fe.dofs.node_count(); ++n) any_support = any_support || fe.dofs.supported(n);
  const auto loose = nodes_not_connected_to_support(fe.wing, fe.dofs);
  const auto not_connected = [&] {
    return InputError(where, 0, singular + node_list(fe.wing, loose) + (loose.size() == 1 ? " is" : " are") +
                                    " not connected to the clamped root by any element");
  };
  // Before the rigid motions: on a membrane a vein network off the root moves rigidly, and naming the vein
  // (and its line in the model's files) says more.
  if (any_support && !loose.empty()) throw not_connected();
  if (any_support && fe.options.skin_for(fe.wing) == SkinModel::Membrane) require_veins_hold_membrane(fe.wing);
  if (const auto free = free_rigid_motions(fe); !free.empty()) {
    std::vector<std::string> motions;
    for (RigidMotion motion : free) motions.push_back(rigid_motion_name(motion));
    throw InputError(where, 0, singular + "the model can " + join(motions, " and ") +
                                   (any_support ? "" : " (no clamped node?)"));
  }
  if (!loose.empty()) throw not_connected();
  if (const std::string reason = unstiffened_freedoms(fe); !reason.empty())
    throw InputError(where, 0, singular + reason);
}

void throw_singular_stiffness(const FeModel& fe) {
  require_supported(fe);
  throw NumericalError(model_label(fe.wing) + ": stiffness matrix is not positive definite (a mechanism, or a "
                                               "non-positive section constant or thickness)");
}

}  // namespace flapsim
