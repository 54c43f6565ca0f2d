// Pointer events for the tests that drive the session's panels by script.
#pragma once

#include "app/view/input_event.hpp"

namespace flapsim::test_support {

inline view::InputEvent pointer(view::InputEvent::Type type, double x, double y) {
  view::InputEvent e;
  e.type = type;
  e.x = x;
  e.y = y;
  return e;
}

}  // namespace flapsim::test_support
