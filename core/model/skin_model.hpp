// How the skin elements carry load: a property of a model (model.toml `skin`, the skin its stiffness
// factors were set for) that a case's [structure] section or `flapsim modes --skin` may override.
#pragma once

#include "core/common/enum_names.hpp"

namespace flapsim {

enum class SkinModel {
  Membrane,  // Smith (1996): plane-stress membranes; out of plane the skin carries mass only
  Plate,     // membranes plus DKT plate bending, so the skin also carries out-of-plane stiffness
};
inline constexpr EnumNames<SkinModel, 2> kSkinModelNames{{{"membrane", SkinModel::Membrane}, {"plate", SkinModel::Plate}}};

}  // namespace flapsim
