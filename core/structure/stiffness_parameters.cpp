#include "core/structure/stiffness_parameters.hpp"

#include <map>
#include <optional>

#include "core/common/errors.hpp"
#include "core/common/format.hpp"

namespace flapsim {
namespace {

class ParameterCheck {
 public:
  ParameterCheck(const WingModel& wing, const StiffnessParameter& p) : wing_(wing), p_(p) {}

  [[noreturn]] void fail(const std::string& problem) const {
    throw InputError(model_label(wing_) + ": calibration parameter '" + p_.name + "': " + problem);
  }

  // The value all of the parameter's terms or springs start from (they must agree).
  double starting_value(const StructureOptions& options) const {
    if (!(p_.lower > 0.0) || !(p_.lower <= p_.upper))
      fail("bounds must satisfy 0 < lower <= upper, got [" + format_number(p_.lower) + ", " + format_number(p_.upper) + "]");
    if (p_.zone_terms.empty() == p_.spring_nodes.empty())
      fail(p_.zone_terms.empty() ? "names no zone term and no root spring"
                                 : "mixes zone factors and root springs (they have different units)");
    std::optional<double> start;
    auto agree = [&](double value) {
      if (start && *start != value)
        fail("ties values that differ at the start (" + format_number(*start) + " and " + format_number(value) + ")");
      start = value;
    };
    for (const auto& [zone, term] : p_.zone_terms) {
      if (zone < 0 || zone >= static_cast<int>(wing_.stiffness_zones.size()))
        fail("zone " + std::to_string(zone) + " does not exist (the model has " +
             std::to_string(wing_.stiffness_zones.size()) + ")");
      agree(wing_.stiffness_zones[zone].factor(term).value_or(options.factor_for(wing_)));
    }
    for (int node : p_.spring_nodes) {
      if (node < 0 || node >= static_cast<int>(wing_.nodes.size()) || !wing_.nodes[node].root_spring)
        fail("node index " + std::to_string(node) + " holds no root spring");
      agree(*wing_.nodes[node].root_spring);
    }
    if (*start < p_.lower || *start > p_.upper)
      fail("starts at " + format_number(*start) + ", outside its bounds [" + format_number(p_.lower) + ", " + format_number(p_.upper) + "]");
    return *start;
  }

 private:
  const WingModel& wing_;
  const StiffnessParameter& p_;
};

// Which parameter owns each zone term and each spring node: -1 for none. Throws if two claim one.
struct Ownership {
  std::map<std::pair<int, StiffnessTerm>, int> terms;
  std::map<int, int> springs;

  Ownership(const WingModel& wing, const std::vector<StiffnessParameter>& parameters) {
    for (std::size_t i = 0; i < parameters.size(); ++i) {
      const ParameterCheck check(wing, parameters[i]);
      for (const auto& key : parameters[i].zone_terms)
        if (!terms.emplace(key, static_cast<int>(i)).second)
          check.fail(std::string(stiffness_term_name(key.second)) + " of zone '" +
                     wing.stiffness_zones.at(key.first).name + "' is already fitted by parameter '" +
                     parameters[terms[key]].name + "'");
      for (int node : parameters[i].spring_nodes)
        if (!springs.emplace(node, static_cast<int>(i)).second)
          check.fail("the root spring of node " + std::to_string(wing.nodes.at(node).id) +
                     " is already fitted by parameter '" + parameters[springs[node]].name + "'");
    }
  }

