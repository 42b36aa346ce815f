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
    else if (!f.png.empty() && f.png.size() > 24) {
      // Keep the image's aspect: width and height are big-endian in the PNG's IHDR (bytes 16–23).
      auto be32 = [&](std::size_t at) {
        return (static_cast<unsigned char>(f.png[at]) << 24) | (static_cast<unsigned char>(f.png[at + 1]) << 16) |
               (static_cast<unsigned char>(f.png[at + 2]) << 8) | static_cast<unsigned char>(f.png[at + 3]);
      };
      const double w = be32(16), h = be32(20);
      doc.add_png_page(f.png, 480, w > 0 ? 480 * h / w : 360);
    }
  }
  doc.close();
  return doc.page_count();
}

}  // namespace whirl
