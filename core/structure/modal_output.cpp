#include "core/structure/modal_output.hpp"

#include <cstdio>
#include <memory>

#include "core/common/errors.hpp"
#include "core/io/csv_number.hpp"

namespace flapsim {
namespace {

using File = std::unique_ptr<std::FILE, int (*)(std::FILE*)>;

File open_for_writing(const std::filesystem::path& path) {
  File f(std::fopen(path.c_str(), "w"), &std::fclose);
  if (!f) throw InputError(path.string(), 0, "cannot open for writing");
  return f;
}

}  // namespace

void write_modes_csv(const std::filesystem::path& file, const std::vector<Mode>& modes) {
  const File f = open_for_writing(file);
  std::fprintf(f.get(), "mode,frequency_hz,kind\n");
  for (std::size_t k = 0; k < modes.size(); ++k)
    std::fprintf(f.get(), "%zu,%s,%s\n", k + 1, csv_float(modes[k].frequency_hz).c_str(), modes[k].label().c_str());
}

void write_mode_shapes_csv(const std::filesystem::path& file, const FeModel& model, const std::vector<Mode>& modes) {
  const File f = open_for_writing(file);
  std::fprintf(f.get(), "mode,node,x,y,w,thx,thy,u,v,thz\n");
  for (std::size_t k = 0; k < modes.size(); ++k) {
    NodalField q = model.dofs.scatter(modes[k].shape);
    const double largest = q.topRows<3>().cwiseAbs().maxCoeff();
    if (largest > 0) q /= largest;
    for (int n = 0; n < q.cols(); ++n) {
      const auto& node = model.wing.nodes[n];
      std::string line = std::to_string(k + 1) + "," + std::to_string(node.id);
      for (const double v : {node.xy.x(), node.xy.y(), q(2, n), q(3, n), q(4, n), q(0, n), q(1, n), q(5, n)})
        line += "," + csv_float(v);
      std::fprintf(f.get(), "%s\n", line.c_str());
    }
  }
}

std::string modes_table(const std::vector<Mode>& modes) {
  std::string out = "mode  frequency_hz  kind\n";
  char line[128];
  for (std::size_t k = 0; k < modes.size(); ++k) {
    std::snprintf(line, sizeof line, "%4zu  %12.2f  %s\n", k + 1, modes[k].frequency_hz, modes[k].label().c_str());
    out += line;
  }
  return out;
}

}  // namespace flapsim
