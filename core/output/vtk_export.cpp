#include "core/output/vtk_export.hpp"

#include <algorithm>
#include <cstdio>

#include "core/aero/structure_positions.hpp"
#include "core/common/errors.hpp"
#include "core/geometry/lattice.hpp"
#include "core/output/aero_frames.hpp"
#include "core/output/snapshot_file.hpp"

namespace flapsim {
namespace {

// Appends the quads of a (rows x cols) lattice whose corner (i, j) is point first + i (cols + 1) + j.
void add_lattice_quads(PolyData& data, int first, int rows, int cols) {
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) {
      const int a = first + i * (cols + 1) + j, b = a + cols + 1;
      data.polys.push_back({a, b, b + 1, a + 1});
    }
}

void append(std::vector<double>& to, const std::vector<double>& values) { to.insert(to.end(), values.begin(), values.end()); }

std::string step_number(int step) {
  char text[16];
  std::snprintf(text, sizeof text, "%05d", step);
  return text;
}

}  // namespace

PolyData wing_surfaces(const AeroSnapshot& snapshot, std::optional<double> dynamic_pressure) {
  PolyData data;
  data.time = snapshot.time;
  VtpArray delta_cp{"delta_cp"}, circulation{"circulation"}, wing{"wing", 1, true}, deflection{"deflection"};
  VtpArray delta_p{"delta_p"}, area{"area"}, normal{"normal", 3}, force{"force", 3};
  bool flexible = false;
  for (std::size_t k = 0; k < snapshot.wings.size(); ++k) {
    const WingSnapshot& w = snapshot.wings[k];
    add_lattice_quads(data, static_cast<int>(data.points.size()), w.n_chord, w.n_span);
    data.points.insert(data.points.end(), w.corners.begin(), w.corners.end());
    append(delta_cp.values, w.delta_cp);
    append(circulation.values, w.circulation);
    wing.values.insert(wing.values.end(), w.circulation.size(), double(k));
    flexible = flexible || !w.deflection.empty();
    if (w.deflection.empty())
      deflection.values.insert(deflection.values.end(), w.corners.size(), 0.0);  // a rigid wing
    else
      append(deflection.values, w.deflection);
    if (!dynamic_pressure) continue;
    Lattice panels;
    panels.n_chord = w.n_chord, panels.n_span = w.n_span, panels.corners = w.corners;
    update_lattice_geometry(panels);
    const double upper = w.image ? -1.0 : 1.0;  // the reflection reverses the corners' winding
    for (int q = 0; q < panels.panels(); ++q) {
      const double dp = w.delta_cp[q] * *dynamic_pressure;
      const Vec3 n = upper * panels.normals[q], f = dp * panels.areas[q] * n;
      delta_p.values.push_back(dp);
      area.values.push_back(panels.areas[q]);
      normal.values.insert(normal.values.end(), {n.x(), n.y(), n.z()});
      force.values.insert(force.values.end(), {f.x(), f.y(), f.z()});
    }
  }
  data.cell_data = {std::move(delta_cp), std::move(circulation), std::move(wing)};
  if (dynamic_pressure)
    for (VtpArray* a : {&delta_p, &area, &normal, &force}) data.cell_data.push_back(std::move(*a));
  if (flexible) data.point_data = {std::move(deflection)};
  return data;
}

PolyData wake_lattices(const AeroSnapshot& snapshot) {
  PolyData data;
  data.time = snapshot.time;
  VtpArray circulation{"circulation"}, wing{"wing", 1, true}, row{"wake_row", 1, true};
  for (std::size_t k = 0; k < snapshot.wings.size(); ++k) {
    const WingSnapshot& w = snapshot.wings[k];
    add_lattice_quads(data, static_cast<int>(data.points.size()), w.wake_rows, w.n_span);
    data.points.insert(data.points.end(), w.wake_nodes.begin(), w.wake_nodes.end());
    append(circulation.values, w.wake_circulation);
    wing.values.insert(wing.values.end(), w.wake_circulation.size(), double(k));
    for (int i = 0; i < w.wake_rows; ++i) row.values.insert(row.values.end(), w.n_span, double(i));
  }
  data.cell_data = {std::move(circulation), std::move(wing), std::move(row)};
  return data;
}

PolyData particle_points(const AeroSnapshot& snapshot) {
  PolyData data;
  data.time = snapshot.time;
  VtpArray alpha{"alpha", 3}, sigma{"sigma"}, omega{"omega"}, image{"image", 1, true};
  const bool mirrored = std::any_of(snapshot.wings.begin(), snapshot.wings.end(), [](const WingSnapshot& w) { return w.image; });
  for (const bool images : {false, true}) {
    if (images && !mirrored) break;
    const ParticleField f = images ? mirror_images(snapshot.particles) : snapshot.particles;
    for (int p = 0; p < f.size(); ++p) {
      data.verts.push_back(static_cast<int>(data.points.size()));
      data.points.push_back(f.position(p));
      alpha.values.insert(alpha.values.end(), {f.ax[p], f.ay[p], f.az[p]});
    }
    append(sigma.values, f.sigma);
    append(omega.values, core_vorticity(f));
    image.values.insert(image.values.end(), f.size(), images ? 1.0 : 0.0);
  }
  data.point_data = {std::move(alpha), std::move(sigma), std::move(omega), std::move(image)};
  return data;
}