  int term_owner(int zone, StiffnessTerm term) const {
    const auto it = terms.find({zone, term});
    return it == terms.end() ? -1 : it->second;
  }
  int spring_owner(int node) const {
    const auto it = springs.find(node);
    return it == springs.end() ? -1 : it->second;
  }
};

// The scaling of parameter `only`'s terms and springs at unit value (in-plane terms left out), or, for
// only = -1, of everything no parameter owns, at the model's own values (in-plane terms included).
StiffnessScaling part_scaling(const WingModel& wing, const StiffnessScaling& own, const Ownership& owners, int only) {
  StiffnessScaling part = own;
  part.in_plane = only < 0;
  for (std::size_t e = 0; e < wing.elements.size(); ++e) {
    for (StiffnessTerm term : kAllStiffnessTerms) {
      const int owner = wing.elements[e].zone < 0 ? -1 : owners.term_owner(wing.elements[e].zone, term);
      double& factor = part.element_factors[e][static_cast<int>(term)];
      factor = only < 0 ? (owner < 0 ? factor : 0.0) : (owner == only ? 1.0 : 0.0);
    }
  }
  for (std::size_t n = 0; n < wing.nodes.size(); ++n) {
    const int owner = owners.spring_owner(static_cast<int>(n));
    double& spring = part.root_springs[n];
    spring = only < 0 ? (owner < 0 ? spring : 0.0) : (owner == only ? 1.0 : 0.0);
  }
  return part;
}

Eigen::VectorXd starting_values(const WingModel& wing, const StructureOptions& options,
                                const std::vector<StiffnessParameter>& parameters) {
  Eigen::VectorXd start(static_cast<Eigen::Index>(parameters.size()));
  for (std::size_t i = 0; i < parameters.size(); ++i)
    start[static_cast<Eigen::Index>(i)] = ParameterCheck(wing, parameters[i]).starting_value(options);
  return start;
}

// K_0 (everything no parameter owns) with M and the dofs.
FeModel unparametrised_model(const WingModel& wing, const StructureOptions& options,
                             const std::vector<StiffnessParameter>& parameters) {
  DofMap dofs(wing, options.dofs);
  const StiffnessScaling rest = part_scaling(wing, stiffness_scaling(wing, options), Ownership(wing, parameters), -1);
  SparseMatrix K0 = assemble_stiffness(wing, dofs, options.skin_for(wing), rest);
  SparseMatrix M = assemble_mass(wing, dofs, options.skin_for(wing));
  return {wing, options, std::move(dofs), std::move(K0), std::move(M)};
}

std::vector<SparseMatrix> stiffness_derivatives(const FeModel& base, const std::vector<StiffnessParameter>& parameters) {
  const Ownership owners(base.wing, parameters);
  const StiffnessScaling own = stiffness_scaling(base.wing, base.options);
  std::vector<SparseMatrix> derivatives;
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    derivatives.push_back(assemble_stiffness(base.wing, base.dofs, base.options.skin_for(base.wing),
                                             part_scaling(base.wing, own, owners, static_cast<int>(i))));
    if (derivatives.back().norm() == 0.0)
      ParameterCheck(base.wing, parameters[i])
          .fail("scales no stiffness of this model (no element of its zones has the term, or the skin is not a plate)");
  }
  return derivatives;
}

}  // namespace

StiffnessParameter tied_zone_factor(const WingModel& wing, SkinModel skin, std::string name,
                                    const std::vector<int>& zones, double lower, double upper) {
  StiffnessParameter parameter{std::move(name), {}, {}, lower, upper};
  for (int zone : zones) {
    bool beams = false, skins = false;
    for (const auto& e : wing.elements) {
      if (e.zone != zone) continue;
      beams = beams || e.is_beam();
      skins = skins || !e.is_beam();
    }
    if (beams) parameter.zone_terms.insert(parameter.zone_terms.end(), {{zone, StiffnessTerm::BeamBending}, {zone, StiffnessTerm::BeamTorsion}});
    if (skins && skin == SkinModel::Plate) parameter.zone_terms.push_back({zone, StiffnessTerm::PlateBending});
  }
  return parameter;
}

StiffnessParameter root_spring_parameter(const WingModel& wing, double lower, double upper) {
  StiffnessParameter parameter{"root springs", {}, {}, lower, upper};
  for (std::size_t n = 0; n < wing.nodes.size(); ++n)
    if (wing.nodes[n].clamped && wing.nodes[n].root_spring) parameter.spring_nodes.push_back(static_cast<int>(n));
  return parameter;
}

StiffnessParametrisation::StiffnessParametrisation(const WingModel& wing, const StructureOptions& options,
                                                   std::vector<StiffnessParameter> parameters)
    : parameters_(std::move(parameters)),
      initial_(starting_values(wing, options, parameters_)),
      base_(unparametrised_model(wing, options, parameters_)),
      derivatives_(stiffness_derivatives(base_, parameters_)) {}

Eigen::VectorXd StiffnessParametrisation::lower() const {
  Eigen::VectorXd v(size());
  for (int i = 0; i < size(); ++i) v[i] = parameters_[i].lower;
  return v;
}

Eigen::VectorXd StiffnessParametrisation::upper() const {
  Eigen::VectorXd v(size());
  for (int i = 0; i < size(); ++i) v[i] = parameters_[i].upper;
  return v;
}

WingModel StiffnessParametrisation::wing_at(const Eigen::VectorXd& p) const {
  WingModel wing = base_.wing;
  for (int i = 0; i < size(); ++i) {
    for (const auto& [zone, term] : parameters_[i].zone_terms) wing.stiffness_zones[zone].factor(term) = p[i];
    for (int node : parameters_[i].spring_nodes) wing.nodes[node].root_spring = p[i];
  }
  return wing;
}

FeModel StiffnessParametrisation::model_at(const Eigen::VectorXd& p) const {
  SparseMatrix K = base_.K;
  for (int i = 0; i < size(); ++i) K += p[i] * derivatives_[i];
  return {wing_at(p), base_.options, base_.dofs, std::move(K), base_.M};
}

Eigen::MatrixXd StiffnessParametrisation::eigenvalue_sensitivities(const std::vector<Mode>& modes) const {
  Eigen::MatrixXd s(static_cast<Eigen::Index>(modes.size()), size());
  for (std::size_t k = 0; k < modes.size(); ++k)
    for (int i = 0; i < size(); ++i) s(static_cast<Eigen::Index>(k), i) = modes[k].shape.dot(derivatives_[i] * modes[k].shape);
  return s;
}

}  // namespace flapsim
