// libFuzzer target: any bytes as a CASE.toml. parse_case() must either give a CaseSpec whose cost can be
// estimated or throw InputError; anything else (a crash, another exception, a sanitizer report) is a bug.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/case/case_spec.hpp"
#include "core/case/run_cost.hpp"
#include "core/common/errors.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const flapsim::CaseSpec spec = flapsim::parse_case(text, FLAPSIM_FUZZ_CASE_DIR "/fuzz.toml");
    (void)flapsim::estimate_run_cost(spec);
  } catch (const flapsim::InputError&) {
  }
  return 0;
}
