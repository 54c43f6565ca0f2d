// Numbers of the CSV files a run writes. A float column is written as floats throughout ("0.0", never
// "0"), so a reader such as pandas gives the column one dtype, in the shortest form that reads back to the
// same double, so nothing of the computed value is lost (and the same inputs give the same bytes).
#pragma once

#include <string>

namespace flapsim {

// "0.0", "0.0147", "1e-05", "-2.5e+20", "100.0": shortest round trip (std::to_chars), with ".0" added
// where that form would read as an integer.
std::string csv_float(double value);

}  // namespace flapsim
