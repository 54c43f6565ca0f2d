#include "core/output/view_spec.hpp"

#include <array>

#include "core/common/errors.hpp"
#include "core/common/format.hpp"

namespace flapsim {
namespace {

struct Preset {
  const char* name;
  double azimuth_deg, elevation_deg;
};
constexpr std::array<Preset, 5> kPresets = {{
    {"iso", 40, 25},
    {"front_underside", 25, -30},
    {"top", 0, 90},
    {"side", 90, 0},
    {"front", 0, 0},
}};

}  // namespace

WingField parse_wing_field(const std::string& name, const std::string& what) {
  if (const auto field = value_named(kWingFieldNames, name)) return *field;
  throw InputError(what + ": unknown field '" + name + "'; valid fields: " + joined_names(kWingFieldNames));
}

WakeStyle parse_wake_style(const std::string& name, const std::string& what) {
  if (const auto style = value_named(kWakeStyleNames, name)) return *style;
  throw InputError(what + ": unknown wake style '" + name + "'; valid styles: " + joined_names(kWakeStyleNames));
}

const std::vector<std::string>& camera_preset_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const Preset& p : kPresets) n.emplace_back(p.name);
    return n;
  }();
  return names;
}

CameraOrbit camera_preset(const std::string& name, const std::string& what) {
  for (const Preset& p : kPresets)
    if (name == p.name) return {p.azimuth_deg * kRadPerDeg, p.elevation_deg * kRadPerDeg, 1.0};
  throw InputError(what + ": unknown camera preset '" + name + "'; valid presets: " + name_list(camera_preset_names()));
}

}  // namespace flapsim
