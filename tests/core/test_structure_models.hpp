// Small wing models built in code for the structure tests: cantilevers, plates, patch-test meshes.
#pragma once

#include <cmath>
#include <numbers>
#include <vector>

#include <algorithm>
#include <functional>
#include <initializer_list>
#include <string>

#include "core/common/errors.hpp"
#include "core/structure/fe_model.hpp"
#include "core/structure/static_solver.hpp"
#include "core/structure/stiffness_parameters.hpp"

namespace flapsim::test {

inline Material isotropic(double E, double nu, double density) {
  return {"isotropic", E, E, nu, E / (2 * (1 + nu)), density};
}

// Round tube section constants: A = pi (ro^2 - ri^2), I = pi/4 (ro^4 - ri^4), J = 2 I.
inline BeamSection tube(double r_inner, double r_outer) {
  const double pi = std::numbers::pi;
  const double I = pi / 4 * (std::pow(r_outer, 4) - std::pow(r_inner, 4));
  return {"tube", 0, 2, pi * (r_outer * r_outer - r_inner * r_inner), I, 2 * I};
}

inline int add_node(WingModel& w, double x, double y, bool clamped = false) {
  w.nodes.push_back({static_cast<int>(w.nodes.size()) + 1, Vec2(x, y), clamped, 0, {}});
  return static_cast<int>(w.nodes.size()) - 1;
}

inline void add_element(WingModel& w, ElementShape shape, std::array<int, 4> nodes, int section = 0) {
  w.elements.push_back({static_cast<int>(w.elements.size()) + 1, shape, nodes, section, 0, {}});
}

// Beam of `elements` equal elements from the clamped node at the origin along the unit direction
// (cos angle, sin angle); angle pi/2 puts it along the span axis y.
inline WingModel cantilever(int elements, double length, const BeamSection& section, const Material& material,
                            double angle = std::numbers::pi / 2) {
  WingModel w;
  w.name = "cantilever";
  w.materials = {material};
  w.beam_sections = {section};
  const Vec2 dir(std::cos(angle), std::sin(angle));
  for (int k = 0; k <= elements; ++k) {
    const Vec2 p = dir * (length * k / elements);
    add_node(w, p.x(), p.y(), k == 0);
  }
  for (int k = 0; k < elements; ++k) add_element(w, ElementShape::Beam2, {k, k + 1, -1, -1});
  return w;
}

// Rectangular plate [0, chord] x [0, span] of nx x ny quads (or 2 nx ny triangles), thickness from
// t_root at y = 0 to t_tip at y = span; no node clamped.
inline WingModel plate(int nx, int ny, double chord, double span, double t_root, double t_tip,
                       const Material& material, bool triangles) {
  WingModel w;
  w.name = "plate";
  w.materials = {material};
  w.skin_sections = {{"skin", 0, t_root, t_tip, 0.0, {}, {}}};
  w.planform = Planform::rectangle(span, chord);
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) add_node(w, chord * i / nx, span * j / ny);
  auto at = [nx](int i, int j) { return j * (nx + 1) + i; };
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const int a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      if (triangles) {
        add_element(w, ElementShape::Tri3, {a, b, c, -1});
        add_element(w, ElementShape::Tri3, {a, c, d, -1});
      } else {
        add_element(w, ElementShape::Quad4, {a, b, c, d});
      }
    }
  }
  return w;
}

// plate() with a grillage of veins (section 0) along every grid line, the root row y = 0 clamped when
// `clamped`: every node lies on a beam, so each dof set has stiffness at every free node.
inline WingModel veined_plate(int nx, int ny, double chord, double span, const Material& material,
                              const BeamSection& vein, bool triangles, bool clamped) {
  WingModel w = plate(nx, ny, chord, span, 60e-6, 40e-6, material, triangles);
  w.name = "veined plate";
  w.beam_sections = {vein};
  auto at = [nx](int i, int j) { return j * (nx + 1) + i; };
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      if (i < nx) add_element(w, ElementShape::Beam2, {at(i, j), at(i + 1, j), -1, -1});
      if (j < ny) add_element(w, ElementShape::Beam2, {at(i, j), at(i, j + 1), -1, -1});
    }
  for (auto& n : w.nodes) n.clamped = clamped && n.xy.y() == 0.0;
  return w;
}

// veined_plate() clamped at its root row, in three stiffness zones: 0 the spanwise veins (along y), 1 the
// chordwise veins (along x), 2 the skin; every zone factor unset (the wing-wide factor).
inline WingModel zoned_veined_plate(int nx, int ny, double chord, double span, const Material& material,
                                    const BeamSection& vein) {
  WingModel w = veined_plate(nx, ny, chord, span, material, vein, false, true);
  w.stiffness_zones = {{"spanwise veins", {}}, {"chordwise veins", {}}, {"skin", {}}};
  for (auto& e : w.elements) {
    const bool spanwise = e.is_beam() && w.nodes[e.nodes[0]].xy.x() == w.nodes[e.nodes[1]].xy.x();
    e.zone = !e.is_beam() ? 2 : spanwise ? 0 : 1;
  }
  return w;
}

// Values of zoned_plate(): the spanwise veins' bending and torsion factors, the chordwise veins' (both
// terms), the skin's plate factor and the root springs (N m/rad).
struct ZonedPlateValues {
  double spanwise_bending, spanwise_torsion, chordwise, skin, root_spring;
};

