// write_plot's files: a PNG that decodes at the requested size with the pixels of plot_image, an SVG
// that parses as XML (libxml2) with its size in points and the figure's words, a PDF from %PDF to %%EOF
// with its title; each the same bytes every time; an unwritable path or an unknown format refused.
#include <gtest/gtest.h>
#include <libxml/parser.h>
#include <libxml/tree.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "core/common/errors.hpp"
#include "render/plot/plot_output.hpp"
#include "tests/plot/png_file.hpp"
#include "tests/support/plot_figures.hpp"

namespace fs = std::filesystem;
using namespace flapsim;
using namespace flapsim::plot;
using flapsim::test_support::roots_test_figure;
using flapsim::test_support::synthetic_forces_figure;

namespace {

class PlotFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device rd;
    dir_ = fs::temp_directory_path() / ("flapsim-plot-files-" + std::to_string(rd()) + std::to_string(rd()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path file(const std::string& name) const { return dir_ / name; }

 private:
  fs::path dir_;
};

std::string contents(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The text of the first element named `name` under `node`, depth first; empty if there is none.
std::string element_text(xmlNode* node, const char* name) {
  for (xmlNode* n = node; n; n = n->next) {
    if (n->type == XML_ELEMENT_NODE && xmlStrEqual(n->name, BAD_CAST name)) {
      xmlChar* text = xmlNodeGetContent(n);
      const std::string s(reinterpret_cast<const char*>(text));
      xmlFree(text);
      return s;
    }
    if (const std::string inner = element_text(n->children, name); !inner.empty()) return inner;
  }
  return "";
}

std::string attribute(xmlNode* node, const char* name) {
  xmlChar* value = xmlGetProp(node, BAD_CAST name);
  const std::string s = value ? reinterpret_cast<const char*>(value) : "";
  xmlFree(value);
  return s;
}

}  // namespace

TEST_F(PlotFiles, PngDecodesAtTheRequestedSizeWithThePixelsOfPlotImage) {
  for (const auto& [w, h] : {std::pair{640, 360}, std::pair{333, 201}}) {
    write_plot(roots_test_figure(), file("roots.png"), PlotFormat::Png, w, h);
    const auto png = test_support::read_opaque_png(file("roots.png"));
    ASSERT_TRUE(png.has_value());
    EXPECT_EQ(png->width, w);
    EXPECT_EQ(png->height, h);
    EXPECT_EQ(png->rgba, plot_image(roots_test_figure(), w, h).rgba);
  }
}

TEST_F(PlotFiles, SvgIsXmlInPointsWithTheFiguresWords) {
  write_plot(roots_test_figure(), file("roots.svg"), PlotFormat::Svg, 640, 360);
  const std::string svg = contents(file("roots.svg"));
  xmlDoc* doc = xmlReadMemory(svg.data(), static_cast<int>(svg.size()), "roots.svg", nullptr, XML_PARSE_NONET);
  ASSERT_NE(doc, nullptr) << "not well-formed XML";
  xmlNode* root = xmlDocGetRootElement(doc);
  EXPECT_TRUE(xmlStrEqual(root->name, BAD_CAST "svg"));
  EXPECT_EQ(attribute(root, "width"), "640pt");
  EXPECT_EQ(attribute(root, "height"), "360pt");
  EXPECT_EQ(element_text(root, "title"), roots_test_figure().title);
  const std::string desc = element_text(root, "desc");
  for (const char* words : {"angle (°)", "t/T   (t = 0: top of the downstroke; shaded: downstroke)", "φ (flap)",
                            "θ (pitch)", "ψ (lead-lag)", "\u2212" /* a negative tick label */})
    EXPECT_NE(desc.find(words), std::string::npos) << words;
  EXPECT_NE(svg.find("<path"), std::string::npos);  // it draws
  xmlFreeDoc(doc);
}

TEST_F(PlotFiles, PdfRunsFromItsHeaderToEndOfFileAndIsTitled) {
  write_plot(synthetic_forces_figure(), file("forces.pdf"), PlotFormat::Pdf, 640, 360);
  const std::string pdf = contents(file("forces.pdf"));
  EXPECT_EQ(pdf.rfind("%PDF-", 0), 0u);
  const std::size_t eof = pdf.rfind("%%EOF");
  ASSERT_NE(eof, std::string::npos);
  EXPECT_EQ(pdf.find_first_not_of("\r\n", eof + 5), std::string::npos) << "bytes after %%EOF";
  EXPECT_NE(pdf.find("/Title (Synthetic forces)"), std::string::npos);
  EXPECT_NE(pdf.find("/MediaBox [ 0 0 640 360 ]"), std::string::npos);
  EXPECT_EQ(pdf.find("/CreationDate"), std::string::npos);
}

// The same figure gives the same bytes, whatever was drawn before it in the process.
TEST_F(PlotFiles, EachFormatGivesTheSameBytesEveryTime) {
  for (PlotFormat format : {PlotFormat::Png, PlotFormat::Svg, PlotFormat::Pdf}) {
    const std::string name = std::string("forces.") + extension(format);
    write_plot(synthetic_forces_figure(), file("first." + name), format, 640, 360);
    write_plot(roots_test_figure(), file("other." + name), format, 480, 270);
    write_plot(synthetic_forces_figure(), file("second." + name), format, 640, 360);
    EXPECT_EQ(contents(file("first." + name)), contents(file("second." + name))) << name;
  }
}

TEST_F(PlotFiles, AnUnwritablePathOrAnUnknownFormatIsRefused) {
  for (PlotFormat format : {PlotFormat::Png, PlotFormat::Svg, PlotFormat::Pdf}) {
    const fs::path path = file("no-such-dir") / (std::string("roots.") + extension(format));
    try {
      write_plot(roots_test_figure(), path, format, 640, 360);
      ADD_FAILURE() << "no error for " << path;
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(path.string() + ": cannot write the ", 0), 0u) << e.what();
    }
  }
  EXPECT_EQ(parse_plot_format("svg", "--format"), PlotFormat::Svg);
  try {
    parse_plot_format("jpeg", "--format");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "--format: expected png, svg or pdf, got 'jpeg'");
  }
}
