// The session's panels driven by scripted input events, without GL or pixels: a drag on a slider changes
// its parameter, a button press toggles playback or asks for a re-run, a drag or wheel outside the panels
// orbits or zooms the camera, and the keyboard types a value into a slider.
#include <gtest/gtest.h>

#include "app/view/session_scene.hpp"
#include "app/view/ui_panels.hpp"
#include "tests/view/pointer_events.hpp"

namespace flapsim::view {
namespace {


using test_support::pointer;
InputEvent move(double x, double y) { return pointer(InputEvent::Type::PointerMove, x, y); }
InputEvent down(double x, double y) { return pointer(InputEvent::Type::PointerDown, x, y); }
InputEvent up(double x, double y) { return pointer(InputEvent::Type::PointerUp, x, y); }
InputEvent wheel(double x, double y, double dy) {
  InputEvent e = pointer(InputEvent::Type::Wheel, x, y);
  e.wheel_y = dy;
  return e;
}
InputEvent key(const std::string& name, bool is_down, bool ctrl = false) {
  InputEvent e;
  e.type = InputEvent::Type::Key;
  e.key = name;
  e.down = is_down;
  e.ctrl = ctrl;
  return e;
}
InputEvent text(const std::string& t) {
  InputEvent e;
  e.type = InputEvent::Type::Text;
  e.text = t;
  return e;
}

class UiPanelsTest : public ::testing::Test {
 protected:
  UiPanelsTest() : panels_(640, 360, 1) {
    status_.case_name = "test";
    status_.base.frequency_hz = 20;
    status_.base.flap_amplitude_deg = 30;
    status_.base.pitch_amplitude_deg = 10;
    status_.base.speed = 3;
    status_.available.frequency = status_.available.flap = status_.available.pitch = true;
    status_.end_time = 0.1;
    state_.parameters = status_.base;
    update({});  // the first frame lays the widgets out
  }

  PanelResult update(const std::vector<InputEvent>& events) {
    const PanelResult r = panels_.update(state_, status_, events);
    state_ = r.state;
    return r;
  }
  WidgetRect rect(const std::string& label) const {
    const auto it = panels_.layout().find(label);
    EXPECT_NE(it, panels_.layout().end()) << label;
    return it == panels_.layout().end() ? WidgetRect{} : it->second;
  }

