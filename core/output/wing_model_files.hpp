// A wing model written as the files load_wing_model() reads (docs/wing-model-format.md): a refined or
// calibrated model saved for `flapsim modes`, a case's [structure] model or a later calibration.
#pragma once

#include <string>

#include "core/io/staged_output.hpp"
#include "core/model/wing_model.hpp"

namespace flapsim {

// Writes model.toml (name, file names, the wing-wide factor, the skin, the stiffness zones that hold
// elements), nodes.csv (with the root springs, if any), elements.csv, sections.toml, materials.toml and, if
// the model has an outline, outline.csv into `out`. Every number is written so that it reads back as the
// same double: reading the files gives the same model, its matrices bit for bit. `comment` (lines) heads
// model.toml, after a line naming the model it was made from.
void write_wing_model(const WingModel& model, const StagedOutput& out, const std::string& comment = "");

}  // namespace flapsim
