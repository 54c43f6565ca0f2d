#include "app/view/view_server.hpp"

#include <httplib.h>

#include <charconv>
#include <cstdio>
#include <random>

#include "app/view/view_page.hpp"
#include "core/common/errors.hpp"

namespace flapsim::view {
namespace {

constexpr auto kLongPoll = std::chrono::seconds(2);

// Compares in time independent of where the strings differ.
bool same_token(const std::string& given, const std::string& token) {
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

ViewServer::ViewServer(const std::string& host, int port, std::string token, EventQueue& events,
                       FrameExchange& frames, std::function<std::string()> status_json, ServerLimits limits)
    : server_(std::make_unique<httplib::Server>()), host_(host), token_(std::move(token)) {
  server_->set_payload_max_length(limits.max_body_bytes);
  server_->set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
    if (same_token(req.get_param_value("token"), token_)) return httplib::Server::HandlerResponse::Unhandled;
    res.status = 403;  // and nothing else
    return httplib::Server::HandlerResponse::Handled;
  });
  // Too large a body is refused by cpp-httplib with 413; the session's contract is 400 for any bad request.
  server_->set_error_handler([](const httplib::Request&, httplib::Response& res) {
    if (res.status == 413) res.status = 400;
  });
  for (const auto& [route, file] : page_files())
    server_->Get(route, [file = file](const httplib::Request&, httplib::Response& res) {
      res.set_content(file.body.data(), file.body.size(), std::string(file.type));
      res.set_header("Cache-Control", "no-store");
    });
  server_->Get("/frame", [&frames](const httplib::Request& req, httplib::Response& res) {
    std::uint64_t after = 0;
    if (req.has_param("after")) {
      const std::string text = req.get_param_value("after");
      const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), after);
      if (ec != std::errc() || end != text.data() + text.size()) {
        res.status = 400;
        return;
      }
    }
    const FrameExchange::Frame f = frames.newer_than(after, kLongPoll);
    if (!f.bytes || f.id <= after) {
      res.status = 204;  // nothing newer yet: poll again
      return;
    }
    res.set_content(*f.bytes, "image/jpeg");
    res.set_header("X-Frame", std::to_string(f.id));
    res.set_header("X-Run", f.run);
    res.set_header("Cache-Control", "no-store");
  });
  server_->Get("/status", [status_json](const httplib::Request&, httplib::Response& res) {
    res.set_content(status_json(), "application/json");
  });
  server_->Post("/events", [&events, limits](const httplib::Request& req, httplib::Response& res) {
    try {
      events.push(parse_input_events(req.body, limits.max_events, limits.max_body_bytes));
      res.status = 204;
    } catch (const InputError& e) {
      res.status = 400;
      res.set_content(std::string(e.what()) + "\n", "text/plain");
    }
  });
  port_ = port == 0 ? server_->bind_to_any_port(host) : (server_->bind_to_port(host, port) ? port : -1);
  if (port_ <= 0) throw InputError("--port", 0, "cannot listen on " + host + ":" + std::to_string(port));
}

ViewServer::~ViewServer() = default;

std::string ViewServer::url() const {
  return "http://" + host_ + ":" + std::to_string(port_) + "/?token=" + token_;
}

void ViewServer::listen() { server_->listen_after_bind(); }
void ViewServer::stop() { server_->stop(); }

}  // namespace flapsim::view
