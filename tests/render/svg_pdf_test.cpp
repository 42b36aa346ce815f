#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>

#include "figure/builders.hpp"
#include "render/cairo_renderer.hpp"
#include "render/output_file.hpp"
#include "render/pdf_document.hpp"
#include "sample_figures.hpp"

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
  SpectrumInput in{.controller = controller_look(0, "PD"), .omega = 0.55};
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
  EXPECT_NE(svg.find(">power (dB re g₀²)<"), std::string::npos);
  EXPECT_NE(svg.find("font-family=\"DejaVu Sans"), std::string::npos);
  // ω/ω_n: the subscript is its own smaller tspan.
  std::smatch m;
  ASSERT_TRUE(std::regex_search(
      svg, m, std::regex(R"re(>ω/ω</tspan><tspan x="[-0-9.]+" y="([-0-9.]+)" font-size="([0-9.]+)">n<)re")));
  EXPECT_GT(std::stod(m[1]), 0) << "lowered";
  EXPECT_LT(std::stod(m[2]), 10) << "smaller than the 10 pt label";
}

TEST(RenderSvg, DenseLayersAreEmbeddedImages) {
  BifurcationInput in{.controller = controller_look(0, "PD")};
  for (int i = 0; i < 20000; ++i)
    in.omega.push_back(0.2 + (i % 200) * 0.005), in.value.push_back(std::sin(i)),
        in.response_class.push_back(parse_response_class("chaotic"));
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
    doc.add_title_page(
        {.title = "whirl report", .subtitle = "paper", .table = {{"controller", "onset"}, {"PD", "0.42"}}});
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

// The MediaBox of a single-page PDF: [0 0 w h] in points.
std::pair<double, double> media_box(const std::string& pdf) {
  std::smatch m;
  if (!std::regex_search(pdf, m, std::regex(R"(/MediaBox\s*\[\s*0\s+0\s+([0-9.]+)\s+([0-9.]+)\s*\])"))) return {0, 0};
  return {std::stod(m[1]), std::stod(m[2])};
}

TEST(RenderJournal, PdfPageIsThePresetWidthExactly) {
  for (const auto& [preset, width] :
       {std::pair{Preset::journal_column, 252.0}, std::pair{Preset::journal_page, 515.52}})
    for (const auto& [kind, fig] : test::every_2d_figure(preset)) {
      const auto [w, h] = media_box(render_pdf(fig));
      EXPECT_NEAR(w, width, 0.01) << kind;
      EXPECT_NEAR(h, fig.height_pt, 0.01) << kind;
    }
}

TEST(RenderJournal, PdfEmbedsItsFonts) {
  const std::string pdf = render_pdf(test::every_2d_figure(Preset::journal_column)[0].second);
  EXPECT_NE(pdf.find("/FontFile"), std::string::npos) << "no embedded font program";
  if (!have("pdffonts")) return;
  const fs::path p = scratch("fonts.pdf");
  write_output_file(p, pdf);
  // pdffonts lists "emb" yes/no per font: every one must be embedded.
  EXPECT_EQ(std::system(("pdffonts " + p.string() +
                         " | tail -n +3 | awk '{ if ($(NF-4) != \"yes\") bad = 1 } END { exit bad }'")
                            .c_str()),
            0);
}

TEST(RenderJournal, CustomControllerLabelAppearsInTheSvgText) {
  for (const auto& [kind, fig] : test::every_2d_figure(Preset::screen, "Lee-gain PD")) {
    if (kind == "mathieu") continue;  // drawn for the second controller
    const std::string svg = render_svg(fig);
    EXPECT_NE(svg.find("Lee-gain PD"), std::string::npos) << kind;
  }
  // Journal figures have no titles, but legends and panel labels still name the controller.
  for (const auto& [kind, fig] : test::every_2d_figure(Preset::journal_column, "Lee-gain PD")) {
    if (kind == "compare-bifurcation-x" || kind == "contact" || kind == "multipliers" || kind == "regimes") {
      EXPECT_NE(render_svg(fig).find("Lee-gain PD"), std::string::npos) << kind;
    }
  }
}

TEST(RenderJournal, JournalFiguresHaveNoTitle) {
  for (Preset preset : {Preset::journal_column, Preset::journal_page})
    for (const auto& [kind, fig] : test::every_2d_figure(preset)) EXPECT_TRUE(fig.title.empty()) << kind;
}

}  // namespace
}  // namespace whirl
