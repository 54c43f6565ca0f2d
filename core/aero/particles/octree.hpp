// The octree of the tree code (Barnes & Hut 1986) over elements with a centre and an extent (particles:
// none; segments: half their length). The Morton (Z-order) keys of the centres are sorted once, O(N log N),
// and cells split by octant until they hold at most `leaf_size` elements. Deterministic: keys tie-break on
// the element index, and the children of a cell are stored consecutively in octant order.
#pragma once

#include <span>
#include <vector>

namespace flapsim {

struct OctreeCell {
  double cx = 0, cy = 0, cz = 0;  // centre: the middle of the bounding box of the cell's elements, m
  double radius = 0;              // farthest reach of an element (distance of its centre + extent), m
  int begin = 0, end = 0;         // the cell's elements: Octree::order[begin .. end)
  int first_child = 0, children = 0;  // children consecutive in Octree::cells; none: a leaf
};

struct Octree {
  std::vector<OctreeCell> cells;  // cells[0] the root (none without elements)
  std::vector<int> order;         // element indices in tree order (a cell's elements are consecutive)
};

// `extent` empty: every element a point. Elements with equal keys (closer than 2^-21 of the box) share leaves.
Octree build_octree(std::span<const double> x, std::span<const double> y, std::span<const double> z,
                    std::span<const double> extent, int leaf_size);

// Morton order of points: their indices sorted by Z-order key (ties by index).
std::vector<int> morton_order(std::span<const double> x, std::span<const double> y, std::span<const double> z);

}  // namespace flapsim
