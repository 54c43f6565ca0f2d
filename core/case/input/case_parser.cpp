// load_case(): the top level of a CASE.toml, one section parser per table (core/case/input/case_sections.hpp),
// after the overrides (core/case/input/case_overrides.hpp) are set in it.
#include "core/case/input/case_overrides.hpp"
#include "core/case/input/case_sections.hpp"
#include "core/case/input/coupling_section.hpp"
#include "core/case/input/structure_section.hpp"
#include "core/common/errors.hpp"

namespace flapsim {
namespace {

// [[wing]] tables: the first becomes c.wing and c.motion, the others c.more_wings. Names are unique; all
// wings are symmetric or none is (a mirror image is the solver's per run; a one-sided wing beside a
// symmetric one is written as an explicit side = "left" wing); [motion] belongs inside each table.
void parse_wing_tables(const TomlSection& top, const std::filesystem::path& dir, CaseSpec& c) {
  if (top.has("motion"))
    top.fail("motion", "with [[wing]] tables each wing has its own [wing.motion]; remove [motion]");
  const std::vector<TomlSection> tables = top.tables_or_empty("wing");
  if (tables.empty()) top.fail("wing", "expected [wing] or at least one [[wing]] table");
  std::vector<CaseWing> wings;
  for (const TomlSection& t : tables) {
    CaseWing w = parse_wing_table(t, dir);
    // wings.csv names every wing, or each part of a wing with parts: one name for one row.
    std::vector<std::string> names{w.wing.name};
    for (const WingPartSpec& p : w.wing.parts) names.push_back(p.name);
    for (const CaseWing& other : wings) {
      if (other.wing.name == w.wing.name)
        t.fail("name", "\"" + w.wing.name + "\" is already the name of a wing (" + other.wing.where + ")");
      for (const std::string& name : names)
        for (const WingPartSpec& p : other.wing.parts)
          if (p.name == name)
            t.fail(name == w.wing.name ? "name" : "parts",
                   "\"" + name + "\" is already the name of a part of a wing (" + other.wing.where + ")");
      for (std::size_t k = 1; k < names.size(); ++k)
        if (names[k] == other.wing.name)
          t.fail("parts", "\"" + names[k] + "\" is already the name of a wing (" + other.wing.where + ")");
    }
    if (!wings.empty() && w.wing.symmetric != wings.front().wing.symmetric)
      t.fail("symmetric", "expected the first wing's " + std::string(wings.front().wing.symmetric ? "true" : "false") +
                              ": all wings are symmetric or none is (give a one-sided wing's mirror image as a "
                              "side = \"left\" wing)");
    wings.push_back(std::move(w));
  }
  c.wing = std::move(wings.front().wing);
  c.motion = std::move(wings.front().motion);
  c.more_wings.assign(std::make_move_iterator(wings.begin() + 1), std::make_move_iterator(wings.end()));
}

// One structure carries every wing of the case (one wing, or the moth's fore and hind wings, which bend as one
// plate): all right wings with one root, the structure's frame; that they move alike is checked once their
// motions are built (CaseRun).
void require_wings_on_one_structure(const TomlSection& top, const CaseSpec& c) {
  std::vector<const WingSpec*> wings{&c.wing};
  for (const CaseWing& w : c.more_wings) wings.push_back(&w.wing);
  for (const WingSpec* w : wings) {
    if (w->left)
      top.fail("structure", "carries right wings only (the mirror image follows it), the case has a side = \"left\" wing" +
                                (w->where.empty() ? std::string() : " (" + w->where + ")"));
    if (w->root != c.wing.root)
      top.fail("structure", "carries its wings in one frame: every wing's root must be the first's (" + w->where +
                                " has another), or give the case a single wing");
  }
}

}  // namespace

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
  if (top.has("wing") && !top.is_table("wing")) {
    parse_wing_tables(top, dir, c);
  } else {
    c.wing = parse_wing_section(top.table("wing"), dir);
    if (auto motion = top.optional_table("motion")) c.motion = parse_motion_section(*motion, dir);
  }
  if (c.wing.symmetric && c.flow.beta != 0)
    flow.fail("beta_deg", "a mirror-symmetric pair needs zero sideslip ([wing] symmetric = true)");
  if (auto lattice = top.optional_table("lattice")) c.lattice = parse_lattice_section(*lattice);
  if (auto loads = top.optional_table("loads")) c.loads = parse_loads_section(*loads);
  if (c.flow.speed == 0 && c.flow.reference_speed == 0 && !c.motion.periodic())
    flow.fail("speed", "0 (hover) needs a flapping wing, whose mean tip speed scales the coefficients, or "
                       "[flow] reference_speed");
  if (auto wake = top.optional_table("wake")) c.wake = parse_wake_section(*wake);
  c.time = parse_time_section(top.table("time"), c.motion);
  if (auto structure = top.optional_table("structure")) {
    require_wings_on_one_structure(top, c);
    c.structure = parse_structure_section(*structure, dir);
  }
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
