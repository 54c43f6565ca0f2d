// The head of an HTTP/1.1 request as the session's server reads it off the socket, before any worker or
// handler sees the request: where the head ends, the request target (for the token) and how long the body
// is. Only what the server needs to decide to read on, refuse, or hand the whole request to a worker; the
// full parse is cpp-httplib's, on the complete request.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace flapsim::view {

struct RequestHead {
  enum class Status {
    Incomplete,  // no blank line yet: read on
    Complete,    // head_bytes and content_length are set
    Malformed,   // not an HTTP/1.x request line and headers, or a body we do not take (chunked)
    TooLarge,    // the head or the announced body is over its limit
  };
  Status status = Status::Incomplete;
  std::size_t head_bytes = 0;      // up to and including the blank line
  std::size_t content_length = 0;  // the body's, from Content-Length (0 without one)
  std::string target;              // the request target: "/frame?after=3&token=..."
  bool expects_continue = false;   // "Expect: 100-continue": the client waits before it sends the body
};

// Scans the bytes received so far. A head longer than `max_head_bytes` or a Content-Length above
// `max_body_bytes` is TooLarge; a Transfer-Encoding, a second or non-numeric Content-Length, or a line
// that is not "Name: value" is Malformed.
RequestHead scan_request_head(std::string_view received, std::size_t max_head_bytes, std::size_t max_body_bytes);

// The raw (not percent-decoded) value of `key` in the query of a request target, if present.
std::optional<std::string_view> query_value(std::string_view target, std::string_view key);

}  // namespace flapsim::view
