#include "output/paper_figure_set.hpp"

#include <algorithm>
#include <cctype>

#include "analysis/parallel.hpp"
#include "figure/naming.hpp"
#include "output/report_figures.hpp"
#include "render/cairo_renderer.hpp"
#include "render/output_file.hpp"

namespace whirl {

namespace {

// "3a–c" → "3": the figure's number without its panel letters.
std::string figure_number_base(const std::string& number) {
  std::size_t n = 0;
  while (n < number.size() && std::isdigit(static_cast<unsigned char>(number[n]))) ++n;
  return n > 0 ? number.substr(0, n) : number;
}

// Our figures that answer one paper figure, in order, with the multipliers or waterfall that go with them.
std::vector<std::string> answering_ids(const PaperFigureAnswer& a) {
  std::vector<std::string> ids = a.figure_ids;
  ids.insert(ids.end(), a.also_ids.begin(), a.also_ids.end());
  const std::string& c = a.figure.controller;
  if (a.figure.shows == PaperFigureShows::bifurcation) ids.push_back(figure_stem(c, FigureKind::multipliers));
  if (a.figure.shows == PaperFigureShows::spectrum) ids.push_back(figure_stem(c, FigureKind::waterfall));
  return ids;
}

}  // namespace

std::vector<PaperSetFile> paper_set_files(const std::vector<PaperFigureAnswer>& answers,
                                          const std::vector<std::string>& drawn) {
  std::vector<PaperSetFile> files;
  for (const PaperFigureAnswer& a : answers) {
    std::vector<std::string> ids;
    for (const std::string& id : answering_ids(a))
      if (std::find(drawn.begin(), drawn.end(), id) != drawn.end() &&
          std::find(ids.begin(), ids.end(), id) == ids.end())
        ids.push_back(id);
    const std::string base = "fig" + figure_number_base(a.figure.number);
    for (std::size_t i = 0; i < ids.size(); ++i) {
      const std::string letter = ids.size() > 1 ? std::string(1, static_cast<char>('a' + i % 26)) : "";
      files.push_back({a.figure.number, base + letter + "-" + ids[i], ids[i]});
    }
  }
  return files;
}

std::vector<PaperSetFile> write_paper_figure_set(const Study& study, const StudyResults& results,
                                                 const std::vector<PaperFigureAnswer>& answers,
                                                 const std::filesystem::path& out, Renderer3D& renderer3d,
                                                 int threads) {
  if (!study.figures.paper_set || study.figures.windows.empty()) return {};
  const Extent zoom{study.figures.windows.front()[0], study.figures.windows.front()[1]};
  FigureSet column = journal_figures(study, results, out, renderer3d, Preset::journal_column, zoom);
  FigureSet page = journal_figures(study, results, out, renderer3d, Preset::journal_page, zoom);
  // For a journal: a legend lists only what its panel shows, and every multi-panel figure has (a), (b), ….
  for (FigureSet* set : {&column, &page})
    for (ReportFigure& f : set->figures)
      if (f.figure) {
        drop_hidden_legend_entries(*f.figure);
        label_panels(*f.figure);
      }
  std::vector<std::string> drawn;
  for (const ReportFigure& f : column.figures) drawn.push_back(f.id);
  const std::vector<PaperSetFile> files = paper_set_files(answers, drawn);
  const std::filesystem::path folder = out / "figures" / "paper";
  make_output_folders(folder);
  auto find = [](const FigureSet& set, const std::string& id) -> const Figure* {
    for (const ReportFigure& f : set.figures)
      if (f.id == id && f.figure) return &*f.figure;
    return nullptr;
  };
  // Each of our figures is drawn once per preset and format, however many paper figures it answers (PD's struck
  // orbit answers Figs 4, 5 and 6): a job is (figure, preset, format), its bytes written under every name.
  std::vector<std::string> ids;
  for (const PaperSetFile& f : files)
    if (std::find(ids.begin(), ids.end(), f.id) == ids.end()) ids.push_back(f.id);
  struct Job {
    const Figure* figure;
    bool page, pdf;
    std::string bytes;
  };
  std::vector<Job> jobs;
  for (const std::string& id : ids)
    for (const bool on_page : {false, true})
      if (const Figure* fig = find(on_page ? page : column, id))
        for (const bool pdf : {true, false}) jobs.push_back({fig, on_page, pdf, {}});
  RenderOptions options;
  options.dpi = std::max<double>(study.figures.dpi, journal_min_dpi);  // journals ask for ≥ 300 dpi
  parallel_for(static_cast<int>(jobs.size()), threads, [&](int k) {
    Job& job = jobs[static_cast<std::size_t>(k)];
    job.bytes = job.pdf ? render_pdf(*job.figure, options) : render_png(*job.figure, options);
  });
  for (const PaperSetFile& f : files)
    for (const Job& job : jobs)
      if (job.figure == find(job.page ? page : column, f.id))
        write_output_file(folder / (f.stem + (job.page ? "-page" : "") + (job.pdf ? ".pdf" : ".png")), job.bytes);
  return files;
}

}  // namespace whirl
