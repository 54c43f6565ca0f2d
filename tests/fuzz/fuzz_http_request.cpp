// libFuzzer target: the bytes a client sends the session's server. scan_request_head() must classify them,
// and a complete request's body goes through parse_input_events() as POST /events would take it: events
// or InputError.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "app/view/input_event.hpp"
#include "app/view/request_head.hpp"
#include "core/common/errors.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace flapsim::view;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const RequestHead head = scan_request_head(bytes, 8 * 1024, 64 * 1024);
  (void)query_value(head.target, "token");
  if (head.status != RequestHead::Status::Complete) return 0;
  const std::string_view body = bytes.substr(head.head_bytes, head.content_length);
  try {
    (void)parse_input_events(body, 1024, 64 * 1024);
  } catch (const flapsim::InputError&) {
  }
  return 0;
}
