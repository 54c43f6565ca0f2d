// The wake figure's glue (Fig. 5): the shipped forced moth case, after one wing beat.
#pragma once

#include "core/scene/scene.hpp"

namespace flapsim::app {

scene::Scene wake_figure();  // app/figure_wake.cpp

}  // namespace flapsim::app
