// The HTTP side of `flapsim view`: a server on 127.0.0.1 that serves the page (app/view/page/, compiled in:
// nothing else is ever served), the latest frame by long poll, the session's status, and takes input
// events. Every request needs the session's token (403 and an empty body otherwise); a malformed or
// oversized request gets 400 and leaves the session alone.
//
// No client can stall it (docs/view.md, "The page and the server"): one thread reads every connection
// without blocking until its request, head and body, is complete, within one deadline for the whole
// request; only then, and only with the token, does a worker take it (cpp-httplib parses and answers it).
// A slow or silent client holds a slot of the reader, never a worker; a client's long polls beyond a few
// are answered at once, so /status always finds a worker.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "app/view/input_event.hpp"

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
  std::size_t max_head_bytes = 8 * 1024;
  // From a connection's accept to its whole request received (one request a connection); past it the
  // connection is closed, with 408 if part of a request came.
  std::chrono::milliseconds request_deadline{2000};
  std::chrono::milliseconds write_deadline{5000};  // to send one answer
  std::chrono::milliseconds long_poll{2000};       // GET /frame waits this long for a newer frame
  int workers = 8;                                 // threads answering complete, authorised requests
  std::size_t max_connections = 256;               // being read; past it the oldest is closed
  int long_polls_per_client = 4;                   // waiting at once per remote address; more answer at once
};

class ViewServer {
 public:
  // Binds to `host`:`port` (0: any free port). Throws InputError if it cannot.
  ViewServer(const std::string& host, int port, std::string token, EventQueue& events, FrameExchange& frames,
             std::function<std::string()> status_json, ServerLimits limits = {});
  ~ViewServer();

  int port() const { return port_; }
  std::string url() const;  // http://<host>:<port>/?token=<token>
  void listen();  // blocks until stop() (at once if stop() came first)
  void stop();

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
  std::string host_, token_;
  int port_ = 0;
};

}  // namespace flapsim::view