PolyData structure_mesh(const WingModel& model) {
  PolyData data;
  VtpArray section{"section", 1, true}, element_id{"element_id", 1, true}, clamped{"clamped", 1, true};
  for (std::size_t n = 0; n < model.nodes.size(); ++n) {
    data.points.emplace_back(model.nodes[n].xy.x(), model.nodes[n].xy.y(), 0.0);
    data.verts.push_back(static_cast<int>(n));
    clamped.values.push_back(model.nodes[n].clamped);
  }
  // VTK's cell order: the vertices, then the lines (beams), then the polygons (skin).
  section.values.assign(model.nodes.size(), -1);
  element_id.values.assign(model.nodes.size(), -1);
  for (const bool beams : {true, false})
    for (const StructElement& e : model.elements) {
      if (e.is_beam() != beams) continue;
      if (beams)
        data.lines.push_back({e.nodes[0], e.nodes[1]});
      else
        data.polys.emplace_back(e.nodes.begin(), e.nodes.begin() + e.node_count());
      section.values.push_back(e.section);
      element_id.values.push_back(e.id);
    }
  clamped.values.resize(data.cells(), 0);
  data.cell_data = {std::move(section), std::move(element_id), std::move(clamped)};
  return data;
}

PolyData wing_structures(const AeroSnapshot& snapshot) {
  PolyData data;
  data.time = snapshot.time;
  VtpArray displacement{"displacement", 3}, wing{"wing", 1, true};
  std::vector<double> line_wing;  // VTK's cell order: every vertex, then every line
  for (std::size_t k = 0; k < snapshot.wings.size(); ++k) {
    const WingSnapshot& w = snapshot.wings[k];
    const std::vector<Vec3> at = structure_positions(w);
    if (at.empty()) continue;
    const int first = static_cast<int>(data.points.size());
    for (std::size_t n = 0; n < at.size(); ++n) {
      data.points.push_back(at[n]);
      data.verts.push_back(first + static_cast<int>(n));
      const Vec3 d = w.node_displacement.empty() ? Vec3::Zero() : w.node_displacement[n];
      displacement.values.insert(displacement.values.end(), {d.x(), d.y(), d.z()});
    }
    wing.values.insert(wing.values.end(), at.size(), double(k));
    for (const auto& [a, b] : w.structure->veins) data.lines.push_back({first + a, first + b});
    line_wing.insert(line_wing.end(), w.structure->veins.size(), double(k));
  }
  if (data.points.empty()) return data;
  append(wing.values, line_wing);
  data.point_data = {std::move(displacement)};
  data.cell_data = {std::move(wing)};
  return data;
}

int write_vtk_series(const std::filesystem::path& snapshots_bin, StagedOutput& out, VtkEncoding encoding) {
  const SnapshotReader reader(snapshots_bin);
  if (reader.frames() == 0) throw InputError(snapshots_bin.string(), 0, "holds no complete frame to export");
  std::optional<double> dynamic_pressure;
  if (reader.metadata().contains("dynamic_pressure")) dynamic_pressure = reader.metadata()["dynamic_pressure"].get<double>();
  std::vector<PvdEntry> entries;
  for (std::size_t f = 0; f < reader.frames(); ++f) {
    const AeroSnapshot snapshot = aero_snapshot(reader.frame(f), reader.metadata());
    const std::string number = step_number(snapshot.step);
    write_vtp(wing_surfaces(snapshot, dynamic_pressure), out.file("vtk/frame_" + number + ".vtp"), encoding);
    write_vtp(wake_lattices(snapshot), out.file("vtk/wake_" + number + ".vtp"), encoding);
    entries.push_back({snapshot.time, 0, "frame_" + number + ".vtp"});
    entries.push_back({snapshot.time, 1, "wake_" + number + ".vtp"});
    if (const PolyData veins = wing_structures(snapshot); !veins.points.empty()) {
      write_vtp(veins, out.file("vtk/veins_" + number + ".vtp"), encoding);
      entries.push_back({snapshot.time, 2, "veins_" + number + ".vtp"});
    }
    if (snapshot.particles.size() > 0) {
      write_vtp(particle_points(snapshot), out.file("vtk/particles_" + number + ".vtp"), encoding);
      entries.push_back({snapshot.time, 3, "particles_" + number + ".vtp"});
    }
  }
  write_pvd(entries, out.file("vtk/run.pvd"));
  return static_cast<int>(reader.frames());
}

int export_run_vtk(const std::filesystem::path& run_dir, VtkEncoding encoding) {
  StagedOutput out(run_dir);
  const int frames = write_vtk_series(run_dir / "snapshots.bin", out, encoding);
  out.commit();
  return frames;
}

}  // namespace flapsim
