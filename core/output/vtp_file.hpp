// VTK XML PolyData (.vtp) and collection (.pvd) files as Kitware's "VTK File Formats" (VTK User's Guide,
// XML file formats) defines them; ParaView and VisIt read both. No VTK library needed. Binary by default:
// every data array raw in the file's AppendedData block (little-endian, each preceded by its byte count as
// a UInt64); ASCII on request, every array written out as text.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/common/enum_names.hpp"
#include "core/common/types.hpp"

namespace flapsim {

enum class VtkEncoding { Binary, Ascii };
inline constexpr EnumNames<VtkEncoding, 2> kVtkEncodingNames{{{"binary", VtkEncoding::Binary}, {"ascii", VtkEncoding::Ascii}}};

struct VtpArray {
  std::string name;
  int components = 1;          // values per point or cell
  bool integer = false;        // Int32 instead of Float32
  std::vector<double> values{};  // (points or cells) x components
};

// One PolyData piece. Cells are numbered as VTK orders them: the vertices, then the lines, then the
// polygons, so cell_data arrays hold (verts + lines + polys) tuples in that order.
struct PolyData {
  std::vector<Vec3> points;
  std::vector<int> verts;                   // point index of each vertex cell
  std::vector<std::array<int, 2>> lines;    // point indices
  std::vector<std::vector<int>> polys;      // point indices, counter-clockwise about the outward normal
  std::vector<VtpArray> point_data;
  std::vector<VtpArray> cell_data;
  std::optional<double> time;               // s: the field data TimeValue ParaView reads as the time

  std::size_t cells() const { return verts.size() + lines.size() + polys.size(); }
};

// Writes `data` as one piece; throws std::invalid_argument for an array of the wrong length or a point
// index out of range, InputError naming `file` if it cannot be written. Point coordinates and the time are
// Float64, data arrays Float32 or Int32, connectivity and offsets Int32. As ASCII, numbers are written in
// the shortest form that reads back to the same value, independent of the locale.
void write_vtp(const PolyData& data, const std::filesystem::path& file, VtkEncoding encoding = VtkEncoding::Binary);

struct PvdEntry {
  double time = 0;   // s
  int part = 0;      // datasets of the same time step with different parts are shown together
  std::string file;  // relative to the .pvd
};

// Writes a ParaView collection listing `entries` in order; throws InputError naming `file` if it cannot.
void write_pvd(const std::vector<PvdEntry>& entries, const std::filesystem::path& file);

}  // namespace flapsim
