// Named parts of one lattice: regions whose loads are reported apart while the lattice flies as one surface
// (the moth's fore and hind wings, which beat as one coupled plate).
#pragma once

#include <span>
#include <string>
#include <vector>

#include "core/geometry/lattice.hpp"
#include "core/geometry/planform.hpp"

namespace flapsim {

struct WingParts {
  std::vector<std::string> names;  // (n_parts)
  std::vector<int> of_panel;       // (n_chord x n_span): the index into names of each panel's part

  bool empty() const { return names.empty(); }
};

// The part of each panel: the one of `outlines` (in the lattice's x-y plane, {a} at rest) that holds the
// panel's centre, the mean of its four corners. Throws InputError (naming `where` and the panel) when none
// or more than one does.
WingParts lattice_parts(const Lattice& lattice, std::vector<std::string> names, std::span<const Planform> outlines,
                        const std::string& where);

}  // namespace flapsim
