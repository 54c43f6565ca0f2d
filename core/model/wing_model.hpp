// The structural wing model: nodes, elements, sections, materials, stiffness zones and (optionally) the
// planform outline of the aerodynamic surface. A plain description, read from its files by load_wing_model()
// (core/case/input/wing_model_file.hpp; assets/moth/ is the shipped one, docs/wing-model-format.md); the
// finite-element code builds matrices from it, the scenes draw it.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/common/types.hpp"
#include "core/geometry/planform.hpp"
#include "core/model/skin_model.hpp"
#include "core/model/stiffness_zones.hpp"

namespace flapsim {

struct StructNode {
  int id = 0;            // the id used in the files (Table 1 numbering for the moth)
  Vec2 xy{0, 0};         // wing axes {a}, m; z = 0 on the undeformed wing
  bool clamped = false;  // root chord: every freedom fixed
  int source_line = 0;   // line of the nodes file, for messages
  std::string note{};    // free text from the file (provenance), may be empty
  // A clamped node with a root spring keeps its translations (and theta_z) fixed but turns in theta_x and
  // theta_y against this rotational stiffness, N m/rad (docs/structure.md, "Root springs"). Unset: rigid.
  std::optional<double> root_spring{};
};

enum class ElementShape { Beam2, Tri3, Quad4 };

struct StructElement {
  int id = 0;
  ElementShape shape = ElementShape::Beam2;
  std::array<int, 4> nodes{-1, -1, -1, -1};  // indices into WingModel::nodes (not ids); unused entries -1.
                                             // Skin elements go counter-clockwise seen from +z.
  int section = 0;                           // index into beam_sections (Beam2) or skin_sections (Tri3, Quad4)
  int source_line = 0;                       // line of the elements file, for messages
  std::string note{};                        // free text from the file (the vein's name), may be empty
  int zone = -1;                             // index into WingModel::stiffness_zones; -1: the wing-wide factor

  int node_count() const { return shape == ElementShape::Beam2 ? 2 : shape == ElementShape::Tri3 ? 3 : 4; }
  bool is_beam() const { return shape == ElementShape::Beam2; }
};

// Orthotropic in the plane of the skin (axis 1 along `fibre_angle` of the section); isotropic when E1 == E2
// and G12 == E1 / (2 (1 + nu12)).
struct Material {
  std::string name;
  double E1 = 0, E2 = 0;  // Young's moduli, N/m^2
  double nu12 = 0;        // Poisson's ratio
  double G12 = 0;         // in-plane shear modulus, N/m^2
  double density = 0;     // kg/m^3
};

// A vein: a tube (inner/outer radius) or given section constants.
struct BeamSection {
  std::string name;
  int material = 0;    // index into WingModel::materials
  int vein_type = 2;   // 1 = leading-edge vein, 2 = other vein (Table 2's beam types)
  double area = 0;     // m^2
  double I_bend = 0;   // second moment of area about either bending axis (round tube), m^4
  double J = 0;        // polar moment (torsion constant), m^4
  double inner_radius = 0, outer_radius = 0;  // m, when given as a tube; both 0 when given by area/I/J
};

// Skin (membrane and optional plate). The thickness varies with y: linearly from root to tip, or
// piecewise linearly through a profile of knots at fractions of the span (constant beyond the end knots).
struct SkinSection {
  std::string name;
  int material = 0;
  double thickness_root = 0;  // m, at y = 0 (the first profile value when a profile is given)
  double thickness_tip = 0;   // m, at y = span (the last profile value when a profile is given)
  double fibre_angle = 0;     // rad, material axis 1 from the x axis
  std::vector<double> profile_fraction{};   // knots, y / span, increasing from 0 to 1; empty: root-tip law
  std::vector<double> profile_thickness{};  // m, at the knots (same size as profile_fraction)

  double thickness(double y, double span) const;
};

// The files a model was read from, for messages of later checks.
struct WingModelFiles {
  std::filesystem::path nodes, elements, sections, materials, outline;  // outline empty if the model has none
};

struct WingModel {
  std::string name;
  std::filesystem::path source;  // the model.toml it was read from
  WingModelFiles files;
  std::vector<StructNode> nodes;
  std::vector<StructElement> elements;
  std::vector<Material> materials;
  std::vector<BeamSection> beam_sections;
  std::vector<SkinSection> skin_sections;
  std::optional<Planform> planform;  // the aerodynamic surface's outline; a bare structure may have none
  // Multiplies the out-of-plane stiffness terms (beam bending EI, beam torsion GJ, plate bending D) of every
  // element whose zone does not set its own: the corrugation factor, 300 for the moth (Table 2, Rees 1975).
  double out_of_plane_stiffness_factor = 1.0;
  SkinModel skin = SkinModel::Membrane;  // the skin the factors were set for (a case may choose another)
  std::vector<StiffnessZone> stiffness_zones;  // corrugation by region; elements name theirs

  int node_index(int id) const;  // -1 if no node has this id
  // The wing radius: the outline's largest y, else the nodes' (the skin thickness laws run from 0 to it).
  double span() const;
};

// What to call the model in messages: its model.toml, else its name.
std::string model_label(const WingModel& wing);

}  // namespace flapsim
