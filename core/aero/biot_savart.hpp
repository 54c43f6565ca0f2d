// Velocity induced by straight vortex segments (Katz & Plotkin 2001, eq. 10.115) with a Rankine cut-off
// core, and its fast evaluation over structured sheets of vortex rings (bound lattice plus wake).
//
// Core model: for a segment A->B of strength G and a target P (r1 = P - A, r2 = P - B, r0 = r1 - r2),
//   u = G / (4 pi) (r1 x r2) / max(|r1 x r2|^2, rc^2 |r0|^2) * r0 . (r1/|r1| - r2/|r2|).
// |r1 x r2| / |r0| is the distance h from the segment's line, so the cut-off turns the potential
// (1/h) profile into solid-body rotation (h / rc^2) inside radius rc and leaves it exact outside.
// A target on a segment's line (including its own end nodes) gets nothing from that segment.
#pragma once

#include <span>
#include <vector>

#include "core/common/types.hpp"

namespace flapsim {

// Velocity at p induced by the segment a -> b of strength gamma (right-handed about a -> b).
Vec3 segment_velocity(const Vec3& a, const Vec3& b, double gamma, const Vec3& p, double core_radius);

// A structured sheet of vortex rings: nodes (rows+1) x (cols+1), row-major, structure of arrays. Ring (r, c)
// has corners n(r,c), n(r,c+1), n(r+1,c+1), n(r+1,c); a positive strength runs its leading (row r) segment
// toward +c. Segments are stored once with their net strength (sheet_segment_strengths):
//   spanwise    k -> k+1         for node k = 0 .. nodes-2 (zero at the ends of rows),
//   streamwise  k -> k+(cols+1)  for node k = 0 .. rows*(cols+1)-1.
// Arrays are padded (kernel_padding) so the kernel runs whole blocks; padding strengths must be zero.
struct SheetView {
  int rows = 0, cols = 0;
  const double* x = nullptr;              // nodes, (rows+1) x (cols+1) + padding
  const double* y = nullptr;
  const double* z = nullptr;
  const double* span_strength = nullptr;    // (rows+1) x (cols+1) - 1 + padding, already divided by 4 pi
  const double* stream_strength = nullptr;  // rows x (cols+1) + padding, already divided by 4 pi
  double core_radius = 0;                   // Rankine cut-off of the sheet's segments, m
  const double* span_core2 = nullptr;       // per segment, like span_strength: its cut-off radius^2, m^2;
  const double* stream_core2 = nullptr;     // null: core_radius for every segment

  int nodes() const { return (rows + 1) * (cols + 1); }
  long long segments() const;  // distinct segments, row-end fillers excluded
};

// Entries every node and strength array of a sheet needs beyond its used length.
int kernel_padding(int cols);

// Net segment strengths / (4 pi) of a sheet from its ring strengths `gamma` (rows x cols): spanwise
// segment of node (r, c) carries gamma(r, c) - gamma(r-1, c), streamwise gamma(r, c-1) - gamma(r, c), with
// rings outside the sheet zero. Writes the padding too (zeros).
void sheet_segment_strengths(std::span<const double> gamma, int rows, int cols, std::span<double> span,
                             std::span<double> stream);

enum class Images {
  none,  // the sheets as given
  both,  // the sheets and their mirror images (y -> -y, opposite orientation: the symmetric half-model)
  only,  // the mirror images alone
};

// Induced velocities at many targets, in parallel over targets (OpenMP). Every target is summed by one
// thread in a fixed order, block by block with fixed lanes, so the result is the same for any thread
// count, schedule and vector width.
class BiotSavart {
 public:
  BiotSavart() = default;

  // Sizes the per-thread scratch for sheets of up to `max_nodes` nodes and `max_cols` columns.
  // Call before the hot loop; add() grows it itself if needed (an allocation).
  void reserve(int max_nodes, int max_cols);

  // out[k] += velocity at targets[k] induced by `sheets` (and/or their images). An image's field at P is
  // the reflection of the sheet's field at the reflected point: u_image(P) = M u(M P), M = diag(1, -1, 1).
  void add(std::span<const SheetView> sheets, std::span<const Vec3> targets, Images images,
           std::span<Vec3> out);

  // Segment-target evaluations done by add() so far (distinct segments times targets, images counted).
  long long evaluations() const { return evaluations_; }

 private:
  int scratch_nodes_ = 0;
  std::vector<std::vector<double>> scratch_;  // per thread: r = P - node (x, y, z) and |r|, 4 x scratch_nodes_
  long long evaluations_ = 0;
};

}  // namespace flapsim
