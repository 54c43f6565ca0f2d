#include "core/case/input/sweep_file.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "core/case/input/toml_section.hpp"
#include "core/common/errors.hpp"
#include "core/common/format.hpp"
#include "core/output/sweep_table.hpp"

namespace flapsim {
namespace {

int line_of(const toml::node& node) { return static_cast<int>(node.source().begin.line); }

// Every value under [vary] by its dotted key: `flow.speed = [...]` (a nested table) and `"flow.speed" = [...]`
// (a quoted key) alike.
void collect_keys(const toml::table& table, const std::string& prefix, std::vector<SweepKey>& keys) {
  for (const auto& [name, node] : table) {
    const std::string key = prefix + std::string(name.str());
    if (const toml::table* sub = node.as_table())
      collect_keys(*sub, key + ".", keys);
    else
      keys.push_back({key, node.is_array() ? *node.as_array() : toml::array{}, line_of(node)});
  }
}

// The ratio r of a refine sweep's levels: its one key's values coarse to fine, counts growing by r and
// time steps shrinking by r, every step the same r > 1 (to 1e-9).
template <class Fail>
double refinement_ratio(const std::vector<SweepKey>& vary, const Fail& fail) {
  std::string refinable;
  for (std::size_t i = 0; i < kRefinableKeys.size(); ++i)
    refinable += (i == 0 ? "" : i + 1 == kRefinableKeys.size() ? " or " : ", ") + std::string(kRefinableKeys[i]);
  if (vary.size() > 1) fail(vary[1], "mode = \"refine\" refines one key, and " + vary[0].key + " is that key");
  const SweepKey& k = vary.front();
  if (std::find(kRefinableKeys.begin(), kRefinableKeys.end(), k.key) == kRefinableKeys.end())
    fail(k, "mode = \"refine\" refines " + refinable + ", not this key");
  if (k.values.size() < 3)
    fail(k, "expected at least 3 levels, coarse to fine, for Richardson's order and extrapolation, got " +
                std::to_string(k.values.size()));
  std::vector<double> h;  // each level's spacing, up to a constant
  for (const toml::node& v : k.values) {
    const std::optional<double> x = v.value<double>();
    if (!x || !(*x > 0)) fail(k, "expected positive numbers as levels, got " + sweep_value_text(v));
    h.push_back(k.key == "time.dt" ? *x : 1.0 / *x);
  }
  const double ratio = h[0] / h[1];
  for (std::size_t i = 1; i + 1 < h.size(); ++i)
    if (std::abs(h[i] / h[i + 1] - ratio) > 1e-9 * ratio)
      fail(k, "expected levels refined by one ratio, got " + format_number(ratio) + " then " +
                  format_number(h[i] / h[i + 1]));
  if (!(ratio > 1)) fail(k, "expected the levels coarse to fine (" + std::string(k.key == "time.dt" ? "dt shrinking" : "counts growing") +
                                "), got a ratio of " + format_number(ratio));
  return ratio;
}

}  // namespace

SweepSpec parse_sweep(std::string_view text, const std::filesystem::path& file) {
  const std::string name = file.string();
  const toml::table root = parse_toml_text(text, name);
  const TomlSection top(root, name, "");
  SweepSpec s;
  s.file = file;
  s.case_file = file.parent_path() / top.string("case");
  s.mode = top.choice_or("mode", kSweepModeNames, s.mode);
  const TomlSection vary = top.table("vary");
  if (top.has("plot")) {
    const toml::array* plot = root["plot"].as_array();
    if (!plot) top.fail("plot", "expected a list of sweep.csv columns, such as [\"mean_CL\"]");
    const std::vector<std::string> columns = sweep_output_columns();
    for (const toml::node& column : *plot) {
      const auto text_of = column.value<std::string>();
      if (!text_of || std::find(columns.begin(), columns.end(), *text_of) == columns.end())
        top.fail("plot", "expected names of sweep.csv's output columns (" + columns.front() + " .. " +
                             columns.back() + ", docs/sweeps.md), got " +
                             (text_of ? "\"" + *text_of + "\"" : sweep_value_text(column)));
      s.plot.push_back(*text_of);
    }
  } else {
    s.plot = {"mean_CL", "mean_CD"};
  }
  top.reject_unknown_keys();

  collect_keys(*root["vary"].as_table(), "", s.vary);
  std::stable_sort(s.vary.begin(), s.vary.end(), [](const SweepKey& a, const SweepKey& b) { return a.line < b.line; });
  const auto fail = [&](const SweepKey& k, const std::string& problem) {
    throw InputError(name, k.line, "[vary] " + k.key + ": " + problem);
  };
  if (s.vary.empty())
    throw InputError(name, vary.line(), "[vary]: expected at least one dotted case key with a list of values, "
                                        "such as \"flow.speed\" = [3.0, 4.0]");
  std::size_t cases = s.mode == SweepMode::zip ? s.vary.front().values.size() : 1;
  for (const SweepKey& k : s.vary) {
    if (k.values.empty()) fail(k, "expected a non-empty list of the values the key takes, such as [3.0, 4.0]");
    if (s.mode == SweepMode::zip && k.values.size() != s.vary.front().values.size())
      fail(k, std::to_string(k.values.size()) + " values, but " + s.vary.front().key + " has " +
                  std::to_string(s.vary.front().values.size()) + " (mode = \"zip\" runs the i-th values together)");
    if (s.mode == SweepMode::grid) cases *= k.values.size();
    if (cases > kMaxSweepCases)
      fail(k, "expected at most " + std::to_string(kMaxSweepCases) + " cases in the sweep, got " + std::to_string(cases));
  }
  if (s.mode == SweepMode::refine) s.refinement_ratio = refinement_ratio(s.vary, fail);
  return s;
}

SweepSpec load_sweep(const std::filesystem::path& sweep_toml) {
  return parse_sweep(read_input_file(sweep_toml.string()), sweep_toml);
}

std::vector<SweepCase> sweep_cases(const SweepSpec& spec) {
  std::size_t count = spec.mode == SweepMode::grid ? 1 : spec.vary.front().values.size();  // zip, refine: the lists' length
  if (spec.mode == SweepMode::grid)
    for (const SweepKey& k : spec.vary) count *= k.values.size();
  std::vector<SweepCase> cases(count);
  for (std::size_t c = 0; c < count; ++c) {
    SweepCase& sc = cases[c];
    sc.index = static_cast<int>(c);
    std::size_t rest = c;  // grid: the case's digits in the mixed radix of the lists, the last key fastest
    std::vector<std::size_t> pick(spec.vary.size());
    for (std::size_t k = spec.vary.size(); k-- > 0;) {
      const std::size_t n = spec.vary[k].values.size();
      pick[k] = spec.mode == SweepMode::zip ? c : rest % n;
      rest /= n;
    }
    for (std::size_t k = 0; k < spec.vary.size(); ++k) {
      const toml::node& value = *spec.vary[k].values.get(pick[k]);
      sc.overrides.insert_or_assign(spec.vary[k].key, value);
      sc.values.push_back(sweep_value_text(value));
    }
  }
  return cases;
}

std::string sweep_value_text(const toml::node& value) {
  if (const auto v = value.value_exact<std::string>()) return *v;
  if (const auto v = value.value_exact<bool>()) return *v ? "true" : "false";
  if (const auto v = value.value_exact<std::int64_t>()) return std::to_string(*v);
  if (const auto v = value.value_exact<double>()) return format_number(*v);
  std::ostringstream text;
  text << toml::toml_formatter(value);
  return text.str();
}

}  // namespace flapsim
