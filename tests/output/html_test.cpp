#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "output/html.hpp"

namespace whirl {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kTemplates = fs::path(WHIRL_SOURCE_DIR) / "templates";

// A 1×1 transparent PNG.
const char* kPngDataUri =
    "data:image/"
    "png;base64,iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJAAAADUlEQVR42mNkYPhfDwAChwGA60e6kgAAAABJRU5ErkJggg==";

// Like Cairo's output: an XML declaration and ids (clip1, surface1) that every file repeats.
std::string tiny_svg() {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" width=\"40pt\" "
         "height=\"20pt\" viewBox=\"0 0 40 20\"><defs><clipPath id=\"clip1\"><rect width=\"40\" height=\"20\"/>"
         "</clipPath></defs><g id=\"surface1\" clip-path=\"url(#clip1)\"><path d=\"M0 10 L40 10\" stroke=\"black\"/>"
         "<use xlink:href=\"#clip1\"/></g></svg>\n";
}

json figure(const std::string& id, bool svg) {
  return {{"id", id},
          {"caption", "Bifurcation diagram of " + id},
          {"alt", "diagram " + id},
          {"svg", svg ? tiny_svg() : ""},
          {"png", svg ? "" : kPngDataUri},
          {"csv_href", "data:text/csv;base64,b21lZ2EseAowLjEsMC4yCg=="},
          {"csv_name", id + ".csv"},
          {"file", "figures/" + id + (svg ? ".svg" : ".png")}};
}

json sample_context() {
  json pd = {
      {"name", "pd"},
      {"label", "PD"},
      {"kind", "PD"},
      {"gains", "p = 1.255, d = 0.045"},
      {"calibrated", true},
      {"onset_text", "Period-1 is lost at Ω = 0.4250 sweeping up."},
      {"figures", {figure("pd-bifurcation-x", true), figure("pd-cascade", false)}},
      {"details",
       {{{"omega", "0.55"},
         {"class", "struck-stator"},
         {"evidence", "the rotor reaches the pole face"},
         {"figures", {figure("pd-orbit-0.55", true)}}}}},
      {"mathieu", nullptr},
      {"bifurcations", {{{"omega", "0.4250"}, {"type", "Neimark–Sacker"}, {"note", "a pair leaves the unit circle"}}}}};
  json tvs = {
      {"name", "tvs"},
      {"label", "TVS"},
      {"kind", "TVS"},
      {"gains", "P1 = 1.6, P2 = 0.3, d = 0.045"},
      {"calibrated", false},
      {"onset_text", "Period-1 is lost at Ω = 0.7280."},
      {"figures", {figure("tvs-mathieu", true)}},
      {"details", json::array()},
      {"mathieu", {{"verdict", "stable over the sweep"}, {"max_multiplier", "0.971"}, {"unstable_ranges", "none"}}},
      {"bifurcations", json::array()}};
  return {
      {"title", "PD against TVS"},
      {"description", "The paper's study at full resolution."},
      {"study_name", "paper"},
      {"generated", "2024-05-01"},
      {"summary",
       {{"rows",
         {{{"label", "PD"},
           {"name", "pd"},
           {"onset_up", "0.4250"},
           {"onset_down", "0.4250"},
           {"paper_onset", "0.42"},
           {"difference", "+0.0050"},
           {"class_after", "quasi-periodic"}},
          {{"label", "TVS"},
           {"name", "tvs"},
           {"onset_up", "0.7280"},
           {"onset_down", "—"},
           {"paper_onset", "0.70"},
           {"difference", "+0.0280"},
           {"class_after", "period-2"}}}},
        {"delay", {{"ours", "0.303"}, {"paper", "0.28"}, {"difference", "+0.023"}}},
        {"sentences", {"TVS delays the onset by 0.303 (paper: 0.28)."}},
        {"mean_gain", "The higher mean gain alone (pd-mean) explains 84% of the delay; the modulation adds 16%."}}},
      {"claims",
       {{{"controller", "PD"},
         {"claim", "period-2 for 0.42 < Ω < 0.46"},
         {"source", "Fig. 3"},
         {"verdict", "not found"},
         {"verdict_class", "not-found"},
         {"found", "quasi-periodic over 0.425–0.473"}}}},
      {"controllers", {pd, tvs}},
      {"comparison",
       {{"figures", {figure("compare-bifurcation-x", true)}},
        {"intervals",
         {{{"controller", "PD"}, {"direction", "up"}, {"from", "0.100"}, {"to", "0.423"}, {"class", "period-1"}}}}}},
      {"missing_3d", json::array()},
      {"notes", {"PD at Ω = 0.60: struck-stator; no steady orbit to draw."}},
      {"parameters",
       {{{"symbol", "U"}, {"key", "model.U"}, {"value", "0.2"}, {"source", "paper"}},
        {{"symbol", "p"}, {"key", "controller.pd.p"}, {"value", "1.255"}, {"source", "calibrated (ours)"}}}},
      {"solver", {{{"name", "method"}, {"value", "dopri5"}}}},
      {"events",
       {{{"controller", "PD"},
         {"direction", "up"},
         {"speeds", "1000"},
         {"steps", "12345"},
         {"rhs", "74070"},
         {"events", "311"},
         {"seconds", "10.0"}}}},
      {"study_text", "title = \"PD against TVS\"\n[model]\nU = 0.2\n"},
      {"overrides", {"model.U=0.25"}},
      {"provenance", {{{"name", "whirl version"}, {"value", "0.1.0"}}}},
      {"downloads", {{{"name", "summary.json"}, {"href", "data:application/json;base64,e30="}, {"size", "12 kB"}}}}};
}

std::size_t count(const std::string& haystack, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t pos = haystack.find(needle); pos != std::string::npos; pos = haystack.find(needle, pos + 1)) ++n;
  return n;
}

