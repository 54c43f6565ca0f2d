// The case's parameters as the rows of a picture's panel (the frames of `flapsim render`, the wake figure).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/case/case_spec.hpp"

namespace flapsim {

// case, frequency, one row per amplitude (half the peak-to-peak of each root angle over a period,
// degrees; heave: mm; pitch: degrees), speed, stiffness factor, wake model, wing (forced or free).
std::vector<std::pair<std::string, std::string>> case_panel_rows(const CaseSpec& spec);

}  // namespace flapsim
