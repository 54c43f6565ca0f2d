// The flapping wings and their wake at one step, as the frames of `flapsim render` and the paper's Fig. 5
// draw them: each wing's surface coloured by a field per panel, its panel wireframe, its veins and
// structural nodes (with a structure model), the shed wake lattice as lines or as translucent surfaces
// coloured by wake circulation (WakeStyle), the particle wake's particles, axes, the freestream arrow, a
// slim body at the wing root, colour bars and a panel.
//
// An animation keeps its colour ranges and its camera for every frame (WingSceneScales, from all of
// them), so colours mean the same throughout and the view does not jump.
#pragma once

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "core/aero/snapshot.hpp"
#include "core/output/view_spec.hpp"
#include "core/scene/colour_map.hpp"
#include "core/scene/orbit_camera.hpp"
#include "core/scene/scene.hpp"

namespace flapsim::scene {

// What a wing scene draws, Box2D-style: a definition with defaults.
struct WingSceneOptions {
  WingField field = WingField::DeltaCp;
  bool wake = true;         // the lattice wake, drawn in `wake_style`
  WakeStyle wake_style = WakeStyle::Lines;
  bool particles = true;    // the particle wake's particles (and their mirror images) as shaded spheres
  bool wireframe = true;    // panel edges
  bool veins = true;        // the structure's beam elements, on a wing that has a structure
  bool nodes = true;        // the structure's nodes, likewise
  bool axes = true;
  bool freestream_arrow = true;
  bool body = true;
  CameraOrbit camera;  // = camera_preset("iso")
  int width_px = 1280, height_px = 720;  // the image's size: the view's aspect, the plot strip's height
  Vec3 freestream{1, 0, 0};               // V_inf in {i}, m/s: the arrow's direction and label
  std::optional<Panel> panel;             // title, rows and plot from the caller; a "time (step)" row added
  std::optional<Viewport> viewport;       // of the 3-D view; default: the image, less the panel's room
};

// With a panel the 3-D view takes the left 56 % of the image and the panel the rest; a plot goes in a
// strip under the view, kPlotStripPx (at UI scale 1) or at most half the image high.
constexpr double kViewShareBesidePanel = 0.56;
constexpr double kPlotStripPx = 130;

// Colour ranges and the camera's framing of a whole animation.
struct WingSceneScales {
  ColourRange field;  // of the options' field, in its display unit (Delta Cp; m^2/s; mm)
  double wake = 1;    // wake circulation limit, m^2/s: the diverging map spans [-wake, wake]
  double particle_vorticity = 1;  // 1/s: the particles' map spans [0, this] of their core vorticity
  Framing framing;    // the wings' outlines in every frame and the bulk of the last frame's wake
};

// Gathers the scales from the frames of an animation, in order. Ranges are the 1st to 99th percentile
// of the field over every panel of every frame (the impulsive start's spike would otherwise wash out
// the rest) and the 99th percentile of |circulation| over the last frame's wake (a shed ring keeps its
// circulation, so the last wake holds every value shed). The framing holds the wings' outline corners in
// every frame and the last frame's wake nodes and particles inside the middle half (quartile to quartile,
// per axis) of them: the wing stays large and in view all the beat, while the far wake (and the odd node
// flung out by the roll-up) may leave it. The particles' range is the 98th percentile of the last frame's
// core vorticity (core_vorticity(), core/aero/particles/particle_field.hpp): the newest particles are the
// strongest, and cores only spread as they age.
class WingSceneScaler {
 public:
  explicit WingSceneScaler(WingField field) : field_(field) {}
  void add(const AeroSnapshot& snapshot);
  WingSceneScales scales() const;  // throws std::logic_error before the first add()

 private:
  WingField field_;
  std::vector<double> field_values_;
  std::vector<double> wake_magnitudes_;  // of the last frame
  std::vector<Vec3> wake_nodes_;         // of the last frame, and its particles
  std::vector<double> particle_vorticity_;  // of the last frame
  Framing wings_;                        // the outline corners of every frame
  bool any_ = false;
};

// A field's value per panel (n_chord x n_span) or, for the deflection, per corner ((n_chord+1) x (n_span+1)),
// in its display unit; empty for WingField::None. A rigid wing's deflection is all zeros.
std::vector<double> field_values(const WingSnapshot& wing, WingField field);
std::string field_title(WingField field);  // the colour bar's title, with the unit

// Per wing: 2 n_chord n_span surface triangles, n_chord (n_span+1) + n_span (n_chord+1) wireframe segments,
// with a structure one segment per vein and one point per node, and its wake: as lines, (wake_rows+1)
// n_span + wake_rows (n_span+1) segments, each coloured by the mean circulation of the one or two rings it
// bounds; as surfaces, 2 wake_rows n_span triangles at opacity 0.45, each ring's colour, with smooth corner
// normals so the renderer's head-light shades the rolled-up sheet. A sphere of radius 0.35 sigma per
// particle, and per mirror image of one when the snapshot has image wings, coloured by its core vorticity
// (ColourMap::bright); then the body, axes and arrow. Colour bars: the wing field's, else the particles'
// (else, for wake lines, the wake circulation's); wake surfaces always add the wake circulation's, fixed
// by the scales like every range.
Scene wing_scene(const AeroSnapshot& snapshot, const WingSceneOptions& options, const WingSceneScales& scales);

}  // namespace flapsim::scene
