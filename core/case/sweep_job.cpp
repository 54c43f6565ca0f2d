#include "core/case/sweep_job.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <exception>
#include <fstream>
#include <mutex>
#include <optional>
#include <thread>

#include "core/case/case_run.hpp"
#include "core/common/errors.hpp"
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
void claim_directory(const SweepSpec& spec, const fs::path& dir) {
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

// The case's summary.json if an earlier run finished the case (its directory is committed whole).
std::optional<SweepRow> finished_row(const fs::path& dir, const SweepCase& c) {
  const fs::path file = dir / "cases" / sweep_case_name(c.index) / "summary.json";
  if (!fs::exists(file)) return std::nullopt;
  std::ifstream in(file);
  const nlohmann::json summary = nlohmann::json::parse(in, nullptr, false);
  if (summary.is_discarded()) throw InputError(file.string(), 0, "is not JSON: remove the case's directory to run it again");
  SweepRow row = sweep_row(summary, file.string());
  row.index = c.index;
  row.values = c.values;
  return row;
}

// Runs one case into DIR/cases/NNN, committed when it has ended; throws Interrupted, uncommitted, if a
// stop request ended it.
void run_case(const CaseSpec& spec, const SweepCase& c, const fs::path& dir, const RunBudget& budget) {
  CaseRun run(spec, budget);
  StagedOutput out(dir / "cases" / sweep_case_name(c.index));
  CaseRunOptions options;
  options.snapshots = false;
  options.threads = 1;
  const RunSummary summary = run.run(out, options);
  if (summary.status == "interrupted") throw Interrupted(summary.signal);
  out.commit();
}

}  // namespace

SweepResult run_sweep(const SweepJob& job) {
  if (job.jobs < 1) throw InputError("--jobs: expected a positive number of cases at once, got " + std::to_string(job.jobs));
  SweepResult result;
  result.spec = load_sweep(job.sweep_file);
  const SweepSpec& spec = result.spec;
  const std::vector<SweepCase> cases = sweep_cases(spec);
  std::vector<CaseSpec> specs;
  for (const SweepCase& c : cases) {
    try {
      specs.push_back(load_case(spec.case_file, c.overrides));
      require_within_budget(specs.back(), estimate_run_cost(specs.back()), job.budget);
    } catch (const InputError& e) {
      throw InputError(job.sweep_file.string(), spec.vary.front().line, "[vary]: " + describe(spec, c) + ": " + e.what());
    }
  }
  claim_directory(spec, job.output_dir);

  std::vector<std::size_t> todo;
  for (std::size_t c = 0; c < cases.size(); ++c)
    if (!finished_row(job.output_dir, cases[c])) todo.push_back(c);
  result.skipped = static_cast<int>(cases.size() - todo.size());

  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex report;
  std::exception_ptr failure;
  int signal = 0;
  const auto worker = [&] {
    omp_set_num_threads(1);
    try {
      for (std::size_t t; !stop && (t = next++) < todo.size();) {
        throw_if_stop_requested();
        const SweepCase& c = cases[todo[t]];
        run_case(specs[todo[t]], c, job.output_dir, job.budget);
        const SweepRow row = *finished_row(job.output_dir, c);
        const std::lock_guard lock(report);
        ++result.ran;
        if (job.on_case) job.on_case(c, row);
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

  for (const SweepCase& c : cases)
    if (auto row = finished_row(job.output_dir, c)) result.rows.push_back(std::move(*row));
  std::vector<std::string> keys;
  for (const SweepKey& k : spec.vary) keys.push_back(k.key);
  StagedOutput out(job.output_dir);
  write_sweep_csv(out.file("sweep.csv"), keys, result.rows);
  if (job.extra_output) job.extra_output(result, out);
  out.commit();
  if (signal) throw Interrupted(signal);
  return result;
}

}  // namespace flapsim
