#include "core/common/stop_request.hpp"

#include <atomic>
#include <string>

namespace flapsim {
namespace {

std::atomic<int> g_signal{0};  // the signal that arrived, 0 if none; set in the handler, read by any thread
static_assert(std::atomic<int>::is_always_lock_free, "a signal handler may only touch lock-free atomics");
bool g_installed = false;

extern "C" void record_signal(int signal) { g_signal.store(signal); }

}  // namespace

const char* signal_name(int signal) {
  switch (signal) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    case SIGHUP: return "SIGHUP";
  }
  return "a signal";
}

Interrupted::Interrupted(int signal) : std::runtime_error(std::string("interrupted by ") + signal_name(signal)), signal_(signal) {}

StopRequest::StopRequest() {
  if (g_installed) throw std::logic_error("StopRequest: one at a time per process");
  g_installed = true;
  g_signal = 0;
  struct sigaction action {};
  action.sa_handler = record_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND;  // the second signal takes the default action: the process ends
  sigaction(SIGINT, &action, &previous_interrupt_);
  sigaction(SIGTERM, &action, &previous_terminate_);
  sigaction(SIGHUP, &action, &previous_hangup_);
}

StopRequest::~StopRequest() {
  sigaction(SIGINT, &previous_interrupt_, nullptr);
  sigaction(SIGTERM, &previous_terminate_, nullptr);
  sigaction(SIGHUP, &previous_hangup_, nullptr);
  g_installed = false;
  g_signal = 0;  // a signal caught by this request was this request's
}

bool StopRequest::requested() const { return g_signal != 0; }

int StopRequest::signal() const { return g_signal; }

void StopRequest::throw_if_requested() const { throw_if_stop_requested(); }

void throw_if_stop_requested() {
  if (const int signal = g_signal.load(); signal != 0) throw Interrupted(signal);
}

}  // namespace flapsim
