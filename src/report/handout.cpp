#include "report/handout.hpp"

#include "render/pdf_document.hpp"

namespace whirl {

int write_handout(const std::filesystem::path& path, const Study& study, const Comparison& comparison,
                  const FigureSet& figures, const std::string& date) {
  RenderOptions options;
  options.dpi = study.figures.dpi;
  PdfDocument doc(path, options);
  TitlePage title;
  title.title = study.title;
  title.subtitle = "whirl design-review handout · study " + study.name + " · " + date;
  title.font_family = study.figures.font;
  title.lines = comparison.sentences;
  title.table.push_back({"controller", "onset (up)", "onset (down)", "paper", "difference"});
  for (const OnsetComparison& o : comparison.onsets)
    title.table.push_back({o.label, o.up ? fixed(*o.up, 4) : "none", o.down ? fixed(*o.down, 4) : "none",
                           o.paper ? fixed(*o.paper, 2) : "—", o.difference ? signed_fixed(*o.difference, 4) : "—"});
  if (comparison.delay)
    title.table.push_back({"delay", fixed(*comparison.delay, 4), "", comparison.paper_delay ? fixed(*comparison.paper_delay, 2) : "—",
                           comparison.delay_difference ? signed_fixed(*comparison.delay_difference, 4) : "—"});
  doc.add_title_page(title);
  for (const ReportFigure& f : figures.figures) {
    if (!f.handout) continue;
    if (f.figure) doc.add_page(*f.figure);
    else if (!f.png.empty()) doc.add_png_page(f.png, 480, 360);
  }
  doc.close();
  return doc.page_count();
}

}  // namespace whirl
