#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <unistd.h>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>

#include "figure/builders.hpp"
#include "render/cairo_renderer.hpp"
#include "render/pdf_document.hpp"

namespace whirl {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  fs::path dir = fs::temp_directory_path() / ("whirl-render-test-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

bool have(const char* tool) {
  return std::system((std::string("command -v ") + tool + " >/dev/null 2>&1").c_str()) == 0;
}

std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

Figure spectrum_with_labels() {
  SpectrumInput in{.controller = "pd", .omega = 0.55};
  for (int i = 0; i <= 300; ++i) in.frequency.push_back(3.0 * i / 300), in.power_db.push_back(-80);
  in.peaks = {{0.55, -5, "Ω"}, {0.22, -30, "2Ω/5"}};
  return spectrum_figure(in);
}

TEST(RenderSvg, IsWellFormedXml) {
  if (!have("xmllint")) GTEST_SKIP() << "xmllint (libxml2-utils) not installed";
  fs::path p = scratch("spectrum.svg");
  save_figure(spectrum_with_labels(), p);
  EXPECT_EQ(std::system(("xmllint --noout " + p.string()).c_str()), 0);
}

TEST(RenderSvg, CarriesLabelsAsText) {
  std::string svg = render_svg(spectrum_with_labels());
  EXPECT_NE(svg.find("<text"), std::string::npos);
  EXPECT_NE(svg.find(">Ω<"), std::string::npos);
  EXPECT_NE(svg.find(">2Ω/5<"), std::string::npos);
  EXPECT_NE(svg.find(">power (dB)<"), std::string::npos);
  EXPECT_NE(svg.find("font-family=\"DejaVu Sans"), std::string::npos);
  // ω/ω_n: the subscript is its own smaller tspan.
  std::smatch m;
  ASSERT_TRUE(std::regex_search(svg, m, std::regex(R"re(>ω/ω</tspan><tspan x="[-0-9.]+" y="([-0-9.]+)" font-size="([0-9.]+)">n<)re")));
  EXPECT_GT(std::stod(m[1]), 0) << "lowered";
  EXPECT_LT(std::stod(m[2]), 10) << "smaller than the 10 pt label";
}

TEST(RenderSvg, DenseLayersAreEmbeddedImages) {
  BifurcationInput in{.controller = "pd"};
  for (int i = 0; i < 20000; ++i)
    in.omega.push_back(0.2 + (i % 200) * 0.005), in.value.push_back(std::sin(i)), in.response_class.push_back("chaotic");
  std::string svg = render_svg(bifurcation_figure(in));
  EXPECT_NE(svg.find("<image"), std::string::npos);
  EXPECT_LT(svg.size(), 3'000'000u);
  EXPECT_NE(svg.find(">chaotic<"), std::string::npos);
}

int count_pages(const std::string& pdf) {
  int n = 0;
  for (std::size_t pos = 0; (pos = pdf.find("/Type /Page", pos)) != std::string::npos; pos += 11)
    if (pdf.compare(pos, 12, "/Type /Pages") != 0) ++n;
  return n;
}

TEST(RenderPdf, DocumentHasOnePagePerFigurePlusTitle) {
  fs::path p = scratch("handout.pdf");
  {
    PdfDocument doc(p);
    doc.add_title_page({.title = "whirl report", .subtitle = "paper", .table = {{"controller", "onset"}, {"PD", "0.42"}}});
    doc.add_page(spectrum_with_labels());
    doc.add_page(spectrum_with_labels());
    doc.add_png_page(render_png(spectrum_with_labels(), 72), 480, 320);
    EXPECT_EQ(doc.page_count(), 4);
    doc.close();
  }
  std::string pdf = read_all(p);
  ASSERT_EQ(pdf.rfind("%PDF", 0), 0u);
  EXPECT_EQ(count_pages(pdf), 4);
  EXPECT_NE(pdf.find("/FontFile"), std::string::npos) << "fonts embedded";
  if (have("pdfinfo")) {
    std::string cmd = "pdfinfo " + p.string() + " | grep -q '^Pages: *4$'";
    EXPECT_EQ(std::system(cmd.c_str()), 0);
  }
}

TEST(RenderPdf, SingleFigureToMemory) {
  std::string pdf = render_pdf(spectrum_with_labels());
  EXPECT_EQ(pdf.rfind("%PDF", 0), 0u);
  EXPECT_EQ(count_pages(pdf), 1);
}

TEST(RenderFiles, UnknownExtensionIsAnError) {
  EXPECT_THROW(save_figure(spectrum_with_labels(), scratch("x.gif")), std::runtime_error);
  EXPECT_THROW(save_figure(spectrum_with_labels(), "/nonexistent-dir/x.png"), std::runtime_error);
}

}  // namespace
}  // namespace whirl
