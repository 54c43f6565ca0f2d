#include "core/case/sweep_job.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <fstream>
#include <mutex>
#include <optional>
#include <thread>

#include "core/case/case_run.hpp"
#include "core/common/errors.hpp"
#include "core/common/format.hpp"
#include "core/common/stop_request.hpp"
#include "core/io/input_file.hpp"

namespace flapsim {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

std::string describe(const SweepSpec& spec, const SweepCase& c) {
  std::string text = "case " + sweep_case_name(c.index) + " (";
  for (std::size_t k = 0; k < spec.vary.size(); ++k) text += (k ? ", " : "") + spec.vary[k].key + " = " + c.values[k];
  return text + ")";
}

// What the sweep is, as DIR/sweep.json records it: two runs with the same record are the same sweep.
json sweep_record(const SweepSpec& spec) {
  json vary = json::array();
  for (const SweepKey& k : spec.vary) {
    json values = json::array();
    for (const toml::node& v : k.values) values.push_back(sweep_value_text(v));
    vary.push_back({{"key", k.key}, {"values", values}});
  }
  return {{"format", "flapsim sweep"},
          {"case_file", fs::absolute(spec.case_file).lexically_normal().string()},
          {"case", read_input_file(spec.case_file.string())},
          {"mode", name_of(kSweepModeNames, spec.mode)},
          {"vary", vary}};
}

// Refuses a DIR that holds another sweep, or files but no sweep.json; records this sweep in a new one.
void claim(const SweepSpec& spec, const fs::path& dir) {
  const json record = sweep_record(spec);
  const fs::path file = dir / "sweep.json";
  if (fs::exists(file)) {
    std::ifstream in(file);
    const json held = json::parse(in, nullptr, false);
    if (held != record)
      throw InputError(file.string(), 0, "holds another sweep (its case file, mode or [vary] differ): give another -o "
                                         "DIR, or remove this one to start again");
    return;
  }
  if (fs::exists(dir) && !fs::is_empty(dir))
    throw InputError(dir.string(), 0, "holds files but no sweep.json: give an empty or new directory to -o");
  StagedOutput out(dir);
  std::ofstream(out.file("sweep.json")) << record.dump(2) << '\n';
  out.commit();
}

// A refine sweep's levels must cover the same time, or their means would be of different windows: a time
// step refined with the run's length given in steps is not.
void require_one_time_span(const SweepSpec& spec, const std::vector<CaseSpec>& levels) {
  const auto end = [](const CaseSpec& c) { return (c.time.steps - 1) * c.time.dt; };
  for (const CaseSpec& level : levels)
    if (std::abs(end(level) - end(levels.front())) > 1e-9 * end(levels.front()))
      throw InputError(spec.file.string(), spec.vary.front().line,
                       "[vary] " + spec.vary.front().key + ": the levels end at different times (" +
                           format_number(end(levels.front())) + " s, " + format_number(end(level)) +
                           " s): give the case's length in time.cycles, not time.steps");
}

}  // namespace

Sweep::Sweep(SweepJob job) : job_(std::move(job)), spec_(load_sweep(job_.sweep_file)), cases_(sweep_cases(spec_)) {
  for (const SweepCase& c : cases_) {
    try {
      case_specs_.push_back(load_case(spec_.case_file, c.overrides));
      require_within_budget(case_specs_.back(), estimate_run_cost(case_specs_.back()), job_.budget);
    } catch (const InputError& e) {
      throw InputError(job_.sweep_file.string(), spec_.vary.front().line, "[vary]: " + describe(spec_, c) + ": " + e.what());
    }
  }
  if (spec_.mode == SweepMode::refine) require_one_time_span(spec_, case_specs_);
}

std::vector<std::size_t> Sweep::claim_directory() const {
  claim(spec_, job_.output_dir);
  std::vector<std::size_t> todo;
  for (std::size_t c = 0; c < cases_.size(); ++c)
    if (!row(c)) todo.push_back(c);
  return todo;
}

void Sweep::run_case(std::size_t c) const {
  omp_set_num_threads(1);
  CaseRun run(case_specs_[c], job_.budget);
  StagedOutput out(job_.output_dir / "cases" / sweep_case_name(cases_[c].index));
  CaseRunOptions options;
  options.snapshots = false;
  options.threads = 1;
  const RunSummary summary = run.run(out, options);
  if (summary.status == "interrupted") throw Interrupted(summary.signal);
  out.commit();
}

std::optional<SweepRow> Sweep::row(std::size_t c) const {
  const fs::path file = job_.output_dir / "cases" / sweep_case_name(cases_[c].index) / "summary.json";
  if (!fs::exists(file)) return std::nullopt;
  std::ifstream in(file);
  const nlohmann::json summary = nlohmann::json::parse(in, nullptr, false);
  if (summary.is_discarded()) throw InputError(file.string(), 0, "is not JSON: remove the case's directory to run it again");
  SweepRow found = sweep_row(summary, file.string());
  found.index = cases_[c].index;
  found.values = cases_[c].values;
  return found;
}

SweepResult Sweep::write_table(int ran, int skipped) const {
  SweepResult result{spec_, {}, {}, ran, skipped};
  for (std::size_t c = 0; c < cases_.size(); ++c)
    if (auto found = row(c)) result.rows.push_back(std::move(*found));
  std::vector<std::string> keys;
  for (const SweepKey& k : spec_.vary) keys.push_back(k.key);
  std::vector<SweepRow> table = result.rows;
  if (spec_.mode == SweepMode::refine) {
    result.richardson = richardson_rows(result.rows.size() == cases_.size() ? result.rows : std::vector<SweepRow>{},
                                        spec_.refinement_ratio);
    table.insert(table.end(), result.richardson.begin(), result.richardson.end());
  }
  StagedOutput out(job_.output_dir);
  write_sweep_csv(out.file("sweep.csv"), keys, table);
  if (job_.extra_output) job_.extra_output(result, out);
  out.commit();
  return result;
}

SweepResult run_sweep(const SweepJob& job) {
  if (job.jobs < 1) throw InputError("--jobs: expected a positive number of cases at once, got " + std::to_string(job.jobs));
  const Sweep sweep(job);
  const std::vector<std::size_t> todo = sweep.claim_directory();

  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex report;
  std::exception_ptr failure;
  int ran = 0;
  int signal = 0;
  const auto worker = [&] {
    try {
      for (std::size_t t; !stop && (t = next++) < todo.size();) {
        throw_if_stop_requested();
        sweep.run_case(todo[t]);
        const SweepRow row = *sweep.row(todo[t]);
        const std::lock_guard lock(report);
        ++ran;
        if (job.on_case) job.on_case(sweep.cases()[todo[t]], row);
      }
    } catch (const Interrupted& e) {
      const std::lock_guard lock(report);
      signal = e.signal();
      stop = true;
    } catch (...) {
      const std::lock_guard lock(report);
      if (!failure) failure = std::current_exception();
      stop = true;
    }
  };
  std::vector<std::thread> workers;
  for (int w = 0; w < std::min<int>(job.jobs, static_cast<int>(todo.size())); ++w) workers.emplace_back(worker);
  for (std::thread& w : workers) w.join();
  if (failure) std::rethrow_exception(failure);

  SweepResult result = sweep.write_table(ran, static_cast<int>(sweep.cases().size() - todo.size()));
  if (signal) throw Interrupted(signal);
  return result;
}

}  // namespace flapsim
