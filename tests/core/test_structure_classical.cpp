// Plate-only and beam-only models, read from model files written here, against classical frequencies: a
// clamped square plate of DKT skin with no veins and no outline (Leissa), an Euler-Bernoulli cantilever of
// veins only, with no skin and no outline, clamped and on a root spring (the nodes file's spring column).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <random>

#include "core/case/input/wing_model_file.hpp"
#include "core/structure/fe_model.hpp"
#include "core/structure/modal_analysis.hpp"
#include "tests/core/test_structure_models.hpp"

using namespace flapsim;
using std::numbers::pi;
namespace fs = std::filesystem;

namespace {

const Material kAluminium = test::isotropic(7.0e10, 0.3, 2700.0);
const Material kSteel = test::isotropic(2.0e11, 0.3, 7800.0);
const BeamSection kTube = test::tube(0.015, 0.02);

// A model directory of its own, removed at the end of the test.
class ModelFiles {
 public:
  ModelFiles() {
    std::random_device rd;
    dir_ = fs::temp_directory_path() / ("flapsim-classical-" + std::to_string(rd()) + std::to_string(rd()));
    fs::create_directories(dir_);
  }
  ~ModelFiles() { fs::remove_all(dir_); }
  void write(const std::string& name, const std::string& text) const { std::ofstream(dir_ / name) << text; }
  WingModel load() const { return load_wing_model(dir_ / "model.toml"); }

