// The aerodynamic force over a wing beat, after the paper's Figs. 6-8: stacked plots of the vertical and
// horizontal components, the magnitude and the direction against t/T, one line per run (forced, free,
// no wake), the downstroke shaded. Components and direction as in wing_beat.csv (docs/outputs.md):
// vertical = +z_i, horizontal = +x_i (aft, drag; thrust is negative), direction from forward horizontal
// (-x_i) towards vertical (+z_i).
#pragma once

#include <string>
#include <vector>

#include "core/io/csv_table.hpp"
#include "core/scene/plot_figure.hpp"

namespace flapsim::scene {

// One run's force over one wing beat.
struct ForceHistory {
  std::string name;                   // legend text: "forced", "free", "no wake", or the case's name
  std::vector<double> t_over_T;       // time since the beat began over the period, (n)
  std::vector<double> vertical;       // N, (n)
  std::vector<double> horizontal;     // N, (n)
  std::vector<double> magnitude;      // N, (n)
  std::vector<double> direction_deg;  // (n)
  std::vector<AxisRange> downstroke;  // spans of t/T
};

// The last wing beat of a run's wing_beat.csv (columns t, stroke, F_vertical, F_horizontal, F_magnitude,
// F_direction_deg; docs/outputs.md): the rows with t >= t_last - period, t/T counted from the first of
// them; the downstroke spans run from a "down" row to the row after the last "down" row of its run.
// Throws InputError naming the file for a missing column, a bad value or fewer than 2 rows in the beat.
ForceHistory last_wing_beat(const CsvTable& wing_beat, const std::string& name, double period_s);

// The four stacked plots (forces in mN); the first run's downstroke is shaded. The direction is unwrapped
// (no 360° jumps) and left out where |F| is below 10 % of the run's peak, where a vanishing force's
// direction means nothing: each piece is a series of the run's name (the legend shows it once). A run
// without rows is refused when the figure is drawn (check_plot_figure).
PlotFigure forces_plot(const std::string& title, const std::vector<ForceHistory>& runs);

}  // namespace flapsim::scene