// zoned_veined_plate() of 3 x 4 cells, 20 x 50 mm, cuticle (Smith 1996, Table 2) with the Table 2 vein,
// its zone factors and root springs set to `v`.
inline WingModel zoned_plate(const ZonedPlateValues& v) {
  WingModel w = zoned_veined_plate(3, 4, 0.02, 0.05, isotropic(1.0e10, 0.3, 1200.0), tube(60e-6, 70e-6));
  w.stiffness_zones[0].factor(StiffnessTerm::BeamBending) = v.spanwise_bending;
  w.stiffness_zones[0].factor(StiffnessTerm::BeamTorsion) = v.spanwise_torsion;
  w.stiffness_zones[1].factor(StiffnessTerm::BeamBending) = v.chordwise;
  w.stiffness_zones[1].factor(StiffnessTerm::BeamTorsion) = v.chordwise;
  w.stiffness_zones[2].factor(StiffnessTerm::PlateBending) = v.skin;
  for (auto& node : w.nodes)
    if (node.clamped) node.root_spring = v.root_spring;
  return w;
}

// The five parameters of a zoned_plate(), in ZonedPlateValues' order (the chordwise veins' two terms
// tied); factors bounded by [10, 3000], the springs by [1e-5, 1] N m/rad.
inline std::vector<StiffnessParameter> zoned_plate_parameters(const WingModel& w) {
  using T = StiffnessTerm;
  std::vector<int> root;
  for (std::size_t n = 0; n < w.nodes.size(); ++n)
    if (w.nodes[n].clamped) root.push_back(static_cast<int>(n));
  return {{"spanwise bending", {{0, T::BeamBending}}, {}, 10, 3000},
          {"spanwise torsion", {{0, T::BeamTorsion}}, {}, 10, 3000},
          {"chordwise veins", {{1, T::BeamBending}, {1, T::BeamTorsion}}, {}, 10, 3000},
          {"skin", {{2, T::PlateBending}}, {}, 10, 3000},
          {"root", {}, root, 1e-5, 1}};
}

// The message of the InputError `f` throws, or "no InputError".
inline std::string input_error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no InputError";
}

// Static response (u v w theta_x theta_y theta_z) of the last node to one load component there.
inline Eigen::Matrix<double, 6, 1> tip_response(const WingModel& wing, const StructureOptions& o, Dof load_dof,
                                                double load) {
  const FeModel fe = assemble_fe_model(wing, o);
  NodalField loads = NodalField::Zero(6, static_cast<int>(wing.nodes.size()));
  const int tip = static_cast<int>(wing.nodes.size()) - 1;
  loads(static_cast<int>(load_dof), tip) = load;
  return fe.dofs.scatter(StaticSolver(fe).solve(fe.dofs.gather(loads))).col(tip);
}

// The distorted five-quad patch of MacNeal & Harder (Finite Elem. Anal. Des. 1, 1985), 0.24 x 0.12 with
// four interior nodes (nodes 4-7 here); each quad split into two triangles when `triangles`.
inline WingModel distorted_patch(const Material& material, double thickness, bool triangles) {
  WingModel w;
  w.name = "patch";
  w.materials = {material};
  w.skin_sections = {{"skin", 0, thickness, thickness, 0.0, {}, {}}};
  w.planform = Planform::rectangle(0.12, 0.24);
  for (const auto& [x, y] : std::vector<std::pair<double, double>>{
           {0, 0}, {0.24, 0}, {0.24, 0.12}, {0, 0.12}, {0.04, 0.02}, {0.18, 0.03}, {0.16, 0.08}, {0.08, 0.08}})
    add_node(w, x, y);
  const std::vector<std::array<int, 4>> quads{{0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}, {4, 5, 6, 7}};
  for (const auto& q : quads) {
    if (triangles) {
      add_element(w, ElementShape::Tri3, {q[0], q[1], q[2], -1});
      add_element(w, ElementShape::Tri3, {q[0], q[2], q[3], -1});
    } else {
      add_element(w, ElementShape::Quad4, q);
    }
  }
  return w;
}

// Patch test on distorted_patch(): prescribes `exact` (a nodal field) at the four corner nodes for the
// listed freedoms, solves K_ii q_i = -K_ib q_b for them at the interior nodes 4-7, and returns the largest
// interior error relative to the largest prescribed value.
inline double patch_test_error(const FeModel& fe, const NodalField& exact, std::initializer_list<Dof> freedoms) {
  std::vector<int> inner, outer;
  for (int k = 0; k < fe.dofs.size(); ++k) {
    if (std::find(freedoms.begin(), freedoms.end(), fe.dofs.dof_of(k)) == freedoms.end()) continue;
    (fe.dofs.node_of(k) >= 4 ? inner : outer).push_back(k);
  }
  const Eigen::MatrixXd K(fe.K);
  const Eigen::VectorXd q = fe.dofs.gather(exact);
  const auto n_in = static_cast<Eigen::Index>(inner.size()), n_out = static_cast<Eigen::Index>(outer.size());
  Eigen::MatrixXd Kii(n_in, n_in), Kib(n_in, n_out);
  Eigen::VectorXd qi(n_in), qb(n_out);
  for (Eigen::Index i = 0; i < n_in; ++i) {
    qi[i] = q[inner[i]];
    for (Eigen::Index j = 0; j < n_in; ++j) Kii(i, j) = K(inner[i], inner[j]);
    for (Eigen::Index j = 0; j < n_out; ++j) Kib(i, j) = K(inner[i], outer[j]);
  }
  for (Eigen::Index j = 0; j < n_out; ++j) qb[j] = q[outer[j]];
  const Eigen::VectorXd solved = Kii.ldlt().solve(-Kib * qb);
  return (solved - qi).cwiseAbs().maxCoeff() / q.cwiseAbs().maxCoeff();
}

}  // namespace flapsim::test