  UiPanels panels_;
  SessionStatus status_;
  UiState state_;
};

TEST_F(UiPanelsTest, DraggingASliderChangesItsParameter) {
  const WidgetRect f = rect("frequency (Hz)");
  const float y = f.centre_y();
  // Grab the slider and drag it past its right end: the range's top, twice the case's frequency.
  update({move(f.centre_x(), y), down(f.centre_x(), y), move(f.x1 + 50, y), up(f.x1 + 50, y)});
  EXPECT_DOUBLE_EQ(state_.parameters.frequency_hz, 40.0);
  EXPECT_EQ(state_.parameters.speed, 3.0);  // the others stay
  update({move(f.x0 - 50, y), down(f.x0 + 1, y), move(f.x0 - 50, y), up(f.x0 - 50, y)});
  EXPECT_DOUBLE_EQ(state_.parameters.frequency_hz, 5.0);  // a quarter of it at the left end
  EXPECT_EQ(state_.orbit, kSessionOrbit);  // no camera drag from the panel
}

TEST_F(UiPanelsTest, ButtonsToggleAndRequest) {
  const WidgetRect play = rect("play");
  PanelResult r = update({move(play.centre_x(), play.centre_y()), down(play.centre_x(), play.centre_y()),
                          up(play.centre_x(), play.centre_y())});
  EXPECT_TRUE(state_.playback.playing);
  EXPECT_FALSE(r.requests.rerun);
  const WidgetRect rerun = rect("re-run");
  r = update({down(rerun.centre_x(), rerun.centre_y()), up(rerun.centre_x(), rerun.centre_y())});
  EXPECT_TRUE(r.requests.rerun);
  EXPECT_FALSE(r.requests.save_frame);
  EXPECT_TRUE(state_.playback.playing);
  EXPECT_EQ(rect("pause").x0, play.x0);  // the same button, relabelled
}

TEST_F(UiPanelsTest, DragAndWheelOutsideThePanelsMoveTheCamera) {
  const CameraOrbit before = state_.orbit;
  update({move(400, 200), down(400, 200), move(450, 180), move(500, 160), up(500, 160)});
  // 0.4 degrees a pixel at UI scale 1: right drags the azimuth down, up drags the elevation down.
  EXPECT_NEAR(state_.orbit.azimuth * kDegPerRad, before.azimuth * kDegPerRad - 0.4 * 100, 1e-9);
  EXPECT_NEAR(state_.orbit.elevation * kDegPerRad, before.elevation * kDegPerRad - 0.4 * 40, 1e-9);
  EXPECT_EQ(state_.parameters, status_.base);
  update({wheel(400, 200, 2)});
  EXPECT_NEAR(1 / state_.orbit.distance, 1.21, 1e-12);
  const WidgetRect f = rect("frequency (Hz)");
  update({wheel(f.centre_x(), f.centre_y() + 40, 1)});  // over the panel: its scroll, not the zoom
  EXPECT_NEAR(1 / state_.orbit.distance, 1.21, 1e-12);
}

TEST_F(UiPanelsTest, CtrlClickTypesAValueIntoASlider) {
  const WidgetRect u = rect("speed (m/s)");
  update({move(u.centre_x(), u.centre_y()), key("Control", true, true), down(u.centre_x(), u.centre_y()),
          up(u.centre_x(), u.centre_y()), key("Control", false)});
  // The slider is now a text field with its value selected: typing replaces it.
  update({text("4"), text("."), text("5"), key("Enter", true), key("Enter", false)});
  EXPECT_DOUBLE_EQ(state_.parameters.speed, 4.5);
}

TEST_F(UiPanelsTest, PointerMovesAloneBuildOneFrame) {
  const int before = panels_.frames_built();
  update({move(10, 10), move(20, 20), move(30, 30)});
  EXPECT_EQ(panels_.frames_built() - before, 1);  // moves only: the drawn frame
}

// The panel at the session's sizes with every section showing (four modes, a failed run's message, a
// save's message, the force readout): each widget with its label, and each text, lies inside the panel's
// content region, so no label is cut at its right edge and nothing is below the frame (issue 14).
TEST(UiPanelsLayout, EverythingFitsThePanelAt1280x720And960x540) {
  SessionStatus status;
  status.case_name = "manduca_forced";
  status.base = {22.2, 57.5, 17.8, 20.0, 3.36, 300.0, WakeModel::free, WingCondition::Forced};
  status.available = {true, true, true, true, true};
  status.run = {RunProgress::State::Failed, 3, 40, 145,
                "step 40 (t = 0.0453 s): the free-wing iteration did not converge in 30 iterations"};
  status.end_time = 0.0453;
  status.modes = {"1st bending, 19.3 Hz", "1st torsion, 35.4 Hz", "2nd bending, 80.6 Hz", "2nd torsion, 112.5 Hz"};
  status.video = true;
  status.message = "saved out/manduca_forced/sequence-0000/frames";
  status.readout = "step 40  F_vert -12.34 mN  F_horiz 5.67 mN";
  UiState state;
  state.parameters = status.base;
  for (const auto& [width, height] : {std::pair{1280, 720}, std::pair{960, 540}}) {
    SCOPED_TRACE(std::to_string(width) + "x" + std::to_string(height));
    UiPanels panels(width, height, 1);
    panels.update(state, status, {});
    const WidgetRect c = panels.content();
    EXPECT_LE(c.x1, kPanelWidthFraction * width);
    EXPECT_LE(c.y1, height);
    // Every widget the session's tests and scripts aim at is there, with its label.
    for (const char* label : {"frequency (Hz)", "stiffness factor", "wake model", "free wing", "re-run", "play", "|<",
                              "time (s)", "beats / s", "field", "veins", "mode shapes", "mode", "mode scale", "zoom",
                              "MP4", "message", "run message", "readout"})
      EXPECT_EQ(panels.extents().count(label), 1u) << label;
    for (const auto& [label, r] : panels.extents()) {
      EXPECT_GE(r.x0, c.x0 - 0.5f) << label;
      EXPECT_LE(r.x1, c.x1 + 0.5f) << label << " is cut at the panel's right edge";
      EXPECT_LE(r.y1, c.y1 + 0.5f) << label << " is below the frame";
    }
  }
}

}  // namespace
}  // namespace flapsim::view
