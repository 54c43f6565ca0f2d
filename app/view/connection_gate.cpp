#include "app/view/connection_gate.hpp"

#include <arpa/inet.h>
#include <netdb.h>
#include <poll.h>
#include <sys/eventfd.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>
#include <vector>

#include "core/common/errors.hpp"

namespace flapsim::view {
namespace {

using Clock = std::chrono::steady_clock;

constexpr std::string_view kForbidden = "HTTP/1.1 403 Forbidden\r\nContent-Length: 0\r\nConnection: close\r\n\r\n";
constexpr std::string_view kBadRequest = "HTTP/1.1 400 Bad Request\r\nContent-Length: 0\r\nConnection: close\r\n\r\n";
constexpr std::string_view kTimedOut = "HTTP/1.1 408 Request Timeout\r\nContent-Length: 0\r\nConnection: close\r\n\r\n";
constexpr std::string_view kContinue = "HTTP/1.1 100 Continue\r\n\r\n";

int milliseconds_until(Clock::time_point t) {
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(t - Clock::now()).count();
  return static_cast<int>(std::clamp<long long>(left, 0, 60'000));
}

// A short answer from the reader itself: one non-blocking send, as much as the socket takes.
void send_now(int fd, std::string_view text) { (void)::send(fd, text.data(), text.size(), MSG_NOSIGNAL | MSG_DONTWAIT); }

// Ends a connection after its answer: no more writes, then close.
void finish(int fd) {
  ::shutdown(fd, SHUT_WR);
  ::close(fd);
}

std::string address_of(const sockaddr_storage& a, int& port) {
  char text[INET6_ADDRSTRLEN] = "";
  if (a.ss_family == AF_INET) {
    const auto& v4 = reinterpret_cast<const sockaddr_in&>(a);
    inet_ntop(AF_INET, &v4.sin_addr, text, sizeof text);
    port = ntohs(v4.sin_port);
  } else if (a.ss_family == AF_INET6) {
    const auto& v6 = reinterpret_cast<const sockaddr_in6&>(a);
    inet_ntop(AF_INET6, &v6.sin6_addr, text, sizeof text);
    port = ntohs(v6.sin6_port);
  }
  return text;
}

// A complete request, read back from memory by cpp-httplib; its answer written to the socket within a deadline.
class ReceivedRequest final : public httplib::Stream {
 public:
  ReceivedRequest(int fd, std::string request, Clock::time_point write_deadline)
      : fd_(fd), request_(std::move(request)), write_deadline_(write_deadline) {}

  bool is_readable() const override { return read_ < request_.size(); }
  bool is_writable() const override { return Clock::now() < write_deadline_; }
  ssize_t read(char* ptr, size_t size) override {
    const std::size_t n = std::min(size, request_.size() - read_);
    std::copy_n(request_.data() + read_, n, ptr);
    read_ += n;
    return static_cast<ssize_t>(n);
  }
  ssize_t write(const char* ptr, size_t size) override {
    std::size_t sent = 0;
    while (sent < size) {
      const ssize_t n = ::send(fd_, ptr + sent, size - sent, MSG_NOSIGNAL | MSG_DONTWAIT);
      if (n > 0) {
        sent += static_cast<std::size_t>(n);
        continue;
      }
      if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) return -1;
      const int wait = milliseconds_until(write_deadline_);
      if (wait == 0) return -1;  // a client that does not read its answer loses it
      pollfd p{fd_, POLLOUT, 0};
      ::poll(&p, 1, wait);
    }
    return static_cast<ssize_t>(size);
  }
  void get_remote_ip_and_port(std::string& ip, int& port) const override {
    sockaddr_storage a{};
    socklen_t n = sizeof a;
    port = 0;
    ip = ::getpeername(fd_, reinterpret_cast<sockaddr*>(&a), &n) == 0 ? address_of(a, port) : "";
  }
  void get_local_ip_and_port(std::string& ip, int& port) const override {
    sockaddr_storage a{};
    socklen_t n = sizeof a;
    port = 0;
    ip = ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &n) == 0 ? address_of(a, port) : "";
  }
  socket_t socket() const override { return fd_; }

 private:
  int fd_;
  std::string request_;
  std::size_t read_ = 0;
  Clock::time_point write_deadline_;
};

// A connection being read: what came so far and when its whole request must have come.
struct Reading {
  int fd;
  Clock::time_point deadline;
  std::string received;
  bool continued = false;  // "100 Continue" sent
  bool refused = false;    // answered by the reader: what still comes is read and dropped until the client
                           // closes or the deadline passes, so that closing with unread data (a reset)
                           // cannot destroy the answer before the client reads it
};

struct Job {
  int fd;
  std::string request;
};

// Complete requests waiting for a worker; shut() lets the workers finish what they hold and go.
class JobQueue {
 public:
  void push(Job job) {
    {
      std::lock_guard lock(mutex_);
      jobs_.push_back(std::move(job));
    }
    ready_.notify_one();
  }
  bool pop(Job& job) {
    std::unique_lock lock(mutex_);
    ready_.wait(lock, [&] { return shut_ || !jobs_.empty(); });
    if (jobs_.empty()) return false;
    job = std::move(jobs_.front());
    jobs_.pop_front();
    return true;
  }
  void shut() {
    {
      std::lock_guard lock(mutex_);
      shut_ = true;
      for (const Job& j : jobs_) ::close(j.fd);
      jobs_.clear();
    }
    ready_.notify_all();
  }