// A copy of the real templates in a scratch directory, to break one file at a time.
struct ScratchTemplates {
  fs::path dir = fs::temp_directory_path() / ("whirl-html-test-" + std::to_string(::getpid()) + "-" +
                                              ::testing::UnitTest::GetInstance()->current_test_info()->name());
  ScratchTemplates() {
    fs::remove_all(dir);
    fs::copy(kTemplates, dir, fs::copy_options::recursive);
  }
  ~ScratchTemplates() { fs::remove_all(dir); }
  void write(const fs::path& rel, const std::string& text) const { std::ofstream(dir / rel, std::ios::binary) << text; }
};

std::string error_of(const json& context, const fs::path& dir) {
  try {
    render_report_html(context, dir);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(RenderReportHtml, ShowsTitleSummaryRowsAndEverySection) {
  const std::string html = render_report_html(sample_context(), kTemplates);
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u) << html.substr(0, 200);
  EXPECT_NE(html.find("<title>PD against TVS</title>"), std::string::npos);
  EXPECT_NE(html.find("<h1>PD against TVS</h1>"), std::string::npos);
  EXPECT_NE(html.find(">0.4250</td>"), std::string::npos);
  EXPECT_NE(html.find(">+0.0280</td>"), std::string::npos);
  EXPECT_NE(html.find(">0.303</dd>"), std::string::npos);
  EXPECT_NE(html.find("explains 84% of the delay"), std::string::npos);
  EXPECT_NE(html.find("badge badge-not-found\">not found<"), std::string::npos);
  for (const char* anchor :
       {"summary", "onsets", "claims", "controllers", "controller-pd", "controller-tvs", "comparison", "mathieu",
        "bifurcations", "parameters", "solver", "study-file", "provenance", "downloads"}) {
    EXPECT_EQ(count(html, std::string("id=\"") + anchor + "\""), 1u) << anchor;
    EXPECT_NE(html.find(std::string("href=\"#") + anchor + "\""), std::string::npos) << "contents link to " << anchor;
  }
  EXPECT_EQ(html.find("id=\"missing-3d\""), std::string::npos) << "no notice when every 3D figure was drawn";
  EXPECT_NE(html.find("<li>PD at Ω = 0.60: struck-stator; no steady orbit to draw.</li>"), std::string::npos);
  EXPECT_NE(html.find("<style>"), std::string::npos);
  EXPECT_NE(html.find(".badge-reproduced"), std::string::npos) << "report.css is inlined";
  EXPECT_EQ(html.find("<script"), std::string::npos);
}

TEST(RenderReportHtml, NumbersFiguresInDocumentOrder) {
  const std::string html = render_report_html(sample_context(), kTemplates);
  const std::regex caption(R"re(Figure ([0-9]+)\.</span> Bifurcation diagram of ([a-z0-9.-]+))re");
  std::vector<std::string> order;
  int expected = 1;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), caption); it != std::sregex_iterator();
       ++it, ++expected) {
    EXPECT_EQ(std::stoi((*it)[1]), expected);
    order.push_back((*it)[2]);
  }
  // The comparison comes first on the page, then each controller.
  EXPECT_EQ(order, (std::vector<std::string>{"compare-bifurcation-x", "pd-bifurcation-x", "pd-cascade", "pd-orbit-0.55",
                                             "tvs-mathieu"}));
}

