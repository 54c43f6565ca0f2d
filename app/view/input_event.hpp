// Pointer, wheel, keyboard and text events as a browser sends them (JSON), and the bounded queue they
// wait in until the session's next frame. Coordinates are image pixels from the top-left corner.
#pragma once

#include <condition_variable>
#include <chrono>
#include <cstddef>
#include <deque>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace flapsim::view {

struct InputEvent {
  enum class Type { PointerMove, PointerDown, PointerUp, Wheel, Key, Text };
  Type type = Type::PointerMove;
  double x = 0, y = 0;              // pointer events, px
  int button = 0;                   // 0 left, 1 middle, 2 right (DOM MouseEvent.button)
  double wheel_x = 0, wheel_y = 0;  // wheel: steps, positive y scrolls up (away from the user)
  std::string key;                  // key: DOM KeyboardEvent.key ("ArrowLeft", "Enter", "a", ...)
  bool down = false;                // key: pressed (true) or released
  bool ctrl = false, shift = false, alt = false;  // key: modifiers
  std::string text;                 // text: UTF-8 characters typed

  bool operator==(const InputEvent&) const = default;
};

// One event: {"type": "move"|"down"|"up", "x", "y"[, "button"]}, {"type": "wheel", "x", "y", "dx", "dy"},
// {"type": "key", "key", "down"[, "ctrl", "shift", "alt"]}, {"type": "text", "text"}. Throws InputError
// naming the field for anything else.
InputEvent parse_input_event(const nlohmann::json& event);
// A JSON array of events, at most `max_events` and `max_bytes` of text. Throws InputError if the text
// is not such an array.
std::vector<InputEvent> parse_input_events(std::string_view body, std::size_t max_events, std::size_t max_bytes);

// Thread-safe, holding at most `capacity` events: a pointer move right after another move replaces it
// (only the latest position matters), and when full the oldest event is dropped, so a flood of events
// cannot grow memory.
class EventQueue {
 public:
  explicit EventQueue(std::size_t capacity);

  void push(const InputEvent& event);
  void push(const std::vector<InputEvent>& events);
  // Every waiting event, oldest first; empty after `timeout` without one.
  std::vector<InputEvent> take(std::chrono::milliseconds timeout);
  std::vector<InputEvent> take() { return take(std::chrono::milliseconds(0)); }
  // Wakes a waiting take() early (e.g. to stop).
  void notify();

  std::size_t size() const;
  std::size_t dropped() const;  // events lost to a full queue so far

 private:
  void push_locked(const InputEvent& event);

  std::size_t capacity_;
  mutable std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<InputEvent> events_;
  std::size_t dropped_ = 0;
  bool notified_ = false;
};

}  // namespace flapsim::view
