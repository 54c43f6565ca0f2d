// What `--case` and `--run` name for the figures, and where their images go.
#include <system_error>

#include "app/figure.hpp"
#include "app/output_dir.hpp"
#include "core/common/errors.hpp"
#include "core/output/run_summary.hpp"

namespace flapsim::app {

FigureSource figure_source(const FiguresRequest& request) {
  FigureSource source;
  if (!request.case_file.empty()) source.spec = load_case(request.case_file);
  if (request.run_dir.empty()) return source;
  std::error_code ec;
  if (!std::filesystem::is_directory(request.run_dir, ec))
    throw InputError("--run " + request.run_dir.string() + ": not a directory (expected the output of flapsim run)");
  const RunRecord record = read_run_record(request.run_dir / "summary.json");
  source.run_dir = request.run_dir;
  if (source.spec) return source;  // --case says what the run's files do not
  if (!std::filesystem::exists(record.case_file, ec))
    throw InputError((request.run_dir / "summary.json").string(), 0,
                     "the run's case file " + record.case_file.string() +
                         " is not there (from here); give it with --case");
  source.spec = load_case(record.case_file);
  return source;
}

std::filesystem::path figures_output_dir(const FiguresRequest& request, const FigureSource& source) {
  if (!source.spec) return output_dir(request.output_dir, "figures", "--output");
  return output_dir(request.output_dir, source.spec->name, source.spec->file.string());
}

}  // namespace flapsim::app
