#include "core/output/vtp_file.hpp"

#include <bit>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "core/common/errors.hpp"

namespace flapsim {
namespace {

static_assert(std::endian::native == std::endian::little, "the appended data is written as it is in memory");

template <class T>
void put_number(std::string& out, T value) {
  char text[32];
  out.append(text, std::to_chars(text, text + sizeof text, value).ptr);
}

template <class T>
constexpr const char* vtk_type() {
  if constexpr (std::is_same_v<T, float>) return "Float32";
  if constexpr (std::is_same_v<T, double>) return "Float64";
  return "Int32";
}

// The XML of one file and, for the binary encoding, its AppendedData block.
class VtkXml {
 public:
  explicit VtkXml(VtkEncoding encoding) : encoding_(encoding) {}

  std::string xml;

  // A DataArray element of `values` (T: float, double or int), `attributes` before the format.
  template <class T, class Values>
  void array(const std::string& indent, const std::string& attributes, const Values& values, int components) {
    xml += indent + "<DataArray type=\"" + vtk_type<T>() + "\"" + attributes;
    if (encoding_ == VtkEncoding::Binary) {
      xml += " format=\"appended\" offset=\"" + std::to_string(appended_.size()) + "\"/>\n";
      const std::uint64_t bytes = std::size(values) * sizeof(T);
      append_raw(&bytes, sizeof bytes);
      for (const auto v : values) {
        const T t = static_cast<T>(v);
        append_raw(&t, sizeof t);
      }
      return;
    }
    xml += " format=\"ascii\">\n";
    std::size_t n = 0;
    for (const auto v : values) {
      put_number(xml, static_cast<T>(v));
      xml += ++n % components == 0 ? '\n' : ' ';
    }
    xml += indent + "</DataArray>\n";
  }

  // The whole file: the XML, then (binary) the appended block.
  std::string file_text() const {
    std::string text = "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\"";
    if (encoding_ == VtkEncoding::Binary) text += " header_type=\"UInt64\"";
    text += ">\n" + xml;
    if (encoding_ == VtkEncoding::Binary) text += "  <AppendedData encoding=\"raw\">\n   _" + appended_ + "\n  </AppendedData>\n";
    return text + "</VTKFile>\n";
  }

 private:
  void append_raw(const void* bytes, std::size_t size) { appended_.append(static_cast<const char*>(bytes), size); }

  VtkEncoding encoding_;
  std::string appended_;
};

void put_data(VtkXml& out, const char* element, const std::vector<VtpArray>& arrays, std::size_t tuples) {
  out.xml += std::string("      <") + element;
  if (!arrays.empty()) out.xml += " Scalars=\"" + arrays.front().name + "\"";  // ParaView colours by it first
  out.xml += ">\n";
  for (const VtpArray& a : arrays) {
    if (a.values.size() != tuples * a.components)
      throw std::invalid_argument("vtp array '" + a.name + "' holds " + std::to_string(a.values.size()) +
                                  " values, expected " + std::to_string(tuples * a.components));
    const std::string attributes = " Name=\"" + a.name + "\" NumberOfComponents=\"" + std::to_string(a.components) + "\"";
    if (a.integer)
      out.array<int>("        ", attributes, a.values, a.components);
    else
      out.array<float>("        ", attributes, a.values, a.components);
  }
  out.xml += std::string("      </") + element + ">\n";
}

// A cell block (Verts, Lines, Polys) as its connectivity and offsets arrays.
template <class Cells>
void put_cells(VtkXml& out, const char* element, const Cells& cells, std::size_t points) {
  std::vector<int> connectivity, offsets;
  for (const auto& cell : cells) {
    for (const int p : cell) {
      if (p < 0 || static_cast<std::size_t>(p) >= points)
        throw std::invalid_argument("vtp cell refers to point " + std::to_string(p) + " of " + std::to_string(points));
      connectivity.push_back(p);
    }
    offsets.push_back(static_cast<int>(connectivity.size()));
  }
  out.xml += std::string("      <") + element + ">\n";
  out.array<int>("        ", " Name=\"connectivity\"", connectivity, 1);
  out.array<int>("        ", " Name=\"offsets\"", offsets, 1);
  out.xml += std::string("      </") + element + ">\n";
}

void write_text(const std::string& text, const std::filesystem::path& file) {
  std::ofstream out(file, std::ios::binary);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  out.flush();
  if (!out) throw InputError(file.string(), 0, "cannot write the file");
}

}  // namespace

void write_vtp(const PolyData& data, const std::filesystem::path& file, VtkEncoding encoding) {
  VtkXml out(encoding);
  std::vector<std::array<int, 1>> verts;
  for (const int v : data.verts) verts.push_back({v});
  out.xml += "  <PolyData>\n";
  if (data.time) {
    out.xml += "    <FieldData>\n";
    out.array<double>("      ", " Name=\"TimeValue\" NumberOfTuples=\"1\"", std::array<double, 1>{*data.time}, 1);
    out.xml += "    </FieldData>\n";
  }
  out.xml += "    <Piece NumberOfPoints=\"" + std::to_string(data.points.size()) + "\" NumberOfVerts=\"" +
             std::to_string(verts.size()) + "\" NumberOfLines=\"" + std::to_string(data.lines.size()) +
             "\" NumberOfStrips=\"0\" NumberOfPolys=\"" + std::to_string(data.polys.size()) + "\">\n";
  put_data(out, "PointData", data.point_data, data.points.size());
  put_data(out, "CellData", data.cell_data, data.cells());
  std::vector<double> xyz;
  xyz.reserve(3 * data.points.size());
  for (const Vec3& p : data.points) xyz.insert(xyz.end(), {p.x(), p.y(), p.z()});
  out.xml += "      <Points>\n";
  out.array<double>("        ", " NumberOfComponents=\"3\"", xyz, 3);
  out.xml += "      </Points>\n";
  put_cells(out, "Verts", verts, data.points.size());
  put_cells(out, "Lines", data.lines, data.points.size());
  put_cells(out, "Polys", data.polys, data.points.size());
  out.xml += "    </Piece>\n  </PolyData>\n";
  write_text(out.file_text(), file);
}

void write_pvd(const std::vector<PvdEntry>& entries, const std::filesystem::path& file) {
  std::string text = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
                     "  <Collection>\n";
  for (const PvdEntry& e : entries) {
    text += "    <DataSet timestep=\"";
    put_number(text, e.time);
    text += "\" group=\"\" part=\"" + std::to_string(e.part) + "\" file=\"" + e.file + "\"/>\n";
  }
  text += "  </Collection>\n</VTKFile>\n";
  write_text(text, file);
}

}  // namespace flapsim
