#include "core/output/run_summary.hpp"

#include <cmath>
#include <fstream>
#include <stdexcept>

#include "core/common/errors.hpp"

namespace flapsim {

std::size_t statistics_window_start(std::size_t rows, double period, double dt) {
  if (rows == 0) return 0;
  if (!std::isfinite(period)) return rows - 1;
  const auto per_cycle = static_cast<std::size_t>(std::max(1.0, std::round(period / dt)));
  return rows > per_cycle ? rows - per_cycle : 0;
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
  const auto axis = [](const Vec3& v) { return json::array({v.x() + 0.0, v.y() + 0.0, v.z() + 0.0}); };  // no -0
  j["reference"] = {{"dynamic_pressure", run.dynamic_pressure},
                    {"area", run.reference_area},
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
    std::array<double, ForceRow::kColumns> sum{}, sum_sq{};
    for (std::size_t r = first; r < run.rows.size(); ++r) {
      const auto v = run.rows[r].columns();
      for (std::size_t c = 0; c < v.size(); ++c) sum[c] += v[c], sum_sq[c] += v[c] * v[c];
    }
    const double n = static_cast<double>(run.rows.size() - first);
    for (std::size_t c = 2; c < ForceRow::kColumns; ++c) {  // every column but step and t
      const std::string name(ForceRow::kHeader[c]);
      mean[name] = sum[c] / n;
      rms[name] = std::sqrt(sum_sq[c] / n);
    }
  } else {
    j["window"] = nullptr;
  }
  j["mean"] = mean;
  j["rms"] = rms;
  if (run.wing_beat) j["wing_beat"] = wing_beat_json(*run.wing_beat);
  if (run.particle_wake) j["particle_wake"] = particle_wake_json(*run.particle_wake);
  j["outputs"] = run.outputs;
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
