#include "core/scene/force_history.hpp"

namespace flapsim::scene {

Plot force_history_plot(const std::vector<ForceRow>& rows) {
  PlotSeries vertical{"F_z up", {0.84f, 0.37f, 0.00f, 1.0f}, {}, {}};
  PlotSeries horizontal{"F_x aft", {0.00f, 0.45f, 0.70f, 1.0f}, {}, {}};
  for (const ForceRow& r : rows) {
    vertical.x.push_back(r.t);
    vertical.y.push_back(1e3 * r.loads.force_i.z());
    horizontal.x.push_back(r.t);
    horizontal.y.push_back(1e3 * r.loads.force_i.x());
  }
  return {"force (mN) vs t (s)", {vertical, horizontal}, std::nullopt};
}

}  // namespace flapsim::scene
