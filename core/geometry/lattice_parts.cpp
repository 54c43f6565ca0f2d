#include "core/geometry/lattice_parts.hpp"

#include "core/common/errors.hpp"

namespace flapsim {

WingParts lattice_parts(const Lattice& lattice, std::vector<std::string> names, std::span<const Planform> outlines,
                        const std::string& where) {
  WingParts parts{std::move(names), std::vector<int>(lattice.panels(), -1)};
  const auto& c = lattice.corners;
  for (int i = 0; i < lattice.n_chord; ++i)
    for (int j = 0; j < lattice.n_span; ++j) {
      const Vec3 centre =
          0.25 * (c[lattice.node(i, j)] + c[lattice.node(i + 1, j)] + c[lattice.node(i, j + 1)] + c[lattice.node(i + 1, j + 1)]);
      const int q = lattice.panel(i, j);
      for (std::size_t k = 0; k < outlines.size(); ++k) {
        if (!outlines[k].contains(Vec2(centre.x(), centre.y()))) continue;
        if (parts.of_panel[q] >= 0)
          throw InputError(where, 0, panel_label(lattice, q) + " lies in both '" + parts.names[parts.of_panel[q]] +
                                         "' and '" + parts.names[k] + "'; expected parts that do not overlap");
        parts.of_panel[q] = static_cast<int>(k);
      }
      if (parts.of_panel[q] < 0)
        throw InputError(where, 0, panel_label(lattice, q) + " lies in none of the parts; expected parts that cover the wing");
    }
  return parts;
}

}  // namespace flapsim
