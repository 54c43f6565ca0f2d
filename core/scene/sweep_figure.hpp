// sweep.png of `flapsim sweep` (docs/sweeps.md): chosen output columns of sweep.csv against the sweep's
// first varied key, one stacked plot per column sharing that x axis, a line per set of values of the other
// varied keys (the one line of a single-key sweep), coloured along viridis.
#pragma once

#include <string>
#include <vector>

#include "core/output/sweep_table.hpp"
#include "core/scene/plot_figure.hpp"

namespace flapsim::scene {

// From the finished cases' rows of status "ok" (the others are left out). `keys` are the varied keys
// (rows' values in that order), `columns` names of sweep_output_columns(). Throws InputError when the
// first key's values are not numbers, or no line has two points with finite values of every column.
// `extrapolated` (a refine sweep's Richardson row, richardson_rows) adds to each plot where it has a value
// a dashed level line at that value, "Richardson extrapolation".
PlotFigure sweep_figure(const std::string& title, const std::vector<std::string>& keys,
                        const std::vector<SweepRow>& rows, const std::vector<std::string>& columns,
                        const SweepRow* extrapolated = nullptr);

}  // namespace flapsim::scene
