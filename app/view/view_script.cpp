#include "app/view/view_script.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/case/input/toml_section.hpp"
#include "core/common/errors.hpp"
#include "core/io/shipped_data.hpp"

namespace flapsim::view {
namespace {

double positive(const nlohmann::json& doc, const char* key, const std::string& where, std::optional<double> fallback) {
  const auto it = doc.find(key);
  if (it == doc.end()) {
    if (fallback) return *fallback;
    throw InputError(where, 0, std::string(key) + ": missing; expected a number > 0");
  }
  if (!it->is_number() || !(it->get<double>() > 0) || !std::isfinite(it->get<double>()))
    throw InputError(where, 0, std::string(key) + ": expected a number > 0");
  return it->get<double>();
}

}  // namespace

int DemoScript::frame_count() const { return static_cast<int>(std::ceil(duration_s * fps - 1e-9)); }

DemoScript parse_demo_script(const std::string& text, const std::filesystem::path& file) {
  const std::string where = file.string();
  const nlohmann::json doc = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (doc.is_discarded()) throw InputError(where, 0, "not valid JSON");
  if (!doc.is_object()) throw InputError(where, 0, "expected a JSON object with fps, duration_s and actions");
  for (const auto& [key, value] : doc.items())
    if (key != "case" && key != "fps" && key != "duration_s" && key != "actions")
      throw InputError(where, 0, "unknown key \"" + key + "\" (expected case, fps, duration_s, actions)");
  DemoScript s;
  s.file = file;
  s.fps = positive(doc, "fps", where, 10.0);
  s.duration_s = positive(doc, "duration_s", where, std::nullopt);
  if (const auto c = doc.find("case"); c != doc.end()) {
    if (!c->is_string()) throw InputError(where, 0, "case: expected a path or \"asset:<relative>\"");
    const std::string name = c->get<std::string>();
    s.case_file = name.starts_with("asset:") ? asset_path(name.substr(6)) : file.parent_path() / name;
  }
  const auto actions = doc.find("actions");
  if (actions == doc.end() || !actions->is_array()) throw InputError(where, 0, "actions: expected an array");
  double last = 0;
  for (std::size_t k = 0; k < actions->size(); ++k) {
    const nlohmann::json& a = (*actions)[k];
    const std::string here = where + ": actions[" + std::to_string(k) + "]";
    if (!a.is_object()) throw InputError(here, 0, "expected an object with at_s and set or caption");
    DemoAction action;
    action.where = here;
    for (const auto& [key, value] : a.items()) {
      if (key == "at_s") {
        if (!value.is_number() || !(value.get<double>() >= 0))
          throw InputError(here, 0, "at_s: expected a time >= 0 s");
        action.at_s = value.get<double>();
      } else if (key == "set") {
        if (!value.is_object()) throw InputError(here, 0, "set: expected an object of settings");
        action.set = value;
      } else if (key == "caption") {
        if (!value.is_string()) throw InputError(here, 0, "caption: expected a string");
        action.caption = value.get<std::string>();
      } else {
        throw InputError(here, 0, "unknown key \"" + key + "\" (expected at_s, set, caption)");
      }
    }
    if (!a.contains("at_s")) throw InputError(here, 0, "at_s: missing");
    if (action.at_s < last) throw InputError(here, 0, "at_s: expected the actions in time order");
    last = action.at_s;
    s.actions.push_back(std::move(action));
  }
  return s;
}

DemoScript load_demo_script(const std::filesystem::path& file) {
  if (file.extension() == ".toml") {
    // The same keys as TOML (actions as [[actions]] tables): read as a table, checked as its JSON form.
    std::ostringstream json;
    json << toml::json_formatter{parse_toml_file(file.string())};
    return parse_demo_script(json.str(), file);
  }
  std::ifstream in(file);
  if (!in) throw InputError(file.string(), 0, "cannot read the demo script");
  std::stringstream text;
  text << in.rdbuf();
  return parse_demo_script(text.str(), file);
}

}  // namespace flapsim::view
