#include "core/common/stop_request.hpp"

#include <string>

namespace flapsim {
namespace {

volatile std::sig_atomic_t g_signal = 0;  // the signal that arrived, 0 if none
bool g_installed = false;

extern "C" void record_signal(int signal) { g_signal = signal; }

}  // namespace

Interrupted::Interrupted(int signal)
    : std::runtime_error(std::string("interrupted by ") + (signal == SIGINT ? "SIGINT" : "SIGTERM")),
      signal_(signal) {}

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
}

StopRequest::~StopRequest() {
  sigaction(SIGINT, &previous_interrupt_, nullptr);
  sigaction(SIGTERM, &previous_terminate_, nullptr);
  g_installed = false;
}

bool StopRequest::requested() const { return g_signal != 0; }

void StopRequest::throw_if_requested() const {
  if (g_signal != 0) throw Interrupted(g_signal);
}

}  // namespace flapsim
