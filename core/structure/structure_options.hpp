// What finite-element model to build from a wing model, and how many modes to find: what the `[structure]`
// section of a case gives (read by core/case/input/structure_section.hpp).
#pragma once

#include <filesystem>
#include <optional>

#include "core/common/enum_names.hpp"
#include "core/io/shipped_data.hpp"
#include "core/model/skin_model.hpp"
#include "core/model/wing_model.hpp"
#include "core/structure/dof_map.hpp"

namespace flapsim {

inline constexpr EnumNames<DofSet, 2> kDofSetNames{{{"paper", DofSet::Paper}, {"full", DofSet::Full}}};

inline constexpr int kMaxModes = 100;  // a bound on `modes`

struct StructureOptions {
  std::filesystem::path model;  // the model.toml; empty means the shipped moth (assets/moth/model.toml)
  DofSet dofs = DofSet::Paper;
  std::optional<SkinModel> skin;  // unset: the model's skin
  // Multiplies the out-of-plane stiffness of the wing outside the zones that set their own: beam EI about
  // the in-plane axis and GJ, and plate D; not EA, in-plane EI or the membrane (docs/structure.md). Unset:
  // the model's out_of_plane_stiffness_factor (the moth's: 300, Smith 1996 Table 2 after Rees 1975).
  std::optional<double> stiffness_factor;
  int modes = 4;  // lowest natural modes to find

  double factor_for(const WingModel& wing) const { return stiffness_factor.value_or(wing.out_of_plane_stiffness_factor); }
  SkinModel skin_for(const WingModel& wing) const { return skin.value_or(wing.skin); }
  std::filesystem::path model_or_moth() const { return model.empty() ? asset_path("moth/model.toml") : model; }
};

}  // namespace flapsim
