// StopRequest: a signal becomes a flag and an exception, and the handlers before it come back.
#include "core/common/stop_request.hpp"

#include <gtest/gtest.h>

#include <csignal>

namespace flapsim {
namespace {

TEST(StopRequest, TurnsSigintIntoAnExceptionAndRestoresTheHandler) {
  struct sigaction before {};
  sigaction(SIGINT, nullptr, &before);
  {
    StopRequest stop;
    EXPECT_FALSE(stop.requested());
    EXPECT_NO_THROW(stop.throw_if_requested());
    std::raise(SIGINT);
    EXPECT_TRUE(stop.requested());
    try {
      stop.throw_if_requested();
      ADD_FAILURE() << "no Interrupted thrown";
    } catch (const Interrupted& e) {
      EXPECT_EQ(e.signal(), SIGINT);
    }
    EXPECT_THROW(StopRequest(), std::logic_error);
  }
  struct sigaction after {};
  sigaction(SIGINT, nullptr, &after);
  EXPECT_EQ(after.sa_handler, before.sa_handler);
}

}  // namespace
}  // namespace flapsim
