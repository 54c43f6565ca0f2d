#include "app/view/run_controller.hpp"

#include <algorithm>

#include "core/case/case_run.hpp"
#include "core/common/errors.hpp"

namespace flapsim::view {

const char* state_name(RunProgress::State state) {
  switch (state) {
    case RunProgress::State::Idle: return "idle";
    case RunProgress::State::Running: return "running";
    case RunProgress::State::Finished: return "finished";
    case RunProgress::State::Failed: return "failed";
  }
  return "?";
}

RunController::RunController() : worker_([this] { work(); }) {}

RunController::~RunController() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
    wanted_generation_ = -1;
  }
  changed_.notify_all();
  worker_.join();
}

int RunController::start(CaseSpec spec) {
  std::lock_guard lock(mutex_);
  pending_ = std::move(spec);
  ++progress_.generation;
  progress_.state = RunProgress::State::Running;
  progress_.steps_done = 0;
  progress_.steps = pending_->time.steps;
  progress_.message.clear();
  snapshots_.clear();
  wanted_generation_ = progress_.generation;
  changed_.notify_all();
  return progress_.generation;
}

void RunController::work() {
  std::unique_lock lock(mutex_);
  while (true) {
    changed_.wait(lock, [&] { return stopping_ || pending_.has_value(); });
    if (stopping_) return;
    const CaseSpec spec = std::move(*pending_);
    pending_.reset();
    const int generation = progress_.generation;
    lock.unlock();
    run_one(spec, generation);
    lock.lock();
  }
}

void RunController::run_one(const CaseSpec& spec, int generation) {
  RunProgress::State state = RunProgress::State::Finished;
  std::string message;
  bool cancelled = false;
  try {
    run_steps(spec, [&](const CaseStep& step) {
      auto copy = std::make_shared<const AeroSnapshot>(step.snapshot);
      std::lock_guard lock(mutex_);
      if (progress_.generation == generation) snapshots_.push_back(std::move(copy));
      cancelled = wanted_generation_ != generation;
      if (!cancelled && progress_.generation == generation) progress_.steps_done = step.index + 1;
      return !cancelled;
    });
  } catch (const std::exception& e) {  // InputError from the case, NumericalError from the run
    state = RunProgress::State::Failed;
    message = e.what();
  }
  if (cancelled) return;  // the newer run has already taken the progress over
  std::lock_guard lock(mutex_);
  if (progress_.generation != generation) return;  // a newer run owns the progress
  progress_.state = state;
  progress_.message = message;
  changed_.notify_all();
}

RunProgress RunController::progress() const {
  std::lock_guard lock(mutex_);
  return progress_;
}

std::size_t RunController::snapshot_count() const {
  std::lock_guard lock(mutex_);
  return snapshots_.size();
}

double RunController::end_time() const {
  std::lock_guard lock(mutex_);
  return snapshots_.empty() ? 0.0 : snapshots_.back()->time;
}

std::shared_ptr<const AeroSnapshot> RunController::snapshot_at(double t) const {
  std::lock_guard lock(mutex_);
  if (snapshots_.empty()) return nullptr;
  // The first snapshot later than t, then one back (snapshots are in time order).
  auto later = std::upper_bound(snapshots_.begin(), snapshots_.end(), t,
                                [](double time, const auto& s) { return time < s->time; });
  return later == snapshots_.begin() ? *later : *(later - 1);
}

std::vector<std::shared_ptr<const AeroSnapshot>> RunController::snapshots() const {
  std::lock_guard lock(mutex_);
  return snapshots_;
}

bool RunController::wait(std::chrono::milliseconds timeout) const {
  std::unique_lock lock(mutex_);
  return changed_.wait_for(lock, timeout, [&] { return progress_.state != RunProgress::State::Running; });
}

}  // namespace flapsim::view
