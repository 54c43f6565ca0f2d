// What a picture of the wings shows and where it looks from, by name: the colour field of the wing and the
// camera's orbit. The names are the vocabulary of the command line (--field, --camera), of a case's
// [render] section and of the interactive session; the scene builders (core/scene/) draw with them.
#pragma once

#include <string>
#include <vector>

#include "core/common/enum_names.hpp"
#include "core/common/units.hpp"

namespace flapsim {

enum class WingField { DeltaCp, Circulation, Deflection, None };
inline constexpr EnumNames<WingField, 4> kWingFieldNames{{{"delta_cp", WingField::DeltaCp},
                                                          {"circulation", WingField::Circulation},
                                                          {"deflection", WingField::Deflection},
                                                          {"none", WingField::None}}};

// Throws InputError "<what>: unknown field ..." listing the names.
WingField parse_wing_field(const std::string& name, const std::string& what);

// How the lattice wake is drawn: its ring edges as lines coloured by the mean circulation of the rings
// either side (the default), or its rings as translucent, lit surfaces coloured by their circulation,
// with the wake's colour bar.
enum class WakeStyle { Lines, Surfaces };
inline constexpr EnumNames<WakeStyle, 2> kWakeStyleNames{{{"lines", WakeStyle::Lines}, {"surfaces", WakeStyle::Surfaces}}};

// Throws InputError "<what>: unknown wake style ..." listing the names.
WakeStyle parse_wake_style(const std::string& name, const std::string& what);

// Where the camera looks from, about the centre of what it frames: azimuth 0 is from ahead (-x, the way
// the moth faces), positive towards the right wing (+y); elevation positive from above (+z). The one orbit
// of `flapsim render`, the figures and the session (which shows it in degrees, with zoom = 1 / distance).
struct CameraOrbit {
  double azimuth = 40 * kRadPerDeg;    // rad
  double elevation = 25 * kRadPerDeg;  // rad
  double distance = 1;  // multiple of the distance at which the framed bounds just fill the view

  bool operator==(const CameraOrbit&) const = default;
};

// "iso" (the default, CameraOrbit{}: ahead, right and above), "front_underside" (Fig. 5: ahead and below,
// looking at the wake), "top", "side" (from the right), "front". Throws InputError "<what>: ..." listing them.
const std::vector<std::string>& camera_preset_names();
CameraOrbit camera_preset(const std::string& name, const std::string& what);

}  // namespace flapsim
