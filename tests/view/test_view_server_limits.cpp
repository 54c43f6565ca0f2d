// The session's server under clients that try to hold it (app/view/connection_gate.hpp): connections that
// trickle their head without a token, that send nothing, or that announce a body they never send, and a
// client with many long polls at once. Each test gives the server short deadlines and asserts, with
// deadlines of its own, that /status is answered while they hold on and that the server drops them in time.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "app/view/request_head.hpp"
#include "app/view/view_server.hpp"

namespace flapsim::view {
namespace {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

// A raw TCP client: what it sends goes out as given, byte for byte.
class RawClient {
 public:
  explicit RawClient(int port) : fd_(::socket(AF_INET, SOCK_STREAM, 0)) {
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(port));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    connected_ = ::connect(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
  }
  ~RawClient() { ::close(fd_); }
  RawClient(const RawClient&) = delete;
  RawClient& operator=(const RawClient&) = delete;

  bool connected() const { return connected_; }
  bool send(const std::string& text) const {
    return ::send(fd_, text.data(), text.size(), MSG_NOSIGNAL) == static_cast<ssize_t>(text.size());
  }
  // Everything the server sends until it closes the connection or `deadline` passes; `closed` says which.
  // What had come by the deadline is read even when the deadline is past on the call.
  std::string receive_until_closed(Clock::time_point deadline, bool& closed) const {
    std::string got;
    closed = false;
    for (;;) {
      pollfd p{fd_, POLLIN, 0};
      const auto left = std::chrono::duration_cast<milliseconds>(deadline - Clock::now()).count();
      if (::poll(&p, 1, static_cast<int>(std::max<long long>(left, 0))) <= 0) {
        if (Clock::now() >= deadline) break;
        continue;
      }
      char buffer[4096];
      const ssize_t n = ::recv(fd_, buffer, sizeof buffer, 0);
      if (n <= 0) {
        closed = true;
        break;
      }
      got.append(buffer, static_cast<std::size_t>(n));
    }
    return got;
  }

 private:
  int fd_;
  bool connected_ = false;
};

std::string get(const std::string& target) { return "GET " + target + " HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n"; }

class ServerUnderLoad : public ::testing::Test {
 protected:
  ServerUnderLoad() {
    limits_.request_deadline = milliseconds(400);
    limits_.long_poll = milliseconds(1500);
    limits_.workers = 4;
    limits_.long_polls_per_client = 2;
    server_ = std::make_unique<ViewServer>("127.0.0.1", 0, kToken, events_, frames_, [] { return std::string("{\"ok\":1}"); },
                                           limits_);
    thread_ = std::thread([this] { server_->listen(); });
  }
  ~ServerUnderLoad() override {
    frames_.close();
    server_->stop();
    thread_.join();
  }

  // GET /status with the token on a new connection: the status line and body, within `within`.
  std::string status_within(milliseconds within) const {
    RawClient c(server_->port());
    bool closed = false;
    if (!c.connected() || !c.send(get("/status?token=" + std::string(kToken)))) return "";
    return c.receive_until_closed(Clock::now() + within, closed);
  }

