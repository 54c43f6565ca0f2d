// The connections of the session's server (app/view/view_server.hpp): a listening socket, one thread that
// reads every connection without blocking until its whole request has come, within one deadline for the
// whole request, and a few workers that answer complete, authorised requests. A client that trickles its
// head, sends nothing or announces a body it never sends holds a slot of the reader until its deadline,
// never a worker; one without the token gets 403 from the reader itself. One request a connection.
#pragma once

#include <httplib.h>

#include <atomic>
#include <chrono>
#include <functional>
#include <string>

#include "app/view/request_head.hpp"

namespace flapsim::view {

struct GateLimits {
  std::size_t max_head_bytes = 8 * 1024;
  std::size_t max_body_bytes = 64 * 1024;
  std::chrono::milliseconds request_deadline{2000};  // accept to the whole request received
  std::chrono::milliseconds write_deadline{5000};    // to send one answer
  int workers = 8;
  std::size_t max_connections = 256;  // being read at once; past it the oldest is closed
};

class ConnectionGate {
 public:
  using Authorise = std::function<bool(const RequestHead& head)>;
  // Answers the complete request that `stream` reads back (cpp-httplib parses it).
  using Answer = std::function<void(httplib::Stream& stream)>;

  // Binds to host:port (0: any free port). Throws InputError naming --port if it cannot.
  ConnectionGate(const std::string& host, int port, GateLimits limits, Authorise authorise, Answer answer);
  ~ConnectionGate();
  ConnectionGate(const ConnectionGate&) = delete;
  ConnectionGate& operator=(const ConnectionGate&) = delete;

  int port() const { return port_; }
  void run();   // until stop(), at once if stop() came first; the workers are joined before it returns
  void stop();  // from any thread

 private:
  GateLimits limits_;
  Authorise authorise_;
  Answer answer_;
  int listen_fd_ = -1;
  int wake_fd_ = -1;  // an eventfd: stop() wakes the reader's poll()
  int port_ = 0;
  std::atomic<bool> stopping_ = false;
};

}  // namespace flapsim::view
