// Ctrl-C, the one way flapsim is interrupted: while a StopRequest exists, SIGINT and SIGTERM set a flag
// instead of ending the process, and the long loops poll it (`flapsim render` between steps and frames,
// mode animations and demo scripts between frames, the session's loop between frames, which ends the
// session). Stopping then unwinds normally, so destructors run: a VideoEncoder without finish() removes its
// partial file and a StagedOutput without commit() its staging directory. The handlers are installed with
// SA_RESETHAND: a second Ctrl-C ends the process at once (the hidden partial files are then left behind).
#pragma once

#include <csignal>
#include <stdexcept>

namespace flapsim {

// Thrown by StopRequest::throw_if_requested(); app/main.cpp exits with 128 + signal() (130 for Ctrl-C).
class Interrupted : public std::runtime_error {
 public:
  explicit Interrupted(int signal);
  int signal() const { return signal_; }

 private:
  int signal_;
};

class StopRequest {
 public:
  // Installs the handlers; throws std::logic_error if another StopRequest exists.
  StopRequest();
  ~StopRequest();  // restores the handlers that were there before
  StopRequest(const StopRequest&) = delete;
  StopRequest& operator=(const StopRequest&) = delete;

  bool requested() const;
  void throw_if_requested() const;  // throws Interrupted once a signal has arrived

 private:
  struct sigaction previous_interrupt_ {}, previous_terminate_ {};
};

}  // namespace flapsim
