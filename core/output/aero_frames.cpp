#include "core/output/aero_frames.hpp"

#include <array>
#include <memory>

#include "core/common/errors.hpp"

namespace flapsim {
namespace {

std::string wing_key(std::size_t k, const char* field) { return "wing" + std::to_string(k) + "." + field; }

// `dims` ends in 3: the x, y, z of each point.
SnapshotArray points(std::string name, const std::vector<Vec3>& p, std::vector<std::uint32_t> dims) {
  SnapshotArray a{std::move(name), SnapshotType::Float32, std::move(dims), {}};
  a.values.reserve(p.size() * 3);
  for (const Vec3& v : p) a.values.insert(a.values.end(), {v.x(), v.y(), v.z()});
  return a;
}

SnapshotArray scalars(std::string name, const std::vector<double>& v, std::uint32_t rows, std::uint32_t cols) {
  return {std::move(name), SnapshotType::Float32, {rows, cols}, v};
}

SnapshotArray exact(std::string name, std::vector<double> v) {
  const auto n = static_cast<std::uint32_t>(v.size());
  return {std::move(name), SnapshotType::Float64, {n}, std::move(v)};
}

std::vector<double> xyz(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

// Reads the array `name` of `frame`, which must hold `size` values.
const std::vector<double>& values(const SnapshotFrame& frame, const std::string& name, std::size_t size) {
  const SnapshotArray* a = frame.find(name);
  if (!a) throw InputError("snapshot step " + std::to_string(frame.step), 0, "missing array '" + name + "'");
  if (a->values.size() != size)
    throw InputError("snapshot step " + std::to_string(frame.step), 0,
                     "array '" + name + "' holds " + std::to_string(a->values.size()) + " values, expected " +
                         std::to_string(size));
  return a->values;
}

std::vector<Vec3> to_points(const std::vector<double>& v) {
  std::vector<Vec3> p(v.size() / 3);
  for (std::size_t n = 0; n < p.size(); ++n) p[n] = Vec3(v[3 * n], v[3 * n + 1], v[3 * n + 2]);
  return p;
}

Vec3 to_vec(const std::vector<double>& v) { return Vec3(v[0], v[1], v[2]); }

nlohmann::json structure_json(const WingStructure& s) {
  nlohmann::json nodes = nlohmann::json::array(), veins = nlohmann::json::array();
  for (const Vec3& p : s.nodes) nodes.push_back(xyz(p));
  for (const auto& v : s.veins) veins.push_back(v);
  return {{"nodes", nodes}, {"veins", veins}};
}

// The inverse of structure_json(); a vein naming a node that is not there is an InputError.
std::shared_ptr<const WingStructure> structure_of(const nlohmann::json& j, const std::string& where) {
  auto s = std::make_shared<WingStructure>();
  for (const auto& p : j.at("nodes")) s->nodes.push_back(to_vec(p.get<std::vector<double>>()));
  for (const auto& v : j.at("veins")) {
    const auto ends = v.get<std::array<int, 2>>();
    for (int n : ends)
      if (n < 0 || n >= static_cast<int>(s->nodes.size()))
        throw InputError(where, 0, "a vein names node " + std::to_string(n) + " of " + std::to_string(s->nodes.size()));
    s->veins.push_back(ends);
  }
  return s;
}

// Rows 0-2 T_ia, row 3 the origin.
std::vector<double> placement_values(const WingPlacement& p) {
  std::vector<double> v;
  for (int r = 0; r < 3; ++r) v.insert(v.end(), {p.T_ia(r, 0), p.T_ia(r, 1), p.T_ia(r, 2)});
  v.insert(v.end(), {p.origin.x(), p.origin.y(), p.origin.z()});
  return v;
}

// The particle wake as three arrays: positions and strengths (n, 3), cores (n); none without particles.
void add_particles(const ParticleField& p, SnapshotFrame& f) {
  if (p.size() == 0) return;
  const auto n = static_cast<std::uint32_t>(p.size());
  SnapshotArray position{"particles.position", SnapshotType::Float32, {n, 3}, {}},
      alpha{"particles.alpha", SnapshotType::Float32, {n, 3}, {}};
  for (int k = 0; k < p.size(); ++k) {
    position.values.insert(position.values.end(), {p.x[k], p.y[k], p.z[k]});
    alpha.values.insert(alpha.values.end(), {p.ax[k], p.ay[k], p.az[k]});
  }
  f.arrays.push_back(std::move(position));
  f.arrays.push_back(std::move(alpha));
  f.arrays.push_back({"particles.sigma", SnapshotType::Float32, {n}, p.sigma});
}

ParticleField particles_of(const SnapshotFrame& f) {
  ParticleField p;
  const SnapshotArray* sigma = f.find("particles.sigma");
  if (!sigma) return p;
  const std::size_t n = sigma->values.size();
  const std::vector<double>& x = values(f, "particles.position", 3 * n);
  const std::vector<double>& a = values(f, "particles.alpha", 3 * n);
  for (std::size_t k = 0; k < n; ++k)
    p.add({x[3 * k], x[3 * k + 1], x[3 * k + 2]}, {a[3 * k], a[3 * k + 1], a[3 * k + 2]}, sigma->values[k]);
  return p;
}

WingPlacement placement_of(const std::vector<double>& v) {
  WingPlacement p;
  for (int r = 0; r < 3; ++r) p.T_ia.row(r) << v[3 * r], v[3 * r + 1], v[3 * r + 2];
  p.origin = Vec3(v[9], v[10], v[11]);
  return p;
}

}  // namespace

nlohmann::json aero_frames_metadata(const AeroSnapshot& first, const std::string& case_name, double dt, int steps,
                                    double dynamic_pressure) {
  nlohmann::json wings = nlohmann::json::array();
  for (const WingSnapshot& w : first.wings) {
    nlohmann::json j = {{"name", w.name}, {"image", w.image}, {"source", w.source}, {"n_chord", w.n_chord}, {"n_span", w.n_span}};
    if (w.structure) j["structure"] = structure_json(*w.structure);
    wings.push_back(std::move(j));
  }
  nlohmann::json j = {{"format", "flapsim snapshots"}, {"case", case_name}, {"dt", dt}, {"steps", steps}};
  if (dynamic_pressure > 0) j["dynamic_pressure"] = dynamic_pressure;
  j["wings"] = wings;
  return j;
}

SnapshotFrame aero_frame(const AeroSnapshot& s) {
  SnapshotFrame f;
  f.step = s.step;
  f.t = s.time;
  for (std::size_t k = 0; k < s.wings.size(); ++k) {
    const WingSnapshot& w = s.wings[k];
    const auto nc = static_cast<std::uint32_t>(w.n_chord), ns = static_cast<std::uint32_t>(w.n_span),
               nw = static_cast<std::uint32_t>(w.wake_rows);
    f.arrays.push_back(points(wing_key(k, "corners"), w.corners, {nc + 1, ns + 1, 3}));
    f.arrays.push_back(scalars(wing_key(k, "circulation"), w.circulation, nc, ns));
    f.arrays.push_back(scalars(wing_key(k, "delta_cp"), w.delta_cp, nc, ns));
    if (!w.deflection.empty()) f.arrays.push_back(scalars(wing_key(k, "deflection"), w.deflection, nc + 1, ns + 1));
    f.arrays.push_back({wing_key(k, "placement"), SnapshotType::Float64, {4, 3}, placement_values(w.placement)});
    if (!w.node_displacement.empty())
      f.arrays.push_back(points(wing_key(k, "node_displacement"), w.node_displacement,
                                {static_cast<std::uint32_t>(w.node_displacement.size()), 3}));
    f.arrays.push_back(points(wing_key(k, "wake_nodes"), w.wake_nodes, {nw + 1, ns + 1, 3}));
    f.arrays.push_back(scalars(wing_key(k, "wake_circulation"), w.wake_circulation, nw, ns));
    f.arrays.push_back(exact(wing_key(k, "force"), xyz(w.loads.force_i)));
    f.arrays.push_back(exact(wing_key(k, "moment"), xyz(w.loads.moment_i)));
    f.arrays.push_back(exact(wing_key(k, "power"), {w.loads.power}));
  }
  add_particles(s.particles, f);
  const TotalLoads& t = s.totals;
  f.arrays.push_back(exact("force", xyz(t.force_i)));
  f.arrays.push_back(exact("moment", xyz(t.moment_i)));
  f.arrays.push_back(exact("lift_drag_side", {t.lift, t.drag, t.side}));
  f.arrays.push_back(exact("coefficients", {t.CL, t.CD, t.CY}));
  f.arrays.push_back(exact("power", {t.power}));
  return f;
}

AeroSnapshot aero_snapshot(const SnapshotFrame& f, const nlohmann::json& metadata) {
  AeroSnapshot s;
  s.step = f.step;
  s.time = f.t;
  const nlohmann::json& wings = metadata.at("wings");
  s.wings.resize(wings.size());
  for (std::size_t k = 0; k < wings.size(); ++k) {
    WingSnapshot& w = s.wings[k];
    w.name = wings[k].at("name").get<std::string>();
    w.image = wings[k].at("image").get<bool>();
    w.source = wings[k].at("source").get<int>();
    w.n_chord = wings[k].at("n_chord").get<int>();
    w.n_span = wings[k].at("n_span").get<int>();
    const std::size_t nodes = (w.n_chord + 1) * (w.n_span + 1), panels = w.n_chord * w.n_span;
    w.corners = to_points(values(f, wing_key(k, "corners"), 3 * nodes));
    w.circulation = values(f, wing_key(k, "circulation"), panels);
    w.delta_cp = values(f, wing_key(k, "delta_cp"), panels);
    if (f.find(wing_key(k, "deflection"))) w.deflection = values(f, wing_key(k, "deflection"), nodes);
    if (f.find(wing_key(k, "placement")) || wings[k].contains("structure"))
      w.placement = placement_of(values(f, wing_key(k, "placement"), 12));
    if (wings[k].contains("structure")) {
      w.structure = structure_of(wings[k]["structure"], "snapshot metadata, wing " + std::to_string(k));
      if (f.find(wing_key(k, "node_displacement")))
        w.node_displacement = to_points(values(f, wing_key(k, "node_displacement"), 3 * w.structure->nodes.size()));
    }
    const SnapshotArray* wake = f.find(wing_key(k, "wake_circulation"));
    w.wake_rows = wake && !wake->dims.empty() ? static_cast<int>(wake->dims[0]) : 0;
    w.wake_nodes = to_points(values(f, wing_key(k, "wake_nodes"), 3 * (w.wake_rows + 1) * (w.n_span + 1)));
    w.wake_circulation = values(f, wing_key(k, "wake_circulation"), w.wake_rows * w.n_span);
    w.loads.force_i = to_vec(values(f, wing_key(k, "force"), 3));
    w.loads.moment_i = to_vec(values(f, wing_key(k, "moment"), 3));
    w.loads.power = values(f, wing_key(k, "power"), 1)[0];
  }
  s.particles = particles_of(f);
  TotalLoads& t = s.totals;
  t.force_i = to_vec(values(f, "force", 3));
  t.moment_i = to_vec(values(f, "moment", 3));
  const auto& lds = values(f, "lift_drag_side", 3);
  t.lift = lds[0], t.drag = lds[1], t.side = lds[2];
  const auto& c = values(f, "coefficients", 3);
  t.CL = c[0], t.CD = c[1], t.CY = c[2];
  t.power = values(f, "power", 1)[0];
  return s;
}

}  // namespace flapsim