  static constexpr const char* kToken = "0123456789abcdef0123456789abcdef";
  ServerLimits limits_;
  EventQueue events_{64};
  FrameExchange frames_;
  std::unique_ptr<ViewServer> server_;
  std::thread thread_;
};

TEST_F(ServerUnderLoad, TricklingHeadsWithoutATokenHoldNoWorker) {
  // Twice as many clients as workers, each sending a header line every 50 ms and never the blank line.
  std::vector<std::unique_ptr<RawClient>> slow;
  for (int k = 0; k < 2 * limits_.workers; ++k) {
    slow.push_back(std::make_unique<RawClient>(server_->port()));
    ASSERT_TRUE(slow.back()->connected());
    ASSERT_TRUE(slow.back()->send("GET /status HTTP/1.1\r\n"));
  }
  const auto start = Clock::now();
  for (int line = 0; line < 4; ++line) {
    for (auto& c : slow) c->send("X-Slow: " + std::to_string(line) + "\r\n");
    std::this_thread::sleep_for(milliseconds(50));
  }
  // Meanwhile a client with the token is answered at once.
  EXPECT_NE(status_within(milliseconds(300)).find("{\"ok\":1}"), std::string::npos);
  // Each slow client is cut off at the request deadline (counted from its accept), not per line.
  for (auto& c : slow) {
    bool closed = false;
    const std::string answer = c->receive_until_closed(start + 3 * limits_.request_deadline, closed);
    EXPECT_TRUE(closed);
    EXPECT_EQ(answer.rfind("HTTP/1.1 408", 0), 0u) << answer;
  }
}

TEST_F(ServerUnderLoad, SilentConnectionsAndUnsentBodiesAreDroppedAtTheDeadline) {
  RawClient silent(server_->port());
  RawClient no_body(server_->port());
  ASSERT_TRUE(no_body.send("POST /events?token=" + std::string(kToken) +
                           " HTTP/1.1\r\nHost: x\r\nContent-Length: 100\r\n\r\n[{"));
  const auto deadline = Clock::now() + 3 * limits_.request_deadline;
  bool closed = false;
  EXPECT_EQ(silent.receive_until_closed(deadline, closed), "");  // nothing came: closed without an answer
  EXPECT_TRUE(closed);
  EXPECT_EQ(no_body.receive_until_closed(deadline, closed).rfind("HTTP/1.1 408", 0), 0u);
  EXPECT_TRUE(closed);
  EXPECT_EQ(events_.size(), 0u);
}

TEST_F(ServerUnderLoad, AWrongTokenIsRefusedByTheReader) {
  RawClient c(server_->port());
  ASSERT_TRUE(c.send("POST /events?token=nope HTTP/1.1\r\nHost: x\r\nContent-Length: 60000\r\n\r\n"));
  bool closed = false;
  // Refused on its head, at once, without waiting for the body it announced; closed by the deadline.
  const std::string answer = c.receive_until_closed(Clock::now() + milliseconds(200), closed);
  EXPECT_EQ(answer.rfind("HTTP/1.1 403", 0), 0u) << answer;
  c.receive_until_closed(Clock::now() + 3 * limits_.request_deadline, closed);
  EXPECT_TRUE(closed);
}

TEST_F(ServerUnderLoad, ManyLongPollsOfOneClientLeaveStatusAnswered) {
  // Fifty long polls for a frame that never comes: only long_polls_per_client of them wait.
  std::vector<std::unique_ptr<RawClient>> polls;
  for (int k = 0; k < 50; ++k) {
    polls.push_back(std::make_unique<RawClient>(server_->port()));
    ASSERT_TRUE(polls.back()->send(get("/frame?after=0&token=" + std::string(kToken))));
  }
  EXPECT_NE(status_within(milliseconds(500)).find("{\"ok\":1}"), std::string::npos);
  int answered_at_once = 0;
  const auto soon = Clock::now() + milliseconds(500);  // well before the 1.5 s long poll ends
  for (auto& c : polls) {
    bool closed = false;
    const std::string answer = c->receive_until_closed(soon, closed);
    if (closed && answer.rfind("HTTP/1.1 204", 0) == 0) ++answered_at_once;
  }
  EXPECT_EQ(answered_at_once, 50 - limits_.long_polls_per_client);
}

TEST(RequestHead, ScansWhatTheGateNeeds) {
  const auto h = scan_request_head("POST /events?token=ab&x=1 HTTP/1.1\r\nHost: x\r\ncontent-length: 12\r\n\r\n[]", 8192, 64);
  EXPECT_EQ(h.status, RequestHead::Status::Complete);
  EXPECT_EQ(h.content_length, 12u);
  EXPECT_EQ(h.head_bytes, 67u);
  EXPECT_EQ(query_value(h.target, "token"), "ab");
  EXPECT_EQ(query_value("/?tokenx=1&token=", "token"), "");
  EXPECT_FALSE(query_value("/frame", "token"));
  EXPECT_EQ(scan_request_head("GET / HTTP/1.1\r\nHost: x\r\n", 8192, 64).status, RequestHead::Status::Incomplete);
  EXPECT_EQ(scan_request_head(std::string(9000, 'a'), 8192, 64).status, RequestHead::Status::TooLarge);
  EXPECT_EQ(scan_request_head("POST / HTTP/1.1\r\nContent-Length: 65\r\n\r\n", 8192, 64).status, RequestHead::Status::TooLarge);
  for (const char* bad : {"GET / HTTP/1.1\r\nTransfer-Encoding: chunked\r\n\r\n", "GET / HTTP/1.1\r\nno colon\r\n\r\n",
                          "GET / HTTP/1.1\r\nContent-Length: 1\r\nContent-Length: 1\r\n\r\n",
                          "GET / HTTP/1.1\r\nContent-Length: -1\r\n\r\n", "get / HTTP/1.1\r\n\r\n", "GET x HTTP/1.1\r\n\r\n",
                          "GET / HTTP/2\r\n\r\n", "GET  / HTTP/1.1\r\n\r\n"})
    EXPECT_EQ(scan_request_head(bad, 8192, 64).status, RequestHead::Status::Malformed) << bad;
}

}  // namespace
}  // namespace flapsim::view
