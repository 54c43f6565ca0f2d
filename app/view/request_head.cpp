#include "app/view/request_head.hpp"

#include <algorithm>
#include <cctype>

namespace flapsim::view {
namespace {

bool same_name(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
         });
}

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

// "GET /path?query HTTP/1.1": the target, or nothing for any other shape.
std::optional<std::string_view> request_target(std::string_view line) {
  const std::size_t first = line.find(' ');
  if (first == 0 || first == std::string_view::npos) return std::nullopt;
  const std::size_t second = line.find(' ', first + 1);
  if (second == std::string_view::npos || second == first + 1) return std::nullopt;
  if (line.substr(second + 1).rfind("HTTP/1.", 0) != 0 || line.size() != second + 9) return std::nullopt;
  const std::string_view method = line.substr(0, first);
  if (!std::all_of(method.begin(), method.end(), [](char c) { return c >= 'A' && c <= 'Z'; })) return std::nullopt;
  const std::string_view target = line.substr(first + 1, second - first - 1);
  if (target.front() != '/') return std::nullopt;
  return target;
}

}  // namespace

RequestHead scan_request_head(std::string_view received, std::size_t max_head_bytes, std::size_t max_body_bytes) {
  RequestHead head;
  const std::size_t end = received.find("\r\n\r\n");
  if (end == std::string_view::npos || end + 4 > max_head_bytes) {
    head.status = received.size() >= max_head_bytes ? RequestHead::Status::TooLarge : RequestHead::Status::Incomplete;
    return head;
  }
  head.head_bytes = end + 4;
  head.status = RequestHead::Status::Malformed;
  std::string_view rest = received.substr(0, end + 2);  // every line with its CRLF
  const std::size_t line_end = rest.find("\r\n");
  const auto target = request_target(rest.substr(0, line_end));
  if (!target) return head;
  head.target = std::string(*target);
  rest.remove_prefix(line_end + 2);
  bool has_length = false;
  while (!rest.empty()) {
    const std::size_t eol = rest.find("\r\n");
    const std::string_view line = rest.substr(0, eol);
    rest.remove_prefix(eol + 2);
    const std::size_t colon = line.find(':');
    if (colon == 0 || colon == std::string_view::npos) return head;
    const std::string_view name = line.substr(0, colon), value = trimmed(line.substr(colon + 1));
    if (same_name(name, "Transfer-Encoding")) return head;
    if (same_name(name, "Expect")) head.expects_continue = same_name(value, "100-continue");
    if (!same_name(name, "Content-Length")) continue;
    if (has_length || value.empty() || value.size() > 18 ||
        !std::all_of(value.begin(), value.end(), [](char c) { return c >= '0' && c <= '9'; }))
      return head;
    has_length = true;
    head.content_length = std::stoull(std::string(value));
  }
  head.status = head.content_length > max_body_bytes ? RequestHead::Status::TooLarge : RequestHead::Status::Complete;
  return head;
}

std::optional<std::string_view> query_value(std::string_view target, std::string_view key) {
  const std::size_t question = target.find('?');
  if (question == std::string_view::npos) return std::nullopt;
  std::string_view query = target.substr(question + 1);
  query = query.substr(0, query.find('#'));
  while (!query.empty()) {
    const std::size_t amp = query.find('&');
    const std::string_view pair = query.substr(0, amp);
    const std::size_t eq = pair.find('=');
    if (pair.substr(0, eq) == key) return eq == std::string_view::npos ? std::string_view() : pair.substr(eq + 1);
    if (amp == std::string_view::npos) break;
    query.remove_prefix(amp + 1);
  }
  return std::nullopt;
}

}  // namespace flapsim::view
