// Runs a case in a worker thread for an interactive session, through the run loop
// (core/case/case_run.hpp, in memory: nothing is written): start() hands over a new case and returns at
// once; the run in progress, if any, stops after its current step and the new one follows. The caller
// keeps drawing while it runs, from the snapshots committed so far.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "core/aero/snapshot.hpp"
#include "core/case/case_spec.hpp"

namespace flapsim::view {

struct RunProgress {
  enum class State { Idle, Running, Finished, Failed };
  State state = State::Idle;
  int generation = 0;  // how many runs were started; the snapshots are of this one
  int steps_done = 0;
  int steps = 0;       // of the whole run
  std::string message;  // Failed: why (the case error, or the numerical trouble and its step)

  bool busy() const { return state == State::Running; }
};
const char* state_name(RunProgress::State state);  // "idle", "running", "finished", "failed"

class RunController {
 public:
  RunController();
  // Cancels the run in progress and waits for the worker.
  ~RunController();
  RunController(const RunController&) = delete;
  RunController& operator=(const RunController&) = delete;

  // Cancels the current run (if any) and queues `spec`; returns the new generation at once.
  int start(CaseSpec spec);
  RunProgress progress() const;

  // The current generation's snapshots so far: the count, the last simulated time (0 if none), and the
  // latest snapshot at or before time t (the first one before any; null if none yet).
  std::size_t snapshot_count() const;
  double end_time() const;
  std::shared_ptr<const AeroSnapshot> snapshot_at(double t) const;
  std::vector<std::shared_ptr<const AeroSnapshot>> snapshots() const;

  // Blocks until the current generation is no longer running or `timeout` passes; true if it ended.
  bool wait(std::chrono::milliseconds timeout) const;

 private:
  void work();
  void run_one(const CaseSpec& spec, int generation);

  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  std::optional<CaseSpec> pending_;
  RunProgress progress_;
  std::vector<std::shared_ptr<const AeroSnapshot>> snapshots_;  // of progress_.generation, by step
  std::atomic<int> wanted_generation_{0};  // a run of an older generation stops after its current step
  bool stopping_ = false;
  std::thread worker_;
};

}  // namespace flapsim::view