 private:
  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<Job> jobs_;
  bool shut_ = false;
};

}  // namespace

ConnectionGate::ConnectionGate(const std::string& host, int port, GateLimits limits, Authorise authorise, Answer answer)
    : limits_(limits), authorise_(std::move(authorise)), answer_(std::move(answer)) {
  const auto fail = [&] { throw InputError("--port", 0, "cannot listen on " + host + ":" + std::to_string(port)); };
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = AI_PASSIVE | AI_NUMERICSERV;
  addrinfo* found = nullptr;
  if (::getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &found) != 0 || !found) fail();
  listen_fd_ = ::socket(found->ai_family, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  const int yes = 1;
  const bool bound = listen_fd_ >= 0 && ::setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes) == 0 &&
                     ::bind(listen_fd_, found->ai_addr, found->ai_addrlen) == 0 && ::listen(listen_fd_, 64) == 0;
  ::freeaddrinfo(found);
  sockaddr_storage local{};
  socklen_t size = sizeof local;
  if (!bound || ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&local), &size) != 0) {
    if (listen_fd_ >= 0) ::close(listen_fd_);
    fail();
  }
  address_of(local, port_);
  wake_fd_ = ::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
}

ConnectionGate::~ConnectionGate() {
  ::close(listen_fd_);
  ::close(wake_fd_);
}

void ConnectionGate::stop() {
  stopping_ = true;
  const std::uint64_t one = 1;
  (void)::write(wake_fd_, &one, sizeof one);
}

void ConnectionGate::run() {
  JobQueue jobs;
  std::vector<std::thread> workers;
  for (int k = 0; k < limits_.workers; ++k)
    workers.emplace_back([&] {
      Job job;
      while (jobs.pop(job)) {
        ReceivedRequest stream(job.fd, std::move(job.request), Clock::now() + limits_.write_deadline);
        answer_(stream);
        finish(job.fd);
      }
    });

  std::vector<Reading> reading;  // oldest first
  const std::size_t most_bytes = limits_.max_head_bytes + limits_.max_body_bytes;
  // What to do with a connection after it has read: false when it is done with (answered, handed on, closed).
  const auto refuse = [](Reading& r, std::string_view answer) {
    send_now(r.fd, answer);
    ::shutdown(r.fd, SHUT_WR);
    r.refused = true;
    r.received.clear();
    return true;
  };
  const auto examine = [&](Reading& r) {
    const RequestHead head = scan_request_head(r.received, limits_.max_head_bytes, limits_.max_body_bytes);
    if (head.status == RequestHead::Status::Incomplete) return true;
    if (head.status != RequestHead::Status::Complete) return refuse(r, kBadRequest);
    if (!authorise_(head)) return refuse(r, kForbidden);
    const std::size_t whole = head.head_bytes + head.content_length;
    if (r.received.size() < whole) {
      if (head.expects_continue && !r.continued) send_now(r.fd, kContinue), r.continued = true;
      return true;
    }
    r.received.resize(whole);  // anything after it is not read: one request a connection
    jobs.push({r.fd, std::move(r.received)});
    return false;
  };

  std::vector<pollfd> polled;
  while (!stopping_) {
    polled.assign({{wake_fd_, POLLIN, 0}, {listen_fd_, POLLIN, 0}});
    Clock::time_point next = Clock::now() + std::chrono::seconds(60);
    for (const Reading& r : reading) {
      polled.push_back({r.fd, POLLIN, 0});
      next = std::min(next, r.deadline);
    }
    if (::poll(polled.data(), polled.size(), milliseconds_until(next)) < 0 && errno != EINTR) break;
    if (polled[0].revents) {
      std::uint64_t count;
      (void)::read(wake_fd_, &count, sizeof count);
    }
    // Reads first (the accepted ones below are not in `polled`), then the deadlines, then new connections.
    std::vector<Reading> still;
    for (std::size_t k = 0; k < reading.size(); ++k) {
      Reading& r = reading[k];
      bool open = true;
      if (polled[k + 2].revents) {
        char buffer[16 * 1024];
        const ssize_t n = ::recv(r.fd, buffer, std::min(sizeof buffer, most_bytes + 1 - r.received.size()), 0);
        if (n > 0) {
          if (!r.refused) {  // a refused client's bytes are dropped: its answer is out
            r.received.append(buffer, static_cast<std::size_t>(n));
            open = examine(r);
          }
        } else if (n == 0 || (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)) {
          ::close(r.fd);
          open = false;
        }
      }
      if (open && Clock::now() >= r.deadline) {
        if (!r.received.empty() && !r.refused) send_now(r.fd, kTimedOut);
        finish(r.fd);
        open = false;
      }
      if (open) still.push_back(std::move(r));
    }
    reading = std::move(still);
    if (polled[1].revents) {
      for (int fd; (fd = ::accept4(listen_fd_, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC)) >= 0;) {
        if (reading.size() >= limits_.max_connections) {
          ::close(reading.front().fd);
          reading.erase(reading.begin());
        }
        reading.push_back({fd, Clock::now() + limits_.request_deadline, {}, false});
      }
    }
  }
  for (const Reading& r : reading) ::close(r.fd);
  jobs.shut();
  for (std::thread& w : workers) w.join();
}

}  // namespace flapsim::view
