// flapsim.run(case_or_path, overrides, on_step, threads, snapshots) and its Result: the run loop of
// core/case (run_steps) with the GIL released, the summary as `flapsim run` writes it (RunRecorder), the
// rows of forces.csv and wing_beat.csv and every step's snapshot in memory.
#include <omp.h>

#include <algorithm>
#include <chrono>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "core/case/case_run.hpp"
#include "core/case/run_recorder.hpp"
#include "core/common/errors.hpp"
#include "python/src/bindings.hpp"
#include "python/src/numpy_arrays.hpp"

namespace flapsim::python {
namespace {

struct WingHistory {
  std::string name;
  bool image = false;
  int source = 0, n_chord = 0, n_span = 0;
  std::vector<Vec3> force, moment;  // (steps): {i}, N; about the wing's root hinge, N m
  std::vector<double> power;        // (steps), W
};

struct Result {
  RunSummary summary;
  std::vector<WingBeatRow> beat_rows;  // root-angle motions
  bool flapping = false;               // a root-angle motion: wing_beat.csv's rows exist
  bool particle_wake = false;          // wake model particles: the snapshots carry particles
  std::vector<WingHistory> wings;
  std::vector<AeroSnapshot> snapshots;  // (steps) when kept
};

// Columns of a table in memory, by name; `integers` become int64 arrays, the others float64.
template <std::size_t N, class Row>
py::dict columns(const std::array<std::string_view, N>& header, const std::vector<Row>& rows,
                 const std::vector<std::size_t>& integers) {
  py::dict out;
  for (std::size_t c = 0; c < N; ++c) {
    const bool integer = std::find(integers.begin(), integers.end(), c) != integers.end();
    py::array column = integer ? py::array(py::array_t<std::int64_t>(rows.size())) : py::array(py::array_t<double>(rows.size()));
    for (std::size_t r = 0; r < rows.size(); ++r) {
      const double v = rows[r].columns()[c];
      if (integer)
        static_cast<std::int64_t*>(column.mutable_data())[r] = static_cast<std::int64_t>(v);
      else
        static_cast<double*>(column.mutable_data())[r] = v;
    }
    out[py::str(std::string(header[c]))] = column;
  }
  return out;
}

py::dict force_row(const ForceRow& row) {
  py::dict d;
  const auto v = row.columns();
  d["step"] = row.step;
  for (std::size_t c = 1; c < v.size(); ++c) d[py::str(std::string(ForceRow::kHeader[c]))] = v[c];
  return d;
}

py::object wing_beat(const Result& r) {
  if (!r.flapping) return py::none();
  const std::vector<std::size_t> integers(WingBeatRow::kIntegers.begin(), WingBeatRow::kIntegers.end());
  py::dict d = columns(WingBeatRow::kHeader, r.beat_rows, integers);
  py::list strokes;
  for (const WingBeatRow& row : r.beat_rows) strokes.append(stroke_name(row.columns()[WingBeatRow::kStroke] == 1));
  d[py::str(std::string(WingBeatRow::kHeader[WingBeatRow::kStroke]))] = py::module_::import("numpy").attr("array")(strokes);
  return d;
}

py::list wings(const Result& r) {
  py::list out;
  for (const WingHistory& w : r.wings) {
    py::dict d;
    d["name"] = w.name, d["image"] = w.image, d["source"] = w.source, d["n_chord"] = w.n_chord, d["n_span"] = w.n_span;
    const auto steps = static_cast<py::ssize_t>(w.power.size());
    d["force"] = point_array(w.force, {steps});
    d["moment"] = point_array(w.moment, {steps});
    d["power"] = float_array(w.power, {steps});
    out.append(d);
  }
  return out;
}

// The particles of the real wings (a symmetric pair's mirror images, y -> -y with alpha -> (-ax, ay, -az), are
// implied, as in snapshots.bin): position and alpha (n, 3), {i}, m and m^3/s; sigma (n,), m.
py::dict particles(const ParticleField& f) {
  std::vector<Vec3> position, alpha;
  for (int p = 0; p < f.size(); ++p) position.push_back(f.position(p)), alpha.push_back(f.strength(p));
  const py::ssize_t n = f.size();
  py::dict d;
  d["position"] = point_array(position, {n});
  d["alpha"] = point_array(alpha, {n});
  d["sigma"] = float_array(f.sigma, {n});
  return d;
}

py::dict snapshot(const Result& r, int step) {
  if (r.snapshots.empty()) throw py::index_error("the run kept no snapshots (run(..., snapshots=False))");
  if (step < 0 || step >= static_cast<int>(r.snapshots.size()))
    throw py::index_error("step " + std::to_string(step) + ": the run has steps 0 to " + std::to_string(r.snapshots.size() - 1));
  const AeroSnapshot& s = r.snapshots[step];
  py::list wing_list;
  for (const WingSnapshot& w : s.wings) {
    const py::ssize_t nc = w.n_chord, ns = w.n_span, rows = w.wake_rows;
    py::dict d;
    d["name"] = w.name, d["image"] = w.image, d["source"] = w.source;
    d["corners"] = point_array(w.corners, {nc + 1, ns + 1});
    d["circulation"] = float_array(w.circulation, {nc, ns});
    d["delta_cp"] = float_array(w.delta_cp, {nc, ns});
    d["deflection"] = w.deflection.empty() ? py::object(py::none()) : py::object(float_array(w.deflection, {nc + 1, ns + 1}));
    d["wake_nodes"] = point_array(w.wake_nodes, {rows + 1, ns + 1});
    d["wake_circulation"] = float_array(w.wake_circulation, {rows, ns});
    d["force"] = vector_array(w.loads.force_i);
    d["moment"] = vector_array(w.loads.moment_i);
    d["power"] = w.loads.power;
    wing_list.append(d);
  }
  py::dict d;
  d["step"] = s.step, d["t"] = s.time, d["wings"] = wing_list;
  d["particles"] = r.particle_wake ? py::object(particles(s.particles)) : py::object(py::none());
  d["force"] = vector_array(s.totals.force_i), d["moment"] = vector_array(s.totals.moment_i), d["power"] = s.totals.power;
  return d;
}

void keep_loads(Result& r, const AeroSnapshot& s) {
  if (r.wings.empty())
    for (const WingSnapshot& w : s.wings) r.wings.push_back({w.name, w.image, w.source, w.n_chord, w.n_span, {}, {}, {}});
  for (std::size_t k = 0; k < s.wings.size(); ++k) {
    r.wings[k].force.push_back(s.wings[k].loads.force_i);
    r.wings[k].moment.push_back(s.wings[k].loads.moment_i);
    r.wings[k].power.push_back(s.wings[k].loads.power);
  }
}

Result run(const py::object& case_or_path, const py::dict& overrides, const py::object& on_step,
           std::optional<int> threads, bool keep_snapshots) {
  Case c = load_case(case_or_path, overrides);
  if (threads) {
    if (*threads < 1) throw InputError("threads: expected a positive number, got " + std::to_string(*threads));
    omp_set_num_threads(*threads);
  }
  Result result;
  py::gil_scoped_release release;  // taken back for on_step and to look for Ctrl-C after every step
  CaseRun case_run(std::move(c.spec));
  result.flapping = case_run.spec().motion.kind == MotionKind::RootAngles;
  result.particle_wake = case_run.spec().wake.model == WakeModel::particles;
  RunRecorder recorder(case_run, omp_get_max_threads());
  const auto start = std::chrono::steady_clock::now();
  try {
    case_run.run_steps([&](const CaseStep& step) {
      recorder.record(step);
      keep_loads(result, step.snapshot);
      if (keep_snapshots) result.snapshots.push_back(step.snapshot);
      py::gil_scoped_acquire gil;
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();  // KeyboardInterrupt
      return on_step.is_none() || on_step(force_row(step.forces)).ptr() != Py_False;
    });
  } catch (const NumericalError& e) {
    recorder.record_failure(e);
  }
  result.summary = recorder.summary(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  result.beat_rows = recorder.beat_rows();
  return result;
}

}  // namespace

void add_run(py::module_& m) {
  py::class_<Result>(m, "Result", "A run's forces, wing-beat rows, per-wing loads, summary and snapshots")
      .def_property_readonly(
          "forces",
          [](const Result& r) { return columns(ForceRow::kHeader, r.summary.rows, {0}); },
          "forces.csv as a dict of arrays keyed by its header: step (int), t, Fx .. power, one value a step")
      .def_property_readonly("wing_beat", &wing_beat,
                             "wing_beat.csv as a dict of arrays (stroke: 'down' or 'up'; Fi_x, Fi_y, Fi_z NaN "
                             "without a structure); None unless the motion is root angles")
      .def_property_readonly("wings", &wings,
                             "Per wing (real wings, then mirror images): name, image, source, n_chord, n_span and "
                             "force (steps, 3), moment (steps, 3) about its root hinge, power (steps,)")
      .def_property_readonly(
          "summary", [](const Result& r) { return py::module_::import("json").attr("loads")(summary_json(r.summary).dump()); },
          "summary.json as a dict (\"outputs\" empty: nothing is written)")
      .def_property_readonly("status", [](const Result& r) { return r.summary.status; })
      .def_property_readonly("error", [](const Result& r) { return r.summary.error; })
      .def("snapshot", &snapshot, py::arg("step"),
           "The state of step `step`: per wing corners (n_chord+1, n_span+1, 3), circulation and delta_cp "
           "(n_chord, n_span), deflection or None, wake_nodes (wake_rows+1, n_span+1, 3), wake_circulation "
           "(wake_rows, n_span), force, moment, power; the totals; and particles: None unless the wake model "
           "is particles, else the real wings' particles, position and alpha (n, 3), sigma (n,)");
  m.def("run", &run, py::arg("case_or_path"), py::arg("overrides") = py::dict(), py::arg("on_step") = py::none(),
        py::arg("threads") = py::none(), py::arg("snapshots") = true,
        "Runs a case through the solver in memory; see flapsim.run");
}

}  // namespace flapsim::python
