// Pairing mode shapes across models: the modal assurance criterion (Allemang & Brown, Proc. 1st IMAC,
// 1982) on the nodal translations u, v, w, MAC(a, b) = (a . b)^2 / ((a . a)(b . b)), which compares models
// whatever their active dofs (a root spring adds rotations at the root); and a one-to-one assignment by it.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "core/structure/fe_model.hpp"
#include "core/structure/modal_analysis.hpp"

namespace flapsim {

// MAC of every mode of `a` (rows) against every mode of `b` (columns), (a_modes.size() x b_modes.size()).
// Both models are of the same wing (the same nodes).
Eigen::MatrixXd mac_matrix(const FeModel& a, const std::vector<Mode>& a_modes, const FeModel& b,
                           const std::vector<Mode>& b_modes);

// One-to-one pairing of rows with columns, highest MAC first: for each row the column it pairs with, or
// -1 where the best column still free has a MAC below `min_mac`. (n_rows)
std::vector<int> pair_modes(const Eigen::MatrixXd& mac, double min_mac);

}  // namespace flapsim
