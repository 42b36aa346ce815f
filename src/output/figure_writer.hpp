// The report's figure files: a 2D figure rendered in the study's formats (figures/<id>.svg|png|pdf) with the
// series it plots (data/<id>.csv), or a 3D scene as a PNG; each kept as a ReportFigure for the page and the
// handout.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "figure/figure.hpp"
#include "figure/naming.hpp"
#include "figure/scene3d.hpp"
#include "render/cairo_renderer.hpp"
#include "render/renderer3d.hpp"
#include "study/study.hpp"

namespace whirl {

// Where a report's figure goes: its id (its files' stem and its HTML anchor), its kind, the page's section and the
// detail speed it belongs to. Built by the functions below, so the id is always the one naming.hpp gives the kind.
struct FigurePlace {
  std::string id{};                  // "pd-bifurcation-x", "tvs-orbit-0.55", "compare-regimes", "tvs-map-P2"
  std::optional<FigureKind> kind{};  // none for a [[map]]'s chart, which is no figure kind
  FigureSection section = FigureSection::controller;
  std::string controller{};       // whose own section it is in (section controller only); else empty
  std::optional<double> omega{};  // the detail speed, if any
};
// A figure of `controller`'s own section: <controller>-<kind>[-<Ω>].
FigurePlace controller_place(const std::string& controller, FigureKind kind,
                             std::optional<double> omega = std::nullopt);
// A figure of the comparison: compare-<kind>.
FigurePlace compare_place(FigureKind kind);
// A figure of the run-up and drop section, of one controller's transients: <controller>-<kind>.
FigurePlace transient_place(const std::string& controller, FigureKind kind);
// A [[map]]'s chart, in the maps section: <controller>-map-<param>.
FigurePlace map_place(const std::string& controller, const std::string& param);

struct ReportFigure {                                 // filled by output/figure_writer.cpp
  std::string id;                                     // file stem: "pd-bifurcation-x", "tvs-orbit-0.55", …
  std::optional<FigureKind> kind;                     // none for a map
  FigureSection section = FigureSection::controller;  // the page's section
  std::string controller;                             // the controller of its own section; empty in a shared one
  std::optional<double> omega;                        // the detail speed, if any
  std::string caption;                                // what is plotted, at which parameters
  std::string svg;                                    // inline markup for the page (2D figures)
  std::string png;                                    // PNG bytes (3D figures; also 2D when PNG is a requested format)
  std::string csv;                                    // the plotted series
  std::optional<Figure> figure;                       // the 2D description (for the handout's vector pages)
  bool handout = false;                               // a key figure: a candidate for the handout
  std::string number;  // "R1", "R2", …: in page order, never to be confused with the paper's

  // In the controller `name`'s own section.
  bool filed_under(std::string_view name) const { return section == FigureSection::controller && controller == name; }
};

// Data files up to this size are embedded in the page as data: URIs; larger ones stay beside it in data/.
inline constexpr std::size_t max_embedded_csv = 256 << 10;

struct DataTable {        // a table of data/ that is no figure's series, as FigureWriter::render wrote it
  std::string file;       // "pd-sweep-up.csv"
  std::size_t bytes = 0;  // its size
  std::string text;       // its text when at most max_embedded_csv bytes (to embed), else empty
};

struct MissingFigure {
  std::string file;    // e.g. "pd-cascade.png"
  std::string reason;  // why it could not be drawn (no OSMesa context, …)
};

// One figure of the paper figure set (output/paper_figure_set.hpp): figures/paper/<stem>.pdf|png at the journal
// column's width, figures/paper/<stem>-page.pdf|png at the journal page's.
struct PaperSetFile {
  std::string paper;  // the paper's figure number as the study gives it: "3a–c", "4"
  std::string stem;   // "fig3a-pd-bifurcation-x"
  std::string id;     // the report's figure it is the journal counterpart of: "pd-bifurcation-x"
};

struct FigureSet {
  std::vector<ReportFigure> figures;  // report order
  std::vector<MissingFigure> missing;
  std::vector<std::string> notes;       // e.g. "PD at Ω = 0.55 struck the stator: no steady orbit to draw"
  std::vector<DataTable> tables;        // in the order they were added (FigureWriter::add_table)
  std::vector<PaperSetFile> paper_set;  // figures/paper/, when the study asks for it (figures.paper_set)

  const DataTable* find_table(const std::string& file) const;
};

// Where a report's figures go and how they are drawn: the study's preset, font, size, resolution and formats.
// Figures are described first (add, add_scene: appended to the set in report order) and drawn together by
// render(), on the study's threads; each figure writes only its own files and its own ReportFigure, so the
// bytes written never depend on the thread count.
class FigureWriter {
 public:
  // Creates out/figures and out/data. 3D scenes are drawn by `renderer`, which must outlive the writer.
  FigureWriter(const Study& study, const std::filesystem::path& out, Renderer3D& renderer);
  Preset preset() const { return preset_; }
  const RenderOptions& options() const { return options_; }

  // A 2D figure, to be rendered in the requested formats with its SVG kept for the page and its series as CSV
  // (`csv`, or the figure's own series when none is given).
  void add(FigureSet& set, Figure fig, FigurePlace place, std::string caption, bool handout,
           std::optional<std::string> csv = std::nullopt);

  // A 3D scene, to be rendered as a PNG; one the renderer cannot draw leaves the set's figures and is listed in
  // set.missing with the reason.
  void add_scene(FigureSet& set, Scene3D scene, FigurePlace place, std::string caption, bool handout);

  // A table of data/ that is no figure's series (a sweep's section points): `make` runs on a worker in render(),
  // which writes out/data/<file> and lists it in the set's tables. What it refers to must outlive render().
  void add_table(std::string file, std::function<std::string()> make);

  // Draw and write every figure added to `set` (and every table) since the last call, on up to `threads` workers.
  // Throws std::runtime_error if a file cannot be written.
  void render(FigureSet& set, int threads);

 private:
  struct Pending {                   // a figure described but not drawn yet
    std::size_t index = 0;           // its place in set.figures
    std::optional<std::string> csv;  // a 2D figure's own table, if given
    std::optional<Scene3D> scene;    // a 3D figure's scene
    std::string missing_reason;      // set by render() when the scene could not be drawn
  };
  void draw(ReportFigure& f, Pending& job) const;

  const Study& study_;
  std::filesystem::path out_;
  Renderer3D& renderer_;
  Preset preset_ = Preset::screen;
  RenderOptions options_;
  std::vector<Pending> pending_;
  std::vector<std::pair<std::string, std::function<std::string()>>> tables_;  // file name, its text
};

}  // namespace whirl
