#include "core/output/run_summary.hpp"

#include <cmath>
#include <fstream>
#include <span>
#include <tuple>
#include <stdexcept>

#include "core/common/errors.hpp"

namespace flapsim {

std::size_t statistics_window_start(std::size_t rows, double period, double dt) {
  if (rows == 0) return 0;
  if (!std::isfinite(period)) return rows - 1;
  const auto per_cycle = static_cast<std::size_t>(std::max(1.0, std::round(period / dt)));
  return rows > per_cycle ? rows - per_cycle : 0;
}

namespace {

// The mean and rms over rows [first, end) of each named column, value(row, column).
template <class Value>
std::pair<nlohmann::ordered_json, nlohmann::ordered_json> statistics(std::size_t first, std::size_t end,
                                                                      std::span<const std::string_view> names,
                                                                      Value value) {
  nlohmann::ordered_json mean = nlohmann::ordered_json::object(), rms = nlohmann::ordered_json::object();
  const double n = static_cast<double>(end - first);
  for (std::size_t c = 0; c < names.size(); ++c) {
    double sum = 0, sum_sq = 0;
    for (std::size_t r = first; r < end; ++r) {
      const double v = value(r, c);
      sum += v, sum_sq += v * v;
    }
    mean[std::string(names[c])] = sum / n;
    rms[std::string(names[c])] = std::sqrt(sum_sq / n);
  }
  return {mean, rms};
}

}  // namespace

nlohmann::ordered_json summary_units() {
  nlohmann::ordered_json u = {{"wall_time_s", "s"},     {"dt", "s"},
                              {"period", "s"},          {"speed", "m/s"},
                              {"frequency", "Hz"},      {"reduced_frequency", "1 (pi frequency mean_chord / speed)"},
                              {"dynamic_pressure", "Pa"}, {"area", "m^2"},
                              {"mean_chord", "m"},      {"viscosity", "m^2/s"},
                              {"tree_theta", "1"},      {"total_vorticity", "m^3/s"},
                              {"vorticity_drift", "m^3/s"}, {"linear_impulse", "m^4/s"},
                              {"impulse_change", "m^4/s"}};
  for (std::size_t c = 2; c < ForceRow::kColumns; ++c) u[std::string(ForceRow::kHeader[c])] = ForceRow::kUnits[c];
  for (const auto& [field, unit] : wing_beat_units()) u[field] = unit;
  return u;
}

nlohmann::ordered_json summary_json(const RunSummary& run) {
  using json = nlohmann::ordered_json;
  json j;
  j["case"] = {{"name", run.case_name}, {"file", run.case_file.string()}};
  j["flapsim_version"] = FLAPSIM_VERSION;
  j["status"] = run.status;
  if (!run.error.empty()) j["error"] = run.error;
  j["wall_time_s"] = run.wall_time_s;
  j["threads"] = run.threads;
  j["steps"] = run.steps;
  j["steps_completed"] = run.rows.size();
  j["dt"] = run.dt;
  j["period"] = std::isfinite(run.period) ? json(run.period) : json(nullptr);
  j["loads"] = {{"model", run.loads_model}, {"leading_edge", run.leading_edge}};
  const auto optional = [](const std::optional<double>& v) { return v ? json(*v) : json(nullptr); };
  j["speed"] = run.speed;
  j["frequency"] = optional(run.frequency_hz);
  j["reduced_frequency"] = optional(run.reduced_frequency);
  const auto axis = [](const Vec3& v) { return json::array({v.x() + 0.0, v.y() + 0.0, v.z() + 0.0}); };  // no -0
  j["reference"] = {{"dynamic_pressure", run.dynamic_pressure},
                    {"area", run.reference_area},
                    {"mean_chord", run.mean_chord},
                    {"moment_point", "the origin of {i}: the root hinge"},
                    {"lift_axis", axis(run.axes.lift)},
                    {"drag_axis", axis(run.axes.drag)},
                    {"side_axis", axis(run.axes.side)}};
  j["warnings"] = {{"count", run.warnings.size()}, {"messages", run.warnings}};

  const std::size_t first = statistics_window_start(run.rows.size(), run.period, run.dt);
  json mean = json::object(), rms = json::object();
  if (first < run.rows.size()) {
    j["window"] = {{"first_step", run.rows[first].step},
                   {"last_step", run.rows.back().step},
                   {"what", std::isfinite(run.period) ? "the last cycle" : "the last step"}};
    // Every forces.csv column but step and t.
    std::tie(mean, rms) = statistics(first, run.rows.size(), std::span(ForceRow::kHeader).subspan(2),
                                     [&](std::size_t r, std::size_t c) { return run.rows[r].columns()[c + 2]; });
  } else {
    j["window"] = nullptr;
  }
  j["mean"] = mean;
  j["rms"] = rms;
  json wings = json::array();
  for (std::size_t w = 0; w < run.wing_names.size(); ++w) {
    json entry = {{"name", run.wing_names[w]}, {"mean", json::object()}, {"rms", json::object()}};
    if (first < run.wing_rows.size())
      std::tie(entry["mean"], entry["rms"]) =
          statistics(first, run.wing_rows.size(), std::span(WingForceRow::kHeader),
                     [&](std::size_t r, std::size_t c) { return run.wing_rows[r][w].values[c]; });
    wings.push_back(entry);
  }
  j["wings"] = wings;
  if (run.wing_beat) j["wing_beat"] = wing_beat_json(*run.wing_beat);
  if (run.particle_wake) j["particle_wake"] = particle_wake_json(*run.particle_wake);
  j["outputs"] = run.outputs;
  j["units"] = summary_units();
  return j;
}

void write_summary_json(const std::filesystem::path& file, const RunSummary& run) {
  std::ofstream out(file);
  out << summary_json(run).dump(2) << '\n';
  if (!out) throw std::runtime_error(file.string() + ": cannot write");
}

RunRecord read_run_record(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string(), 0, "cannot read it: is this a directory written by flapsim run?");
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  try {
    if (!j.is_object()) throw std::invalid_argument("not a JSON object");
    return {j.at("case").at("name").get<std::string>(), j.at("case").at("file").get<std::string>(),
            j.at("status").get<std::string>(), j.at("steps_completed").get<int>()};
  } catch (const std::exception&) {  // not an object, a missing field, a field of another type
    throw InputError(file.string(), 0, "expected the summary.json of a flapsim run (case, status, steps_completed)");
  }
}

}  // namespace flapsim
