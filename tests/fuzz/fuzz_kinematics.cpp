// libFuzzer target: any bytes as a kinematics file, read both as TOML (load_kinematics_toml) and as a CSV
// table at 22 Hz (load_kinematics_csv), each angle read evaluated once: signals or InputError.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/case/input/kinematics_file.hpp"
#include "core/common/errors.hpp"
#include "tests/fuzz/fuzz_files.hpp"

namespace {

void evaluate(const flapsim::KinematicsFile& k) {
  for (const auto& signal : {k.angles.psi, k.angles.theta, k.angles.phi, k.angles.twist})
    if (signal) (void)signal->at(0.25 / k.frequency_hz);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace flapsim;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    evaluate(load_kinematics_toml(fuzz::write_file("angles.toml", text)));
  } catch (const InputError&) {
  }
  try {
    evaluate(load_kinematics_csv(fuzz::write_file("angles.csv", text), 22.0));
  } catch (const InputError&) {
  }
  return 0;
}
