// The HTTP side of `flapsim view`: a cpp-httplib server on 127.0.0.1 that serves the page (app/view/page/,
// compiled in: nothing else is ever served), the latest frame by long poll, the session's status, and
// takes input events. Every request needs the session's token (403 and an empty body
// otherwise); a malformed or oversized request gets 400 and leaves the session alone.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "app/view/input_event.hpp"

namespace httplib {
class Server;
}

namespace flapsim::view {

// The latest encoded frame, numbered from 1, handed from the session's loop to the HTTP handlers.
class FrameExchange {
 public:
  struct Frame {
    std::uint64_t id = 0;
    std::shared_ptr<const std::string> bytes;  // JPEG
    std::string run;                           // "<generation>:<state>:<steps done>/<steps>"
  };
  void publish(std::string bytes, std::string run);
  // The latest frame once it is newer than `after`, or the latest as it is after `timeout` (id <= after).
  Frame newer_than(std::uint64_t after, std::chrono::milliseconds timeout) const;
  void close();  // wakes every waiter for good

 private:
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  Frame latest_;
  bool closed_ = false;
};

// 32 hex digits from std::random_device: 128 bits.
std::string random_token();

struct ServerLimits {
  std::size_t max_body_bytes = 64 * 1024;
  std::size_t max_events = 1024;  // per request
};

class ViewServer {
 public:
  // Binds to `host`:`port` (0: any free port). Throws InputError if it cannot.
  ViewServer(const std::string& host, int port, std::string token, EventQueue& events, FrameExchange& frames,
             std::function<std::string()> status_json, ServerLimits limits = {});
  ~ViewServer();

  int port() const { return port_; }
  std::string url() const;  // http://<host>:<port>/?token=<token>
  void listen();  // blocks until stop()
  void stop();

 private:
  std::unique_ptr<httplib::Server> server_;
  std::string host_, token_;
  int port_ = 0;
};

}  // namespace flapsim::view
