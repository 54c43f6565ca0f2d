// load_case(): the top level of a CASE.toml, one section parser per table (core/case/input/case_sections.hpp),
// after the overrides (core/case/input/case_overrides.hpp) are set in it.
#include "core/case/input/case_overrides.hpp"
#include "core/case/input/case_sections.hpp"
#include "core/case/input/coupling_section.hpp"
#include "core/case/input/structure_section.hpp"
#include "core/common/errors.hpp"

namespace flapsim {

CaseSpec parse_case(std::string_view text, const std::filesystem::path& file, const CaseOverrides& overrides) {
  toml::table root = parse_toml_text(text, file.string());
  apply_case_overrides(root, overrides, file.string());
  const TomlSection top(root, file.string(), "");
  const std::filesystem::path dir = file.parent_path();

  CaseSpec c;
  c.file = file;
  c.name = top.optional_string("name").value_or(file.stem().string());
  top.optional_string("description");
  for (const char* section :
       {"flow", "wing", "lattice", "loads", "motion", "wake", "time", "structure", "coupling", "render"})
    top.has(section);
  top.reject_unknown_keys();  // a misspelt section is named before it is reported missing

  const TomlSection flow = top.table("flow");
  c.flow = parse_flow_section(flow);
  c.wing = parse_wing_section(top.table("wing"), dir);
  if (c.wing.symmetric && c.flow.beta != 0)
    flow.fail("beta_deg", "a mirror-symmetric pair needs zero sideslip ([wing] symmetric = true)");
  if (auto lattice = top.optional_table("lattice")) c.lattice = parse_lattice_section(*lattice);
  if (auto loads = top.optional_table("loads")) c.loads = parse_loads_section(*loads);
  if (auto motion = top.optional_table("motion")) c.motion = parse_motion_section(*motion, dir);
  if (c.flow.speed == 0 && c.flow.reference_speed == 0 && !c.motion.periodic())
    flow.fail("speed", "0 (hover) needs a flapping wing, whose mean tip speed scales the coefficients, or "
                       "[flow] reference_speed");
  if (auto wake = top.optional_table("wake")) c.wake = parse_wake_section(*wake);
  c.time = parse_time_section(top.table("time"), c.motion);
  if (auto structure = top.optional_table("structure")) c.structure = parse_structure_section(*structure, dir);
  if (auto coupling = top.optional_table("coupling")) {
    if (!c.structure) top.fail("coupling", "needs a [structure] section: the wing's finite-element model");
    c.coupling = parse_coupling_section(*coupling);
    if (c.coupling.condition == WingCondition::Free && c.motion.kind != MotionKind::RootAngles)
      coupling->fail("wing", "a free wing is driven at the root: [motion] kind must be \"root_angles\"");
  }
  if (auto render = top.optional_table("render")) c.render = parse_render_section(*render);
  return c;
}

CaseSpec parse_case(std::string_view text, const std::filesystem::path& file) { return parse_case(text, file, {}); }

CaseSpec load_case(const std::filesystem::path& case_toml) { return load_case(case_toml, {}); }

}  // namespace flapsim