 private:
  fs::path dir_;
};

std::string num(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

std::string material_toml(const Material& m) {
  return "[metal]\nE1_Pa = " + num(m.E1) + "\nE2_Pa = " + num(m.E2) + "\nnu12 = " + num(m.nu12) + "\nG12_Pa = " +
         num(m.G12) + "\ndensity_kg_m3 = " + num(m.density) + "\n";
}

// Square plate a x a of n x n quads, every edge node clamped, skin only: no beam section, no outline.
WingModel square_plate_from_files(const ModelFiles& files, int n, double a, double h, const Material& m) {
  files.write("model.toml",
              "name = \"clamped plate\"\nnodes = \"nodes.csv\"\nelements = \"elements.csv\"\n"
              "sections = \"sections.toml\"\nmaterials = \"materials.toml\"\nskin = \"plate\"\n");
  files.write("materials.toml", material_toml(m));
  files.write("sections.toml", "[skin.sheet]\nmaterial = \"metal\"\nthickness_root_m = " + num(h) +
                                   "\nthickness_tip_m = " + num(h) + "\n");
  std::string nodes = "id,x_m,y_m,clamped\n", elements = "id,shape,n1,n2,n3,n4,section\n";
  auto id = [n](int i, int j) { return j * (n + 1) + i + 1; };
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      nodes += std::to_string(id(i, j)) + "," + num(a * i / n) + "," + num(a * j / n) + "," +
               (i == 0 || j == 0 || i == n || j == n ? "1" : "0") + "\n";
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      elements += std::to_string(j * n + i + 1) + ",quad," + std::to_string(id(i, j)) + "," + std::to_string(id(i + 1, j)) +
                  "," + std::to_string(id(i + 1, j + 1)) + "," + std::to_string(id(i, j + 1)) + ",sheet\n";
  files.write("nodes.csv", nodes);
  files.write("elements.csv", elements);
  return files.load();
}

// Cantilever along y of n tube elements from a root node clamped (or, with `spring`, on a root spring):
// veins only, no skin section, no outline.
WingModel cantilever_from_files(const ModelFiles& files, int n, double L, std::optional<double> spring) {
  files.write("model.toml",
              "name = \"cantilever\"\nnodes = \"nodes.csv\"\nelements = \"elements.csv\"\n"
              "sections = \"sections.toml\"\nmaterials = \"materials.toml\"\n");
  files.write("materials.toml", material_toml(kSteel));
  files.write("sections.toml", "[beam.tube]\nmaterial = \"metal\"\nvein_type = 2\ninner_radius_m = 0.015\n"
                               "outer_radius_m = 0.02\n");
  std::string nodes = "id,x_m,y_m,clamped,root_spring_N_m_per_rad\n", elements = "id,shape,n1,n2,n3,n4,section\n";
  for (int k = 0; k <= n; ++k)
    nodes += std::to_string(k + 1) + ",0," + num(L * k / n) + "," + (k == 0 ? "1," : "0,") +
             (k == 0 && spring ? num(*spring) : "") + "\n";
  for (int k = 0; k < n; ++k)
    elements += std::to_string(k + 1) + ",beam," + std::to_string(k + 1) + "," + std::to_string(k + 2) + ",,,tube\n";
  files.write("nodes.csv", nodes);
  files.write("elements.csv", elements);
  return files.load();
}

StructureOptions unit_factor() {
  StructureOptions o;
  o.stiffness_factor = 1.0;
  return o;
}

// Root of 1 + cos b cosh b - (b / kappa)(sin b cosh b - cos b sinh b) in (lo, hi) by bisection.
double spring_root_beta(double kappa, double lo, double hi) {
  auto f = [kappa](double b) {
    return 1 + std::cos(b) * std::cosh(b) - b / kappa * (std::sin(b) * std::cosh(b) - std::cos(b) * std::sinh(b));
  };
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    (f(lo) * f(mid) <= 0 ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

// Square plate a x a clamped on all four edges, skin only (every free node on no vein), read from files
// that name the plate skin: omega a^2 sqrt(rho h / D) = 35.99, 73.41 (the (1,2), (2,1) pair) and 108.27
// (Leissa, Vibration of Plates, NASA SP-160, 1969, clamped square plate). 24 x 24 quads of DKT-split
// plates, converging from above; tolerance 1 % (observed +0.20, +0.59, +0.59, +0.85 %).
TEST(StructureClassical, ClampedSquarePlateOfSkinOnlyFromFiles) {
  const double a = 1.0, h = 0.01;
  const ModelFiles files;
  const WingModel wing = square_plate_from_files(files, 24, a, h, kAluminium);
  EXPECT_FALSE(wing.planform.has_value());
  EXPECT_EQ(wing.span(), a);
  const FeModel fe = assemble_fe_model(wing, unit_factor());
  const auto modes = modal_analysis(fe, {.modes = 4});
  const double D = kAluminium.E1 * h * h * h / (12 * (1 - 0.3 * 0.3));
  const double scale = std::sqrt(D / (kAluminium.density * h)) / (a * a) / (2 * pi);
  const double lambda[] = {35.99, 73.41, 73.41, 108.27};
  for (int k = 0; k < 4; ++k)
    EXPECT_NEAR(modes[k].frequency_hz, lambda[k] * scale, 0.01 * lambda[k] * scale) << "mode " << k + 1;
}

// Cantilever of 20 beam elements, no skin, read from files: omega_n = (beta_n L)^2 sqrt(EI / (rho A L^4)),
// beta_n L = 1.875104, 4.694091, 7.854757 (the roots of 1 + cos b cosh b = 0; Blevins, Formulas for Natural
// Frequency and Mode Shape, 1979). Tolerance 0.1 % (observed below 2e-5).
TEST(StructureClassical, CantileverOfVeinsOnlyFromFiles) {
  const double L = 1.0;
  const ModelFiles files;
  const auto modes = modal_analysis(assemble_fe_model(cantilever_from_files(files, 20, L, std::nullopt), unit_factor()),
                                    {.modes = 3});
  const double scale = std::sqrt(kSteel.E1 * kTube.I_bend / (kSteel.density * kTube.area * std::pow(L, 4))) / (2 * pi);
  const double beta_l[] = {1.875104, 4.694091, 7.854757};
  for (int n = 0; n < 3; ++n)
    EXPECT_NEAR(modes[n].frequency_hz, beta_l[n] * beta_l[n] * scale, 1e-3 * beta_l[n] * beta_l[n] * scale);
}

// The same cantilever on a root spring k (the nodes file's root_spring_N_m_per_rad) instead of a clamp.
// With w(0) = 0, EI w''(0) = k w'(0) and a free tip, the Euler-Bernoulli frequency equation is 1 + cos b cosh b = (b / kappa)(sin b cosh b - cos b sinh b),
// b = beta L, kappa = k L / EI (it tends to the clamped-free equation as kappa -> infinity and to the
// pinned-free tan b = tanh b as kappa -> 0). Roots by bisection; tolerance 0.1 % (observed below 2e-6).
TEST(StructureClassical, CantileverOnARootSpring) {
  const double L = 1.0, EI = kSteel.E1 * kTube.I_bend;
  for (double kappa : {0.5, 5.0, 50.0}) {
    const ModelFiles files;
    const WingModel wing = cantilever_from_files(files, 20, L, kappa * EI / L);
    ASSERT_EQ(wing.nodes[0].root_spring, kappa * EI / L);
    const auto modes = modal_analysis(assemble_fe_model(wing, unit_factor()), {.modes = 2});
    const double scale = std::sqrt(EI / (kSteel.density * kTube.area * std::pow(L, 4))) / (2 * pi);
    const double b1 = spring_root_beta(kappa, 0.1, 1.8751), b2 = spring_root_beta(kappa, 3.9266, 4.6941);
    EXPECT_NEAR(modes[0].frequency_hz, b1 * b1 * scale, 1e-3 * b1 * b1 * scale) << "kappa " << kappa;
    EXPECT_NEAR(modes[1].frequency_hz, b2 * b2 * scale, 1e-3 * b2 * b2 * scale) << "kappa " << kappa;
  }
}
