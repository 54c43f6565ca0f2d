#include "app/view/view_server.hpp"

#include <httplib.h>

#include <charconv>
#include <cstdio>
#include <map>
#include <random>

#include "app/view/connection_gate.hpp"
#include "app/view/request_head.hpp"
#include "app/view/view_page.hpp"
#include "core/common/errors.hpp"

namespace flapsim::view {
namespace {

// Compares in time independent of where the strings differ.
bool same_token(std::string_view given, const std::string& token) {
  if (given.size() != token.size()) return false;
  unsigned char diff = 0;
  for (std::size_t k = 0; k < token.size(); ++k) diff |= static_cast<unsigned char>(given[k] ^ token[k]);
  return diff == 0;
}

}  // namespace

void FrameExchange::publish(std::string bytes, std::string run) {
  {
    std::lock_guard lock(mutex_);
    latest_.id += 1;
    latest_.bytes = std::make_shared<const std::string>(std::move(bytes));
    latest_.run = std::move(run);
  }
  changed_.notify_all();
}

FrameExchange::Frame FrameExchange::newer_than(std::uint64_t after, std::chrono::milliseconds timeout) const {
  std::unique_lock lock(mutex_);
  changed_.wait_for(lock, timeout, [&] { return closed_ || latest_.id > after; });
  return latest_;
}

void FrameExchange::close() {
  {
    std::lock_guard lock(mutex_);
    closed_ = true;
  }
  changed_.notify_all();
}

std::string random_token() {
  std::random_device device;
  std::string token;
  for (int k = 0; k < 4; ++k) {
    char word[9];
    std::snprintf(word, sizeof word, "%08x", static_cast<unsigned>(device()));
    token += word;
  }
  return token;
}

namespace {

// cpp-httplib's routing, parsing and answering of one complete request, without its own sockets and threads
// (the ConnectionGate has those): process_request() is the library's entry for a subclass.
class Router : public httplib::Server {
 public:
  void answer(httplib::Stream& stream) {
    bool closed = true;
    process_request(stream, true, closed, [](httplib::Request&) {});
  }
};

// How many long polls each client (remote address) has waiting; past the limit a poll does not wait.
class LongPollSlots {
 public:
  explicit LongPollSlots(int per_client) : per_client_(per_client) {}
  bool take(const std::string& client) {
    std::lock_guard lock(mutex_);
    int& n = waiting_[client];
    if (n >= per_client_) return false;
    ++n;
    return true;
  }
  void give_back(const std::string& client) {
    std::lock_guard lock(mutex_);
    if (--waiting_[client] == 0) waiting_.erase(client);
  }

 private:
  const int per_client_;
  std::mutex mutex_;
  std::map<std::string, int> waiting_;
};

}  // namespace

class ViewServer::Impl {
 public:
  Impl(const std::string& host, int port, const std::string& token, EventQueue& events, FrameExchange& frames,
       std::function<std::string()> status_json, const ServerLimits& limits)
      : slots_(limits.long_polls_per_client),
        gate_(host, port,
              GateLimits{limits.max_head_bytes, limits.max_body_bytes, limits.request_deadline, limits.write_deadline,
                         limits.workers, limits.max_connections},
              [token](const RequestHead& head) { return same_token(query_value(head.target, "token").value_or(""), token); },
              [this](httplib::Stream& stream) { router_.answer(stream); }) {
    add_routes(events, frames, std::move(status_json), limits);
  }

  ConnectionGate& gate() { return gate_; }

 private:
  void add_routes(EventQueue& events, FrameExchange& frames, std::function<std::string()> status_json,
                  const ServerLimits& limits) {
    router_.set_payload_max_length(limits.max_body_bytes);
    // Too large a body is refused by cpp-httplib with 413; the session's contract is 400 for any bad request.
    router_.set_error_handler([](const httplib::Request&, httplib::Response& res) {
      if (res.status == 413) res.status = 400;
    });
    for (const auto& [route, file] : page_files())
      router_.Get(route, [file = file](const httplib::Request&, httplib::Response& res) {
        res.set_content(file.body.data(), file.body.size(), std::string(file.type));
        res.set_header("Cache-Control", "no-store");
      });
    router_.Get("/frame", [this, &frames, wait = limits.long_poll](const httplib::Request& req, httplib::Response& res) {
      std::uint64_t after = 0;
      if (req.has_param("after")) {
        const std::string text = req.get_param_value("after");
        const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), after);
        if (ec != std::errc() || end != text.data() + text.size()) {
          res.status = 400;
          return;
        }
      }
      const bool waits = slots_.take(req.remote_addr);
      const FrameExchange::Frame f = frames.newer_than(after, waits ? wait : std::chrono::milliseconds(0));
      if (waits) slots_.give_back(req.remote_addr);
      if (!f.bytes || f.id <= after) {
        res.status = 204;  // nothing newer yet: poll again
        return;
      }
      res.set_content(*f.bytes, "image/jpeg");
      res.set_header("X-Frame", std::to_string(f.id));
      res.set_header("X-Run", f.run);
      res.set_header("Cache-Control", "no-store");
    });
    router_.Get("/status", [status_json](const httplib::Request&, httplib::Response& res) {
      res.set_content(status_json(), "application/json");
    });
    router_.Post("/events", [&events, limits](const httplib::Request& req, httplib::Response& res) {
      try {
        events.push(parse_input_events(req.body, limits.max_events, limits.max_body_bytes));
        res.status = 204;
      } catch (const InputError& e) {
        res.status = 400;
        res.set_content(std::string(e.what()) + "\n", "text/plain");
      }
    });
  }

  Router router_;
  LongPollSlots slots_;
  ConnectionGate gate_;
};

ViewServer::ViewServer(const std::string& host, int port, std::string token, EventQueue& events,
                       FrameExchange& frames, std::function<std::string()> status_json, ServerLimits limits)
    : impl_(std::make_unique<Impl>(host, port, token, events, frames, std::move(status_json), limits)),
      host_(host),
      token_(std::move(token)),
      port_(impl_->gate().port()) {}

ViewServer::~ViewServer() = default;

std::string ViewServer::url() const {
  return "http://" + host_ + ":" + std::to_string(port_) + "/?token=" + token_;
}

void ViewServer::listen() { impl_->gate().run(); }
void ViewServer::stop() { impl_->gate().stop(); }

}  // namespace flapsim::view
