#include "report/figure_writer.hpp"

#include <algorithm>

#include "base/check.hpp"
#include "figure/figure_csv.hpp"
#include "render/output_file.hpp"

namespace whirl {

FigureWriter::FigureWriter(const Study& study, const std::filesystem::path& out) : study_(study), out_(out) {
  std::filesystem::create_directories(out / "figures");
  std::filesystem::create_directories(out / "data");
  const std::optional<Preset> preset = preset_from_name(study.figures.preset);
  WHIRL_ASSERT(preset, "figures.preset is one of the names the study loader admits");
  preset_ = *preset;
  // Journals ask for rasters of at least 300 dpi; a study's finer resolution is kept.
  options_.dpi = is_journal(preset_) ? std::max<double>(study.figures.dpi, journal_min_dpi) : study.figures.dpi;
}

void FigureWriter::add(FigureSet& set, Figure fig, std::string id, std::string section, std::optional<double> omega,
                       std::string caption, bool handout, std::optional<std::string> csv) const {
  fig.style.font_family = study_.figures.font;
  // A study's own size applies to single-panel figures; stacked comparisons keep their proportions.
  if (study_.figures.width_pt > 0 && fig.rows * fig.cols == 1) {
    fig.width_pt = study_.figures.width_pt;
    fig.height_pt = study_.figures.height_pt;
  }
  ReportFigure f;
  f.id = std::move(id);
  f.section = std::move(section);
  f.omega = omega;
  f.caption = std::move(caption);
  f.svg = render_svg(fig, options_);
  f.csv = csv ? *csv : figure_csv(fig, {"figure " + f.id + ": " + f.caption});
  if (study_.figures.wants_format("svg")) write_output_file(out_ / "figures" / (f.id + ".svg"), f.svg);
  if (study_.figures.wants_format("png"))
    write_output_file(out_ / "figures" / (f.id + ".png"), render_png(fig, options_));
  if (study_.figures.wants_format("pdf"))
    write_output_file(out_ / "figures" / (f.id + ".pdf"), render_pdf(fig, options_));
  write_output_file(out_ / "data" / (f.id + ".csv"), f.csv);
  f.figure = std::move(fig);
  f.handout = handout;
  set.figures.push_back(std::move(f));
}

void FigureWriter::add_scene(FigureSet& set, const Scene3D& scene, Renderer3D& renderer, std::string id,
                             std::string section, std::optional<double> omega, std::string caption,
                             bool handout) const {
  const ScenePng png = render_scene_png(scene, renderer, options_.dpi);
  if (!png.ok()) {
    set.missing.push_back({id + ".png", png.reason});
    return;
  }
  ReportFigure f;
  f.id = std::move(id);
  f.section = std::move(section);
  f.omega = omega;
  f.caption = std::move(caption);
  f.png = png.png;
  write_output_file(out_ / "figures" / (f.id + ".png"), f.png);
  f.handout = handout;
  set.figures.push_back(std::move(f));
}

}  // namespace whirl
