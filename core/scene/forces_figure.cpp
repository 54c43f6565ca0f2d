#include "core/scene/forces_figure.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/common/errors.hpp"

namespace flapsim::scene {
namespace {

constexpr double kDirectionFloor = 0.1;  // of the peak |F|: below it the direction is not drawn

// Run k's line: Okabe & Ito colours, and a style that tells the runs apart without colour.
struct RunStyle {
  Colour colour;
  LineStyle line;
};
constexpr std::array<RunStyle, 4> kRunStyles = {{{{0.84f, 0.37f, 0.00f, 1.0f}, LineStyle::Solid},
                                                 {{0.00f, 0.45f, 0.70f, 1.0f}, LineStyle::Dashed},
                                                 {{0.00f, 0.62f, 0.45f, 1.0f}, LineStyle::Dotted},
                                                 {{0.80f, 0.47f, 0.65f, 1.0f}, LineStyle::Solid}}};

std::vector<double> scaled(const std::vector<double>& v, double factor) {
  std::vector<double> out(v);
  for (double& x : out) x *= factor;
  return out;
}

// The run's direction as lines: unwrapped (each step the smaller turn, so the angle does not jump by 360°
// where it passes ±180°) and broken where |F| is below kDirectionFloor of its peak over the beat, where the
// direction of a vanishing force means nothing. A piece of one point is left out; a run with no piece of
// two is drawn unbroken.
std::vector<LineSeries> direction_lines(const ForceHistory& run, const RunStyle& style) {
  const double peak = *std::max_element(run.magnitude.begin(), run.magnitude.end());
  std::vector<LineSeries> pieces;
  auto unwrapped_into = [&](LineSeries& piece, std::size_t k) {
    double angle = run.direction_deg[k];
    if (!piece.y.empty()) angle = piece.y.back() + std::remainder(angle - piece.y.back(), 360.0);
    piece.x.push_back(run.t_over_T[k]);
    piece.y.push_back(angle);
  };
  LineSeries piece{run.name, {}, {}, style.colour, style.line};
  auto close_piece = [&] {
    if (piece.x.size() >= 2) pieces.push_back(piece);
    piece.x.clear(), piece.y.clear();
  };
  for (std::size_t k = 0; k < run.t_over_T.size(); ++k) {
    if (run.magnitude[k] < kDirectionFloor * peak) close_piece();
    else unwrapped_into(piece, k);
  }
  close_piece();
  if (pieces.empty()) {
    for (std::size_t k = 0; k < run.t_over_T.size(); ++k) unwrapped_into(piece, k);
    pieces.push_back(piece);
  }
  return pieces;
}

}  // namespace

ForceHistory last_wing_beat(const CsvTable& table, const std::string& name, double period_s) {
  table.require_columns({"t", "stroke", "F_vertical", "F_horizontal", "F_magnitude", "F_direction_deg"});
  if (table.rows() == 0) throw InputError(table.name() + ": no rows, so no wing beat to draw");
  const double t_last = table.number(table.rows() - 1, "t");
  const double t_first = t_last - period_s * (1 + 1e-9);
  ForceHistory h{name, {}, {}, {}, {}, {}, {}};
  bool in_downstroke = false;
  double beat_start = 0;
  for (std::size_t r = 0; r < table.rows(); ++r) {
    const double t = table.number(r, "t");
    if (t < t_first) continue;
    if (h.t_over_T.empty()) beat_start = t;
    const double s = (t - beat_start) / period_s;
    const std::string& stroke = table.text(r, "stroke");
    if (stroke != "down" && stroke != "up")
      throw InputError(table.name(), table.line(r), "column 'stroke': expected down or up, got '" + stroke + "'");
    if (in_downstroke) h.downstroke.back().max = s;
    if (stroke == "down" && !in_downstroke) h.downstroke.push_back({s, s});
    in_downstroke = stroke == "down";
    h.t_over_T.push_back(s);
    h.vertical.push_back(table.number(r, "F_vertical"));
    h.horizontal.push_back(table.number(r, "F_horizontal"));
    h.magnitude.push_back(table.number(r, "F_magnitude"));
    h.direction_deg.push_back(table.number(r, "F_direction_deg"));
  }
  if (h.t_over_T.size() < 2)
    throw InputError(table.name() + ": the last wing beat has " + std::to_string(h.t_over_T.size()) +
                     " row, and a plot needs at least 2");
  return h;
}

PlotFigure forces_plot(const std::string& title, const std::vector<ForceHistory>& runs) {
  if (runs.empty()) throw InputError("forces figure: no runs to draw");
  struct Quantity {
    const char* label;
    std::vector<double> ForceHistory::*values;
    double factor;
  };
  const Quantity quantities[] = {
      {"vertical force, +z (mN)", &ForceHistory::vertical, 1e3},
      {"horizontal force, +x aft (mN)", &ForceHistory::horizontal, 1e3},
      {"force magnitude (mN)", &ForceHistory::magnitude, 1e3},
      {"force direction from forward horizontal (°), where |F| ≥ 10 % of its peak",
       &ForceHistory::direction_deg, 1.0},
  };
  PlotFigure figure{title, {}, true};
  for (const Quantity& q : quantities) {
    PlotSpec plot{"",
                  "t/T over the last wing beat   (shaded: downstroke)",
                  q.label,
                  {},
                  AxisRange{0, 1},
                  {},
                  runs.front().downstroke};
    for (std::size_t k = 0; k < runs.size(); ++k) {
      const RunStyle& style = kRunStyles[k % kRunStyles.size()];
      if (q.values == &ForceHistory::direction_deg) {
        const std::vector<LineSeries> lines = direction_lines(runs[k], style);
        plot.series.insert(plot.series.end(), lines.begin(), lines.end());
      } else {
        plot.series.push_back(
            {runs[k].name, runs[k].t_over_T, scaled(runs[k].*q.values, q.factor), style.colour, style.line});
      }
    }
    figure.plots.push_back(std::move(plot));
  }
  return figure;
}

}  // namespace flapsim::scene
