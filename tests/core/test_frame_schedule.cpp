// Frames sampled by simulation time: t_k = k / (fps slowdown), the last step at or before it.
#include <gtest/gtest.h>

#include <stdexcept>

#include "core/scene/frame_schedule.hpp"

using namespace flapsim::scene;

TEST(FrameSchedule, SamplesBySimulationTimeNotBySteps) {
  // dt = 1 ms, 11 steps (t = 0 .. 10 ms); 100 fps at slowdown 40: a frame every 0.25 ms.
  const auto frames = frame_schedule(1e-3, 11, 100, 40);
  ASSERT_EQ(frames.size(), 41u);  // t_k = 0, 0.25, ..., 10 ms
  EXPECT_DOUBLE_EQ(frames[5].t, 1.25e-3);
  EXPECT_EQ(frames[5].step, 1);   // the step at or before 1.25 ms
  EXPECT_EQ(frames[4].step, 1);   // 1.00 ms exactly is step 1, not step 0 by rounding
  EXPECT_EQ(frames[3].step, 0);
  EXPECT_EQ(frames.back().step, 10);
}

TEST(FrameSchedule, FewerFramesThanStepsSkipSteps) {
  // 30 fps in real time over 1 s of 1 ms steps: 31 frames, every 33rd or 34th step.
  const auto frames = frame_schedule(1e-3, 1001, 30, 1);
  ASSERT_EQ(frames.size(), 31u);
  EXPECT_EQ(frames[1].step, 33);
  EXPECT_EQ(frames[3].step, 100);
}

TEST(FrameSchedule, BadSettingsThrow) {
  EXPECT_THROW(frame_schedule(0, 10, 30, 1), std::invalid_argument);
  EXPECT_THROW(frame_schedule(1e-3, 0, 30, 1), std::invalid_argument);
  EXPECT_THROW(frame_schedule(1e-3, 10, -1, 1), std::invalid_argument);
}

TEST(FrameSchedule, DefaultSlowdownShowsABeatInOneAndAHalfSeconds) {
  EXPECT_DOUBLE_EQ(default_slowdown(0.5), 3.0);
  EXPECT_NEAR(default_slowdown(std::nullopt), 1.5 * 22.2, 1e-12);  // the moth's 45 ms beat
}