TEST(RenderReportHtml, InlinesSvgRawWithItsIdsScopedPerFigure) {
  const std::string html = render_report_html(sample_context(), kTemplates);
  EXPECT_EQ(count(html, "<svg "), 4u);
  EXPECT_EQ(html.find("<?xml"), std::string::npos);
  EXPECT_EQ(html.find("id=\"clip1\""), std::string::npos) << "Cairo's ids would collide between figures";
  EXPECT_NE(html.find("<clipPath id=\"f1-clip1\">"), std::string::npos);
  EXPECT_NE(html.find("clip-path=\"url(#f1-clip1)\""), std::string::npos);
  EXPECT_NE(html.find("xlink:href=\"#f1-clip1\""), std::string::npos);
  EXPECT_NE(html.find("<clipPath id=\"f4-clip1\">"), std::string::npos);
  EXPECT_NE(html.find("<svg role=\"img\" aria-label=\"diagram pd-bifurcation-x\""), std::string::npos);
  EXPECT_NE(
      html.find(std::string("<img class=\"figure-media\" src=\"") + kPngDataUri + "\" alt=\"diagram pd-cascade\">"),
      std::string::npos);
}

TEST(RenderReportHtml, EscapesEveryValue) {
  const std::string evil = "<script>alert(1)</script> & \"quotes\"";
  const std::string escaped = "&lt;script&gt;alert(1)&lt;/script&gt; &amp; &quot;quotes&quot;";
  json ctx = sample_context();
  ctx["title"] = evil;
  ctx["claims"][0]["claim"] = evil;
  ctx["study_text"] = evil;
  ctx["controllers"][0]["name"] = "pd\" onmouseover=\"x";
  ctx["summary"]["sentences"].push_back(evil);
  const std::string html = render_report_html(ctx, kTemplates);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("onmouseover=\""), std::string::npos);
  EXPECT_EQ(count(html, "<title>" + escaped + "</title>"), 1u);
  EXPECT_EQ(count(html, "<h1>" + escaped + "</h1>"), 1u);
  EXPECT_EQ(count(html, "<td>" + escaped + "</td>"), 1u) << "the claim";
  EXPECT_EQ(count(html, "<li>" + escaped + "</li>"), 1u) << "the sentence";
  EXPECT_EQ(count(html, "<code>" + escaped + "</code></pre>"), 1u) << "the study file";
}

TEST(RenderReportHtml, ShowsMissing3dFiguresAsANotice) {
  json ctx = sample_context();
  ctx["missing_3d"] = {{{"figure", "pd-cascade.png"}, {"reason", "OSMesa could not create a context"}}};
  const std::string html = render_report_html(ctx, kTemplates);
  EXPECT_NE(html.find("id=\"missing-3d\""), std::string::npos);
  EXPECT_NE(html.find("href=\"#missing-3d\""), std::string::npos);
  EXPECT_NE(html.find("<code>pd-cascade.png</code>: OSMesa could not create a context"), std::string::npos);
}

TEST(RenderReportHtml, ConvertsJsonScalars) {
  json ctx = sample_context();
  ctx["parameters"] = {{{"symbol", "Kc"}, {"key", "model.Kc"}, {"value", 25}, {"source", "paper"}},
                       {{"symbol", "mu"}, {"key", "model.mu"}, {"value", 0.1}, {"source", "whirl default"}},
                       {{"symbol", "W"}, {"key", "model.W"}, {"value", nullptr}, {"source", "calibrated (ours)"}}};
  ctx["summary"]["delay"] = nullptr;
  ctx["summary"]["mean_gain"] = nullptr;
  const std::string html = render_report_html(ctx, kTemplates);
  EXPECT_NE(html.find("<td class=\"num\">25</td>"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"num\">0.1</td>"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"num\"></td>"), std::string::npos) << "null renders as nothing";
  EXPECT_NE(html.find("source source-default\">whirl default<"), std::string::npos);
  EXPECT_NE(html.find("source source-ours\">calibrated (ours)<"), std::string::npos);
  EXPECT_EQ(html.find("class=\"delay\""), std::string::npos) << "null delay: no delay box";
  EXPECT_EQ(html.find("class=\"mean-gain\""), std::string::npos);
}

