#include "core/scene/sweep_figure.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "core/common/errors.hpp"
#include "core/output/run_summary.hpp"
#include "core/scene/colour_map.hpp"

namespace flapsim::scene {
namespace {

// "mean_Fz (N)": the column and the unit summary.json's "units" gives its field.
std::string axis_label(const std::string& column) {
  const nlohmann::ordered_json units = summary_units();
  const std::size_t cut = column.find('_');
  const std::string field = column.starts_with("mean_") || column.starts_with("rms_") ? column.substr(cut + 1) : column;
  return units.contains(field) ? column + " (" + units[field].get<std::string>() + ")" : column;
}

struct Line {
  std::string name;  // the other keys' values: "lattice.spanwise = 4, wake.model = free"
  std::vector<std::pair<double, const SweepRow*>> points;
};

}  // namespace

PlotFigure sweep_figure(const std::string& title, const std::vector<std::string>& keys,
                        const std::vector<SweepRow>& rows, const std::vector<std::string>& columns,
                        const SweepRow* extrapolated) {
  const std::vector<std::string> outputs = sweep_output_columns();
  std::vector<Line> lines;  // in the order of their first case
  for (const SweepRow& row : rows) {
    if (row.status != "ok") continue;
    const std::string& text = row.values.front();
    double x = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), x);
    if (error != std::errc() || end != text.data() + text.size())
      throw InputError("sweep.png: " + keys.front() + " = " + text + " is not a number (the x axis is the first varied key)");
    std::string name;
    for (std::size_t k = 1; k < keys.size(); ++k) name += (k > 1 ? ", " : "") + keys[k] + " = " + row.values[k];
    auto line = std::find_if(lines.begin(), lines.end(), [&](const Line& l) { return l.name == name; });
    if (line == lines.end()) line = lines.insert(lines.end(), Line{name, {}});
    line->points.emplace_back(x, &row);
  }
  PlotFigure figure;
  figure.title = title;
  figure.legend = keys.size() > 1;
  const ColourMap colours = ColourMap::sequential(0.0, std::max<double>(1.0, static_cast<double>(lines.size()) - 1.0));
  for (const std::string& column : columns) {
    const auto at = std::find(outputs.begin(), outputs.end(), column);
    if (at == outputs.end()) throw InputError("sweep.png: no output column '" + column + "' in sweep.csv");
    const std::size_t c = static_cast<std::size_t>(at - outputs.begin());
    PlotSpec plot;
    plot.x_label = keys.front();
    plot.y_label = axis_label(column);
    for (std::size_t l = 0; l < lines.size(); ++l) {
      LineSeries series{lines[l].name, {}, {}, colours(static_cast<double>(l))};
      std::vector<std::pair<double, const SweepRow*>> points = lines[l].points;
      std::stable_sort(points.begin(), points.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
      for (const auto& [x, row] : points)
        if (std::isfinite(row->outputs[c])) series.x.push_back(x), series.y.push_back(row->outputs[c]);
      if (series.x.size() >= 2) plot.series.push_back(std::move(series));
    }
    if (plot.series.empty())
      throw InputError("sweep.png: " + column + ": no two finished cases along " + keys.front() + " with a value");
    if (extrapolated && std::isfinite(extrapolated->outputs[c])) {
      if (plot.series.front().name.empty()) plot.series.front().name = "levels";  // a refine sweep's one line
      const auto [low, high] = std::minmax_element(plot.series.front().x.begin(), plot.series.front().x.end());
      plot.series.push_back({"Richardson extrapolation", {*low, *high}, {extrapolated->outputs[c], extrapolated->outputs[c]},
                             colours(0.0), LineStyle::Dashed});
      figure.legend = true;
    }
    figure.plots.push_back(std::move(plot));
  }
  return figure;
}

}  // namespace flapsim::scene
