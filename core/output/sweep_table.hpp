// DIR/sweep.csv of `flapsim sweep` (docs/sweeps.md): a row per finished case, in case order: `case` (its
// directory cases/NNN), the varied keys' values, `status`, then the outputs, each read from the case's
// summary.json: speed, frequency, reduced_frequency, mean_<c> and rms_<c> over the statistics window for
// every forces.csv column c but step and t, and work (over the last wing beat, J). A null of the summary
// (a fixed wing's frequency, its work) is an empty field.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace flapsim {

struct SweepRow {
  int index = 0;                     // the case: cases/NNN
  std::vector<std::string> values;   // (varied keys) as sweep_value_text() writes them
  std::string status;                // summary.json's: "ok" or "numerical_error"
  std::vector<double> outputs;       // (sweep_output_columns()) NaN for a null
  std::string label;                 // sweep.csv's case field if not "": a refine sweep's "order", "extrapolated"
};

// The output columns, in order.
std::vector<std::string> sweep_output_columns();

// Case directory name of case `index`: "000", "001", ... (at least three digits).
std::string sweep_case_name(int index);

// A row's status and outputs from the case's summary.json; throws InputError naming `file` if it is not one.
SweepRow sweep_row(const nlohmann::json& summary, const std::string& file);

// A refine sweep's two rows after its levels (docs/sweeps.md): "order" (p) and "extrapolated" (f_ext) of
// each mean_ column by Richardson (core/output/richardson.hpp) from the three finest `levels` (the last
// three, coarse to fine, refined by `ratio`); status "richardson", the other columns empty. Both rows
// empty but their label and status unless there are three levels and the finest three have status ok.
std::vector<SweepRow> richardson_rows(const std::vector<SweepRow>& levels, double ratio);

// Writes the header (case, `keys`, status, the output columns) and `rows`; floats in their shortest exact
// form (core/io/csv_number.hpp). Throws InputError naming the file if it cannot be written.
void write_sweep_csv(const std::filesystem::path& file, const std::vector<std::string>& keys,
                     const std::vector<SweepRow>& rows);

}  // namespace flapsim
