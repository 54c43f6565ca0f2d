// Ctrl-C, the one way flapsim is interrupted: while a StopRequest exists, SIGINT, SIGTERM and SIGHUP set
// a flag instead of ending the process, and the long loops poll it (the run loop before every step,
// core/case/case_run.hpp; `flapsim render` between frames, mode animations and demo scripts between
// frames, the session's loop between frames, which ends the session). Stopping then unwinds normally, so
// destructors run: a VideoEncoder without finish() removes its partial file and a StagedOutput without
// commit() its staging directory, or the command keeps what it has (`flapsim run` commits the steps so
// far). The handlers are installed with SA_RESETHAND: a second signal ends the process at once (the
// hidden staging directory is then left behind, and removed by the next run into the same output,
// core/io/staged_output.hpp).
#pragma once

#include <csignal>
#include <stdexcept>

namespace flapsim {

// Thrown once a stop has been requested; app/main.cpp exits with 128 + signal() (130 for Ctrl-C).
class Interrupted : public std::runtime_error {
 public:
  explicit Interrupted(int signal);
  int signal() const { return signal_; }

 private:
  int signal_;
};

// "SIGINT", "SIGTERM", "SIGHUP" (else "signal N").
const char* signal_name(int signal);

class StopRequest {
 public:
  // Installs the handlers; throws std::logic_error if another StopRequest exists.
  StopRequest();
  ~StopRequest();  // restores the handlers that were there before
  StopRequest(const StopRequest&) = delete;
  StopRequest& operator=(const StopRequest&) = delete;

  bool requested() const;
  int signal() const;               // the signal that arrived, 0 if none
  void throw_if_requested() const;  // throws Interrupted once a signal has arrived

 private:
  struct sigaction previous_interrupt_ {}, previous_terminate_ {}, previous_hangup_ {};
};

// For loops that do not own the StopRequest (the run loop): throws Interrupted if one exists and a
// signal has arrived; without a StopRequest a signal keeps its default action and this never throws.
void throw_if_stop_requested();

}  // namespace flapsim
