// The root angles over one wing beat, after the paper's Fig. 4 (whose curves are lost; the shipped
// kinematics are a documented substitute, assets/kinematics/README.md): flap φ, pitch θ, lead-lag ψ and
// the root-to-tip twist, in degrees against t/T, the downstroke (φ decreasing) shaded.
#pragma once

#include <string>
#include <vector>

#include "core/kinematics/motion.hpp"
#include "core/scene/plot_figure.hpp"

namespace flapsim::scene {

// Spans of t/T in [0, 1] where phi decreases, its rate's sign changes placed by linear interpolation
// between `samples` evenly spaced samples of one period.
std::vector<AxisRange> downstroke_bands(const PeriodicSignal& phi, int samples = 400);

// phi, theta, psi (and the twist when there is one), `samples` + 1 points over t/T in [0, 1].
PlotFigure roots_plot(const std::string& name, const RootAngleSignals& angles, double frequency_hz, int samples = 200);

}  // namespace flapsim::scene
