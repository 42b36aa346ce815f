#include "output/figure_writer.hpp"

#include <algorithm>

#include "analysis/parallel.hpp"
#include "base/check.hpp"
#include "figure/figure_csv.hpp"
#include "output/machine_figures.hpp"
#include "render/output_file.hpp"
#include "render/text.hpp"

namespace whirl {

namespace {

void place_figure(ReportFigure& f, FigurePlace place) {
  WHIRL_ASSERT((place.section == FigureSection::controller) != place.controller.empty(),
               "a figure names its controller exactly when it is filed in the controller's section");
  f.id = std::move(place.id);
  f.kind = place.kind;
  f.section = place.section;
  f.controller = std::move(place.controller);
  f.omega = place.omega;
}

}  // namespace

FigurePlace controller_place(const std::string& controller, FigureKind kind, std::optional<double> omega) {
  return {figure_stem(controller, kind, omega), kind, FigureSection::controller, controller, omega};
}

FigurePlace compare_place(FigureKind kind) { return {compare_stem(kind), kind, FigureSection::compare, {}, {}}; }

FigurePlace transient_place(const std::string& controller, FigureKind kind) {
  return {figure_stem(controller, kind), kind, FigureSection::transients, {}, {}};
}

FigurePlace map_place(const std::string& controller, const std::string& param) {
  return {map_stem(controller, param), std::nullopt, FigureSection::maps, {}, {}};
}

FigureWriter::FigureWriter(const Study& study, const std::filesystem::path& out, Renderer3D& renderer)
    : study_(study), out_(out), renderer_(renderer) {
  make_output_folders(out / "figures");
  make_output_folders(out / "data");
  preset_ = study.figures.preset;
  // Journals ask for rasters of at least 300 dpi; a study's finer resolution is kept.
  options_.dpi = is_journal(preset_) ? std::max<double>(study.figures.dpi, journal_min_dpi) : study.figures.dpi;
}

void FigureWriter::add(FigureSet& set, Figure fig, FigurePlace place, std::string caption, bool handout,
                       std::optional<std::string> csv) {
  fig.style.font_family = study_.figures.font;
  if (study_.units) label_physical_axes(fig, *study_.units);  // "(1 = 3,020 rpm)" beside Ω, … (report/machine_figures)
  // A study's own size applies to single-panel figures; stacked comparisons keep their proportions.
  if (study_.figures.width_pt > 0 && fig.rows * fig.cols == 1) {
    fig.width_pt = study_.figures.width_pt;
    fig.height_pt = study_.figures.height_pt;
  }
  ReportFigure f;
  place_figure(f, std::move(place));
  f.caption = std::move(caption);
  f.figure = std::move(fig);
  f.handout = handout;
  pending_.push_back({set.figures.size(), std::move(csv), std::nullopt, {}});
  set.figures.push_back(std::move(f));
}

void FigureWriter::add_scene(FigureSet& set, Scene3D scene, FigurePlace place, std::string caption, bool handout) {
  ReportFigure f;
  place_figure(f, std::move(place));
  f.caption = std::move(caption);
  f.handout = handout;
  pending_.push_back({set.figures.size(), std::nullopt, std::move(scene), {}});
  set.figures.push_back(std::move(f));
}

void FigureWriter::draw(ReportFigure& f, Pending& job) const {
  if (job.scene) {
    ScenePng png = render_scene_png(*job.scene, renderer_, options_.dpi);
    job.scene.reset();
    if (!png.ok()) {
      job.missing_reason = png.reason;
      return;
    }
    f.png = std::move(png.png);
    write_output_file(out_ / "figures" / (f.id + ".png"), f.png);
    return;
  }
  const Figure& fig = *f.figure;
  f.svg = render_svg(fig, options_);
  f.csv = job.csv ? std::move(*job.csv) : figure_csv(fig, {"figure " + f.id + ": " + f.caption}, study_.units);
  if (study_.figures.wants_format("svg")) write_output_file(out_ / "figures" / (f.id + ".svg"), f.svg);
  if (study_.figures.wants_format("png"))
    write_output_file(out_ / "figures" / (f.id + ".png"), render_png(fig, options_));
  if (study_.figures.wants_format("pdf"))
    write_output_file(out_ / "figures" / (f.id + ".pdf"), render_pdf(fig, options_));
  write_output_file(out_ / "data" / (f.id + ".csv"), f.csv);
}

const DataTable* FigureSet::find_table(const std::string& file) const {
  for (const DataTable& t : tables)
    if (t.file == file) return &t;
  return nullptr;
}

void FigureWriter::add_table(std::string file, std::function<std::string()> make) {
  tables_.emplace_back(std::move(file), std::move(make));
}

void FigureWriter::render(FigureSet& set, int threads) {
  // Font lookup (fontconfig) once, before the workers share Cairo's font cache.
  prepare_font(study_.figures.font);
  prepare_font(Style{}.font_family);  // the 3D scenes' labels
  // The 3D scenes and the tables (megabytes of sweep rows) cost the most: done first, they do not leave one
  // worker a long tail. A job is a pending figure or a table, by its index in pending_ or tables_.
  struct Job {
    bool table;
    std::size_t index;
  };
  std::vector<Job> order;
  for (std::size_t i = 0; i < pending_.size(); ++i)
    if (pending_[i].scene) order.push_back({false, i});
  for (std::size_t i = 0; i < tables_.size(); ++i) order.push_back({true, i});
  for (std::size_t i = 0; i < pending_.size(); ++i)
    if (!pending_[i].scene) order.push_back({false, i});
  std::vector<DataTable> written(tables_.size());  // each worker fills its own table's entry
  parallel_for(static_cast<int>(order.size()), threads, [&](int k) {
    const Job job = order[static_cast<std::size_t>(k)];
    if (job.table) {
      const auto& [file, make] = tables_[job.index];
      std::string text = make();
      write_output_file(out_ / "data" / file, text);
      DataTable& t = written[job.index];
      t.file = file;
      t.bytes = text.size();
      if (t.bytes <= max_embedded_csv) t.text = std::move(text);
      return;
    }
    Pending& figure = pending_[job.index];
    WHIRL_ASSERT(figure.index < set.figures.size(), "render() is given the set the figures were added to");
    draw(set.figures[figure.index], figure);
  });
  for (DataTable& t : written) set.tables.push_back(std::move(t));
  tables_.clear();
  // Scenes that could not be drawn leave the figures, in report order, and are listed with the reason.
  std::vector<bool> drop(set.figures.size(), false);
  for (const Pending& job : pending_)
    if (!job.missing_reason.empty()) {
      drop[job.index] = true;
      set.missing.push_back({set.figures[job.index].id + ".png", job.missing_reason});
    }
  std::size_t kept = 0;
  for (std::size_t i = 0; i < set.figures.size(); ++i)
    if (!drop[i]) {
      if (kept != i) set.figures[kept] = std::move(set.figures[i]);
      ++kept;
    }
  set.figures.resize(kept);
  pending_.clear();
}

}  // namespace whirl
