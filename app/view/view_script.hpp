// A demo script for `flapsim view --script demo.json`: a timed list of UI settings and captions replayed
// headless into frames, the way a teacher prepares a demonstration and the way tests drive the UI.
//   {
//     "case": "asset:cases/manduca_forced.toml",   // optional; a CASE on the command line wins
//     "fps": 10,                                     // frames per second of the demo (default 10)
//     "duration_s": 6,                               // length of the demo
//     "actions": [                                   // in time order
//       {"at_s": 0, "set": {"playing": true, "wake": "none"}, "caption": "No wake"},
//       {"at_s": 3, "set": {"wake": "free"}, "caption": "Free wake"}
//     ]
//   }
// A file named *.toml holds the same keys in TOML: fps, duration_s, case at the top, then one
// [[actions]] table per action with at_s, caption and a [actions.set] table.
// "set" takes the keys of apply_settings (app/view/ui_state.hpp). A setting that changes the case
// re-runs it, and the demo waits for the run: every frame shows a finished run, so a demo gives the same
// frames every time.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace flapsim::view {

struct DemoAction {
  double at_s = 0;
  nlohmann::json set = nlohmann::json::object();
  std::optional<std::string> caption;
  std::string where;  // "<file>: actions[k]", for messages
};

struct DemoScript {
  std::filesystem::path file;
  std::optional<std::filesystem::path> case_file;  // resolved: "asset:" prefix or relative to the script
  double fps = 10;
  double duration_s = 0;
  std::vector<DemoAction> actions;  // by at_s

  int frame_count() const;  // frames at t = k / fps, k = 0 .. while t < duration_s
};

// Throws InputError "<file>: <key>: <what was expected>" (a TOML syntax error: "<file>:<line>: ...") for a
// script that is not as above (the settings' keys are checked when they are applied).
DemoScript load_demo_script(const std::filesystem::path& file);
DemoScript parse_demo_script(const std::string& text, const std::filesystem::path& file);

}  // namespace flapsim::view
