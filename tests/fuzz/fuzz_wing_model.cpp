// libFuzzer target: a wing model's five files (materials.toml, sections.toml, nodes.csv, elements.csv,
// outline.csv, in that order, separated by lines "----") behind a fixed model.toml. load_wing_model() must
// give a model or throw InputError.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/case/input/wing_model_file.hpp"
#include "core/common/errors.hpp"
#include "tests/fuzz/fuzz_files.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace flapsim::fuzz;
  const auto parts = split_parts(std::string_view(reinterpret_cast<const char*>(data), size), 5);
  const char* names[] = {"materials.toml", "sections.toml", "nodes.csv", "elements.csv", "outline.csv"};
  for (int k = 0; k < 5; ++k) write_file(names[k], parts[k]);
  const auto model = write_file("model.toml",
                                "name = \"fuzz\"\nnodes = \"nodes.csv\"\nelements = \"elements.csv\"\n"
                                "sections = \"sections.toml\"\nmaterials = \"materials.toml\"\noutline = \"outline.csv\"\n");
  try {
    (void)flapsim::load_wing_model(model);
  } catch (const flapsim::InputError&) {
  }
  return 0;
}
