#include "core/case/input/case_overrides.hpp"

#include <vector>

#include "core/case/input/toml_section.hpp"
#include "core/common/errors.hpp"

namespace flapsim {

void apply_case_overrides(toml::table& root, const CaseOverrides& overrides, const std::string& file) {
  for (const auto& [dotted_key, value] : overrides) {
    const std::string key(dotted_key.str());
    const auto fail = [&](const std::string& problem) { throw InputError(file, 0, "override " + key + ": " + problem); };
    std::vector<std::string> parts(1);
    for (const char c : key)
      if (c == '.')
        parts.emplace_back();
      else
        parts.back() += c;
    for (const std::string& part : parts)
      if (part.empty()) fail("expected a dotted case key such as \"flow.speed\"");
    toml::table* table = &root;
    std::string path;
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
      path += (i ? "." : "") + parts[i];
      toml::node* next = table->get(parts[i]);
      if (!next) next = &table->insert(parts[i], toml::table{}).first->second;
      if (!next->is_table()) fail("'" + path + "' is a value in the case, not a section");
      table = next->as_table();
    }
    // A copy has no source: the section parsers' messages about it name the override (toml_section.cpp).
    table->insert_or_assign(parts.back(), value);
  }
}

CaseSpec load_case(const std::filesystem::path& case_toml, const CaseOverrides& overrides) {
  return parse_case(read_input_file(case_toml.string()), case_toml, overrides);
}

}  // namespace flapsim
