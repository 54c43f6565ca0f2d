#include "core/output/vtp_file.hpp"

#include <charconv>
#include <fstream>
#include <stdexcept>

#include "core/common/errors.hpp"

namespace flapsim {
namespace {

template <class T>
void put_number(std::ofstream& out, T value) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, value).ptr;
  out.write(text, end - text);
}

// A DataArray element: values separated by spaces, a line per tuple.
void put_array(std::ofstream& out, const VtpArray& array, std::size_t tuples) {
  if (array.values.size() != tuples * array.components)
    throw std::invalid_argument("vtp array '" + array.name + "' holds " + std::to_string(array.values.size()) +
                                " values, expected " + std::to_string(tuples * array.components));
  out << "        <DataArray type=\"" << (array.integer ? "Int32" : "Float32") << "\" Name=\"" << array.name
      << "\" NumberOfComponents=\"" << array.components << "\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < array.values.size(); ++i) {
    if (array.integer)
      put_number(out, static_cast<int>(array.values[i]));
    else
      put_number(out, static_cast<float>(array.values[i]));
    out << ((i + 1) % array.components == 0 ? '\n' : ' ');
  }
  out << "        </DataArray>\n";
}

void put_data(std::ofstream& out, const char* element, const std::vector<VtpArray>& arrays, std::size_t tuples) {
  out << "      <" << element;
  if (!arrays.empty()) out << " Scalars=\"" << arrays.front().name << "\"";  // ParaView colours by it first
  out << ">\n";
  for (const VtpArray& a : arrays) put_array(out, a, tuples);
  out << "      </" << element << ">\n";
}

// A cell block (Verts, Lines, Polys) as its connectivity and offsets arrays.
template <class Cells>
void put_cells(std::ofstream& out, const char* element, const Cells& cells, std::size_t points) {
  out << "      <" << element << ">\n        <DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">\n";
  std::vector<int> offsets;
  int offset = 0;
  for (const auto& cell : cells) {
    for (const int p : cell) {
      if (p < 0 || static_cast<std::size_t>(p) >= points)
        throw std::invalid_argument("vtp cell refers to point " + std::to_string(p) + " of " + std::to_string(points));
      put_number(out, p);
      out << ' ';
    }
    out << '\n';
    offsets.push_back(offset += static_cast<int>(std::size(cell)));
  }
  out << "        </DataArray>\n        <DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">\n";
  for (const int o : offsets) {
    put_number(out, o);
    out << '\n';
  }
  out << "        </DataArray>\n      </" << element << ">\n";
}

void check_written(const std::ofstream& out, const std::filesystem::path& file) {
  if (!out) throw InputError(file.string(), 0, "cannot write the file");
}

}  // namespace

void write_vtp(const PolyData& data, const std::filesystem::path& file) {
  std::ofstream out(file);
  check_written(out, file);
  std::vector<std::array<int, 1>> verts;
  for (const int v : data.verts) verts.push_back({v});
  out << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\">\n  <PolyData>\n"
      << "    <Piece NumberOfPoints=\"" << data.points.size() << "\" NumberOfVerts=\"" << verts.size()
      << "\" NumberOfLines=\"" << data.lines.size() << "\" NumberOfStrips=\"0\" NumberOfPolys=\""
      << data.polys.size() << "\">\n";
  put_data(out, "PointData", data.point_data, data.points.size());
  put_data(out, "CellData", data.cell_data, data.cells());
  out << "      <Points>\n        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const Vec3& p : data.points) {
    put_number(out, p.x());
    out << ' ';
    put_number(out, p.y());
    out << ' ';
    put_number(out, p.z());
    out << '\n';
  }
  out << "        </DataArray>\n      </Points>\n";
  put_cells(out, "Verts", verts, data.points.size());
  put_cells(out, "Lines", data.lines, data.points.size());
  put_cells(out, "Polys", data.polys, data.points.size());
  out << "    </Piece>\n  </PolyData>\n</VTKFile>\n";
  out.flush();
  check_written(out, file);
}

void write_pvd(const std::vector<PvdEntry>& entries, const std::filesystem::path& file) {
  std::ofstream out(file);
  check_written(out, file);
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "  <Collection>\n";
  for (const PvdEntry& e : entries) {
    out << "    <DataSet timestep=\"";
    put_number(out, e.time);
    out << "\" group=\"\" part=\"" << e.part << "\" file=\"" << e.file << "\"/>\n";
  }
  out << "  </Collection>\n</VTKFile>\n";
  out.flush();
  check_written(out, file);
}

}  // namespace flapsim
