// The [structure] section of a case file.
#include <gtest/gtest.h>

#include <fstream>

#include "core/case/input/structure_section.hpp"
#include "core/common/errors.hpp"
#include "core/io/shipped_data.hpp"

using namespace flapsim;

namespace {

StructureOptions parse(const std::string& text, const std::filesystem::path& file = "cases/run.toml") {
  const toml::table doc = parse_toml_text(text, file.string());
  return parse_structure_options(*doc["structure"].as_table(), file);
}

std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no InputError";
}

}  // namespace

// Left out, the model is the shipped moth, and the skin and stiffness factor the model's own (the moth's:
// the membrane, 300).
TEST(StructureOptions, DefaultsAreThePapers) {
  const StructureOptions o = parse("[structure]\n");
  EXPECT_EQ(o.dofs, DofSet::Paper);
  EXPECT_FALSE(o.skin.has_value());
  EXPECT_FALSE(o.stiffness_factor.has_value());
  WingModel wing;
  EXPECT_EQ(o.skin_for(wing), SkinModel::Membrane);
  wing.out_of_plane_stiffness_factor = 300.0;
  wing.skin = SkinModel::Plate;
  EXPECT_EQ(o.factor_for(wing), 300.0);
  EXPECT_EQ(o.skin_for(wing), SkinModel::Plate);
  EXPECT_EQ(o.modes, 4);
  EXPECT_EQ(o.model_or_moth(), asset_path("moth/model.toml"));
}

TEST(StructureOptions, ReadsEveryKey) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "flapsim_structure_options";
  std::filesystem::create_directories(dir / "wings");
  std::ofstream(dir / "wings" / "model.toml") << "# a model\n";
  const StructureOptions o = parse(
      "[structure]\nmodel = \"wings/model.toml\"\ndofs = \"full\"\nskin = \"plate\"\nstiffness_factor = 150\n"
      "modes = 10\n",
      dir / "run.toml");
  EXPECT_EQ(o.model, dir / "wings" / "model.toml");  // relative to the case file
  std::filesystem::remove_all(dir);
  EXPECT_EQ(o.dofs, DofSet::Full);
  EXPECT_EQ(o.skin, SkinModel::Plate);
  EXPECT_EQ(o.stiffness_factor, 150.0);
  EXPECT_EQ(o.modes, 10);
  EXPECT_EQ(parse("[structure]\nmodel = \"moth\"\n").model, asset_path("moth/model.toml"));
  EXPECT_EQ(parse("[structure]\nmodel = \"asset:moth/model.toml\"\n").model, asset_path("moth/model.toml"));
  EXPECT_EQ(parse("[structure]\nstiffness_factor = 2.5\n").stiffness_factor, 2.5);
}

TEST(StructureOptions, BadInputNamesFileLineAndKey) {
  EXPECT_EQ(error_of("[structure]\nmodes = 4\nstifness_factor = 3\n"),
            "cases/run.toml:3: [structure] unknown key 'stifness_factor' (did you mean 'stiffness_factor'?)");
  EXPECT_EQ(error_of("[structure]\nelements = 3\n"),
            "cases/run.toml:2: [structure] unknown key 'elements'; expected one of 'dofs', 'model', 'modes', 'skin', "
            "'stiffness_factor'");
  EXPECT_EQ(error_of("[structure]\ndofs = \"all\"\n"),
            "cases/run.toml:2: [structure] dofs: expected one of 'paper', 'full', got \"all\"");
  EXPECT_EQ(error_of("[structure]\nskin = 1\n"), "cases/run.toml:2: [structure] skin: expected a string, got the integer 1");
  EXPECT_EQ(error_of("[structure]\nstiffness_factor = -3.0\n"),
            "cases/run.toml:2: [structure] stiffness_factor: expected a number in [1e-06, 1e+06] (a factor), got -3");
  EXPECT_EQ(error_of("[structure]\nstiffness_factor = \"300\"\n"),
            "cases/run.toml:2: [structure] stiffness_factor: expected a number, got the string \"300\"");
  EXPECT_EQ(error_of("[structure]\nmodes = 2.5\n"), "cases/run.toml:2: [structure] modes: expected an integer, got the number 2.5");
  EXPECT_EQ(error_of("[structure]\nmodes = 0\n"), "cases/run.toml:2: [structure] modes: expected an integer in [1, 100], got 0");
  EXPECT_EQ(error_of("[structure]\nmodel = \"nowhere/model.toml\"\n"),
            "cases/run.toml:2: [structure] model: no such file 'cases/nowhere/model.toml'");
}
