// The report's figure files: a 2D figure rendered in the study's formats (figures/<id>.svg|png|pdf) with the
// series it plots (data/<id>.csv), or a 3D scene as a PNG; each kept as a ReportFigure for the page and the
// handout.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "figure/figure.hpp"
#include "figure/scene3d.hpp"
#include "render/cairo_renderer.hpp"
#include "render/renderer3d.hpp"
#include "study/study.hpp"

namespace whirl {

struct ReportFigure {            // filled by report/figure_writer.cpp
  std::string id;                // file stem: "pd-bifurcation-x", "tvs-orbit-0.55", "compare-regimes"
  std::string section;           // a controller name, or "compare"
  std::optional<double> omega;   // the detail speed, if any
  std::string caption;           // what is plotted, at which parameters
  std::string svg;               // inline markup for the page (2D figures)
  std::string png;               // PNG bytes (3D figures; also 2D when PNG is a requested format)
  std::string csv;               // the plotted series
  std::optional<Figure> figure;  // the 2D description (for the handout's vector pages)
  bool handout = false;          // a key figure: a candidate for the handout
  std::string number;            // "R1", "R2", …: in page order, never to be confused with the paper's
};

struct MissingFigure {
  std::string file;    // e.g. "pd-cascade.png"
  std::string reason;  // why it could not be drawn (no OSMesa context, …)
};

struct FigureSet {
  std::vector<ReportFigure> figures;  // report order
  std::vector<MissingFigure> missing;
  std::vector<std::string> notes;  // e.g. "PD at Ω = 0.55 struck the stator: no steady orbit to draw"
};

// Where a report's figures go and how they are drawn: the study's preset, font, size, resolution and formats.
class FigureWriter {
 public:
  // Creates out/figures and out/data.
  FigureWriter(const Study& study, const std::filesystem::path& out);
  Preset preset() const { return preset_; }
  const RenderOptions& options() const { return options_; }

  // Render a 2D figure in the requested formats, keep its SVG for the page and its series as CSV (`csv`, or the
  // figure's own series when none is given). Throws std::runtime_error if a file cannot be written.
  void add(FigureSet& set, Figure fig, std::string id, std::string section, std::optional<double> omega,
           std::string caption, bool handout, std::optional<std::string> csv = std::nullopt) const;

  // Render a 3D scene as a PNG; a scene the renderer cannot draw is listed in set.missing with the reason.
  void add_scene(FigureSet& set, const Scene3D& scene, Renderer3D& renderer, std::string id, std::string section,
                 std::optional<double> omega, std::string caption, bool handout) const;

 private:
  const Study& study_;
  std::filesystem::path out_;
  Preset preset_ = Preset::screen;
  RenderOptions options_;
};

}  // namespace whirl