TEST(RenderReportHtml, IsByteIdenticalWhenRenderedTwice) {
  EXPECT_EQ(render_report_html(sample_context(), kTemplates), render_report_html(sample_context(), kTemplates));
}

TEST(RenderReportHtml, MissingTemplateNamesTheFile) {
  ScratchTemplates t;
  fs::remove(t.dir / "report.html.mustache");
  EXPECT_NE(error_of(sample_context(), t.dir).find((t.dir / "report.html.mustache").string()), std::string::npos);
}

TEST(RenderReportHtml, MissingStylesheetNamesTheFile) {
  ScratchTemplates t;
  fs::remove(t.dir / "report.css");
  EXPECT_NE(error_of(sample_context(), t.dir).find((t.dir / "report.css").string()), std::string::npos);
}

TEST(RenderReportHtml, UnclosedSectionNamesTheFileAndLine) {
  ScratchTemplates t;
  t.write("partials/figure.mustache", "<figure>\n  {{#svg}}{{{svg}}}\n</figure>\n");
  const std::string error = error_of(sample_context(), t.dir);
  EXPECT_NE(error.find((t.dir / "partials" / "figure.mustache").string() + ":2:3:"), std::string::npos) << error;
  EXPECT_NE(error.find("Unclosed section \"svg\""), std::string::npos) << error;
}

TEST(RenderReportHtml, UnknownPartialNamesTheFile) {
  ScratchTemplates t;
  t.write("report.html.mustache", "<p>{{title}}</p>\n{{> partials/no-such-thing}}\n");
  const std::string error = error_of(sample_context(), t.dir);
  EXPECT_NE(error.find((t.dir / "report.html.mustache").string() + ":2:1:"), std::string::npos) << error;
  EXPECT_NE(error.find("no-such-thing.mustache"), std::string::npos) << error;
}

TEST(RenderReportHtml, RejectsTheReservedPartialKeys) {
  json ctx = sample_context();
  ctx["controllers"][0]["partials/figure"] = "{{title}}";
  EXPECT_NE(error_of(ctx, kTemplates).find("reserved"), std::string::npos);
}

TEST(ExternalReferences, RenderedPageHasNone) {
  const std::string html = render_report_html(sample_context(), kTemplates);
  EXPECT_EQ(external_references(html), std::vector<std::string>{});
}

TEST(ExternalReferences, FindsPlantedReferences) {
  const std::string html = render_report_html(sample_context(), kTemplates);
  const std::string planted =
      "<img src=\"http://x\">\n<link rel=\"stylesheet\" href=\"//cdn\">\n"
      "<style>body { background: url(https://example.org/bg.png) } @import 'http://y/a.css';</style>\n"
      "<IMG SRC='figures/a.png' alt=\"a\">\n<img alt=\"none\">\n"
      "<p data-src=\"http://not-a-resource\">see https://doi.org/10.1 in text</p>\n";
  std::string page = html;
  page.insert(page.find("</main>"), planted);
  EXPECT_EQ(external_references(page),
            (std::vector<std::string>{"http://x", "//cdn", "https://example.org/bg.png", "http://y/a.css",
                                      "figures/a.png", "<img> without src"}));
}

TEST(ExternalReferences, ATemplateThatRefersOutsideThePageIsATemplateError) {
  ScratchTemplates t;
  t.write("report.css", "@import 'https://cdn.example/site.css';\nbody { margin: 0 }\n");
  try {
    render_report_html(sample_context(), t.dir);
    FAIL() << "a stylesheet importing from the network must be refused";
  } catch (const TemplateError& e) {
    const std::string error = e.what();
    EXPECT_NE(error.find((t.dir / "report.html.mustache").string()), std::string::npos) << error;
    EXPECT_NE(error.find("https://cdn.example/site.css"), std::string::npos) << error;
  }
}

TEST(ExternalReferences, AcceptsDataUrisAndAnchors) {
  EXPECT_EQ(external_references("<img src=\"data:image/png;base64,AAAA\"><a href=\"#x\">x</a>"
                                "<div style=\"background:url('data:image/png;base64,AA')\"></div>"
                                "<svg xmlns=\"http://www.w3.org/2000/svg\"><use xlink:href=\"#g\"/></svg>"),
            std::vector<std::string>{});
}

}  // namespace
}  // namespace whirl
