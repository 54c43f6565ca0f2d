#include "app/view/input_event.hpp"

#include <cmath>

#include "core/common/errors.hpp"

namespace flapsim::view {
namespace {

double number_field(const nlohmann::json& e, const char* key) {
  const auto it = e.find(key);
  if (it == e.end() || !it->is_number() || !std::isfinite(it->get<double>()))
    throw InputError(std::string("event.") + key, 0, "expected a finite number");
  return it->get<double>();
}

bool bool_field(const nlohmann::json& e, const char* key, bool fallback) {
  const auto it = e.find(key);
  if (it == e.end()) return fallback;
  if (!it->is_boolean()) throw InputError(std::string("event.") + key, 0, "expected true or false");
  return it->get<bool>();
}

std::string string_field(const nlohmann::json& e, const char* key) {
  const auto it = e.find(key);
  if (it == e.end() || !it->is_string() || it->get_ref<const std::string&>().empty() ||
      it->get_ref<const std::string&>().size() > 32)
    throw InputError(std::string("event.") + key, 0, "expected a string of 1 to 32 bytes");
  return it->get<std::string>();
}

}  // namespace

InputEvent parse_input_event(const nlohmann::json& e) {
  if (!e.is_object()) throw InputError("event", 0, "expected an object");
  const auto type_it = e.find("type");
  if (type_it == e.end() || !type_it->is_string()) throw InputError("event.type", 0, "expected a string");
  const std::string type = type_it->get<std::string>();
  InputEvent ev;
  if (type == "move" || type == "down" || type == "up" || type == "wheel") {
    ev.x = number_field(e, "x");
    ev.y = number_field(e, "y");
  }
  if (type == "move") {
    ev.type = InputEvent::Type::PointerMove;
  } else if (type == "down" || type == "up") {
    ev.type = type == "down" ? InputEvent::Type::PointerDown : InputEvent::Type::PointerUp;
    ev.button = e.contains("button") ? static_cast<int>(number_field(e, "button")) : 0;
    if (ev.button < 0 || ev.button > 2) throw InputError("event.button", 0, "expected 0, 1 or 2");
  } else if (type == "wheel") {
    ev.type = InputEvent::Type::Wheel;
    ev.wheel_x = e.contains("dx") ? number_field(e, "dx") : 0.0;
    ev.wheel_y = number_field(e, "dy");
  } else if (type == "key") {
    ev.type = InputEvent::Type::Key;
    ev.key = string_field(e, "key");
    const auto down = e.find("down");
    if (down == e.end() || !down->is_boolean()) throw InputError("event.down", 0, "expected true or false");
    ev.down = down->get<bool>();
    ev.ctrl = bool_field(e, "ctrl", false);
    ev.shift = bool_field(e, "shift", false);
    ev.alt = bool_field(e, "alt", false);
  } else if (type == "text") {
    ev.type = InputEvent::Type::Text;
    ev.text = string_field(e, "text");
  } else {
    throw InputError("event.type", 0, "expected move, down, up, wheel, key or text, not \"" + type + "\"");
  }
  return ev;
}

std::vector<InputEvent> parse_input_events(std::string_view body, std::size_t max_events, std::size_t max_bytes) {
  if (body.size() > max_bytes)
    throw InputError("events", 0, "expected at most " + std::to_string(max_bytes) + " bytes");
  const nlohmann::json doc = nlohmann::json::parse(body, nullptr, /*allow_exceptions=*/false);
  if (!doc.is_array()) throw InputError("events", 0, "expected a JSON array of events");
  if (doc.size() > max_events)
    throw InputError("events", 0, "expected at most " + std::to_string(max_events) + " events");
  std::vector<InputEvent> events;
  events.reserve(doc.size());
  for (const nlohmann::json& e : doc) events.push_back(parse_input_event(e));
  return events;
}

EventQueue::EventQueue(std::size_t capacity) : capacity_(capacity) {
  if (capacity == 0) throw InputError("event queue", 0, "expected a capacity of at least one event");
}

void EventQueue::push_locked(const InputEvent& event) {
  if (event.type == InputEvent::Type::PointerMove && !events_.empty() &&
      events_.back().type == InputEvent::Type::PointerMove) {
    events_.back() = event;
    return;
  }
  if (events_.size() == capacity_) {
    events_.pop_front();
    ++dropped_;
  }
  events_.push_back(event);
}

void EventQueue::push(const InputEvent& event) { push(std::vector<InputEvent>{event}); }

void EventQueue::push(const std::vector<InputEvent>& events) {
  {
    std::lock_guard lock(mutex_);
    for (const InputEvent& e : events) push_locked(e);
  }
  ready_.notify_all();
}

std::vector<InputEvent> EventQueue::take(std::chrono::milliseconds timeout) {
  std::unique_lock lock(mutex_);
  ready_.wait_for(lock, timeout, [&] { return !events_.empty() || notified_; });
  notified_ = false;
  std::vector<InputEvent> out(events_.begin(), events_.end());
  events_.clear();
  return out;
}

void EventQueue::notify() {
  {
    std::lock_guard lock(mutex_);
    notified_ = true;
  }
  ready_.notify_all();
}

std::size_t EventQueue::size() const {
  std::lock_guard lock(mutex_);
  return events_.size();
}

std::size_t EventQueue::dropped() const {
  std::lock_guard lock(mutex_);
  return dropped_;
}

}  // namespace flapsim::view
