#include "core/output/wing_model_files.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/common/format.hpp"
#include "core/common/units.hpp"
#include "core/io/text_file.hpp"

namespace flapsim {
namespace {

// A TOML basic string: quotes, backslashes and control characters escaped.
std::string toml_string(const std::string& text) {
  std::string out = "\"";
  for (const unsigned char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\u%04x", c);
      out += escaped;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

// A table name: bare if it can be, else quoted.
std::string toml_key(const std::string& name) {
  const bool bare = !name.empty() && std::all_of(name.begin(), name.end(), [](unsigned char c) {
    return std::isalnum(c) || c == '_' || c == '-';
  });
  return bare ? name : toml_string(name);
}

// A CSV field: quoted (with "" for a quote) if it holds a comma, a quote or outer blanks.
std::string csv_field(const std::string& text) {
  const bool plain = text.find_first_of(",\"") == std::string::npos &&
                     (text.empty() || (text.front() != ' ' && text.back() != ' '));
  if (plain) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string number_array(const std::vector<double>& values) {
  std::string out = "[";
  for (std::size_t k = 0; k < values.size(); ++k) out += (k ? ", " : "") + exact_number(values[k]);
  return out + "]";
}

// Element ids, ten to a line.
std::string id_array(const std::vector<int>& ids) {
  std::string out = "[";
  for (std::size_t k = 0; k < ids.size(); ++k)
    out += (k == 0 ? "" : k % 10 == 0 ? ",\n  " : ", ") + std::to_string(ids[k]);
  return out + "]";
}

// Degrees that the reader's conversion (deg * kRadPerDeg) turns back into exactly `radians`: the nearest
// decimal, moved by an ulp or two where the product rounds the other way.
std::string degrees_reading_back_as(double radians) {
  double degrees = radians * kDegPerRad;
  for (int k = 0; k < 8 && degrees * kRadPerDeg != radians; ++k)
    degrees = std::nextafter(degrees, degrees * kRadPerDeg < radians ? HUGE_VAL : -HUGE_VAL);
  return exact_number(degrees);
}

std::string model_toml(const WingModel& model, const std::string& comment) {
  std::ostringstream s;
  s << "# Written by flapsim" << (model.source.empty() ? "" : " from " + model.source.string())
    << " (docs/wing-model-format.md).\n";
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);) s << "# " << line << "\n";
  s
    << "name = " << toml_string(model.name) << "\n"
    << "nodes = \"nodes.csv\"\nelements = \"elements.csv\"\nsections = \"sections.toml\"\n"
    << "materials = \"materials.toml\"\n";
  if (model.planform) s << "outline = \"outline.csv\"\n";
  s << "out_of_plane_stiffness_factor = " << exact_number(model.out_of_plane_stiffness_factor) << "\n"
    << "skin = \"" << name_of(kSkinModelNames, model.skin) << "\"\n";
  for (std::size_t z = 0; z < model.stiffness_zones.size(); ++z) {
    std::vector<int> ids;
    for (const auto& e : model.elements)
      if (e.zone == static_cast<int>(z)) ids.push_back(e.id);
    if (ids.empty()) continue;  // a zone of no element changes nothing (and the reader wants ids)
    const StiffnessZone& zone = model.stiffness_zones[z];
    s << "\n[zones." << toml_key(zone.name) << "]\nelements = " << id_array(ids) << "\n";
    for (const auto& term : kStiffnessTermNames)
      if (const auto& f = zone.factor(term.value)) s << term.name << "_factor = " << exact_number(*f) << "\n";
  }
  return s.str();
}

std::string nodes_csv(const WingModel& model) {
  const bool springs = std::any_of(model.nodes.begin(), model.nodes.end(), [](const StructNode& n) { return n.root_spring; });
  std::ostringstream s;
  s << "id,x_m,y_m,clamped" << (springs ? ",root_spring_N_m_per_rad" : "") << ",note\n";
  for (const auto& n : model.nodes) {
    s << n.id << "," << exact_number(n.xy.x()) << "," << exact_number(n.xy.y()) << "," << (n.clamped ? 1 : 0);
    if (springs) s << "," << (n.root_spring ? exact_number(*n.root_spring) : "");
    s << "," << csv_field(n.note) << "\n";
  }
  return s.str();
}

std::string elements_csv(const WingModel& model) {
  std::ostringstream s;
  s << "id,shape,n1,n2,n3,n4,section,note\n";
  for (const auto& e : model.elements) {
    s << e.id << "," << (e.is_beam() ? "beam" : e.shape == ElementShape::Tri3 ? "tri" : "quad");
    for (int k = 0; k < 4; ++k) s << "," << (k < e.node_count() ? std::to_string(model.nodes[e.nodes[k]].id) : "");
    const std::string& section = e.is_beam() ? model.beam_sections[e.section].name : model.skin_sections[e.section].name;
    s << "," << csv_field(section) << "," << csv_field(e.note) << "\n";
  }
  return s.str();
}

std::string sections_toml(const WingModel& model) {
  std::ostringstream s;
  for (const auto& b : model.beam_sections) {
    s << "[beam." << toml_key(b.name) << "]\nmaterial = " << toml_string(model.materials[b.material].name)
      << "\nvein_type = " << b.vein_type << "\n";
    if (b.outer_radius > 0)  // a tube: the reader derives A, I and J from the radii as it did the first time
      s << "inner_radius_m = " << exact_number(b.inner_radius) << "\nouter_radius_m = " << exact_number(b.outer_radius) << "\n";
    else
      s << "area_m2 = " << exact_number(b.area) << "\npolar_moment_m4 = " << exact_number(b.J)
        << "\nbending_moment_m4 = " << exact_number(b.I_bend) << "\n";
    s << "\n";
  }
  for (const auto& k : model.skin_sections) {
    s << "[skin." << toml_key(k.name) << "]\nmaterial = " << toml_string(model.materials[k.material].name) << "\n";
    if (k.profile_fraction.empty())
      s << "thickness_root_m = " << exact_number(k.thickness_root) << "\nthickness_tip_m = " << exact_number(k.thickness_tip) << "\n";
    else
      s << "profile_span_fraction = " << number_array(k.profile_fraction)
        << "\nprofile_thickness_m = " << number_array(k.profile_thickness) << "\n";
    s << "fibre_angle_deg = " << degrees_reading_back_as(k.fibre_angle) << "\n\n";
  }
  return s.str();
}

std::string materials_toml(const WingModel& model) {
  std::ostringstream s;
  for (const auto& m : model.materials)
    s << "[" << toml_key(m.name) << "]\nE1_Pa = " << exact_number(m.E1) << "\nE2_Pa = " << exact_number(m.E2)
      << "\nnu12 = " << exact_number(m.nu12) << "\nG12_Pa = " << exact_number(m.G12)
      << "\ndensity_kg_m3 = " << exact_number(m.density) << "\n\n";
  return s.str();
}

std::string outline_csv(const Planform& planform) {
  std::ostringstream s;
  s << "x_m,y_m\n";
  for (const Vec2& p : planform.outline()) s << exact_number(p.x()) << "," << exact_number(p.y()) << "\n";
  return s.str();
}

}  // namespace

void write_wing_model(const WingModel& model, const StagedOutput& out, const std::string& comment) {
  write_text_file(out.file("model.toml"), model_toml(model, comment));
  write_text_file(out.file("nodes.csv"), nodes_csv(model));
  write_text_file(out.file("elements.csv"), elements_csv(model));
  write_text_file(out.file("sections.toml"), sections_toml(model));
  write_text_file(out.file("materials.toml"), materials_toml(model));
  if (model.planform) write_text_file(out.file("outline.csv"), outline_csv(*model.planform));
}

}  // namespace flapsim
