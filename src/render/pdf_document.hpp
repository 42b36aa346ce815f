// A multi-page PDF (the handout): figures as vector pages (fonts embedded by Cairo, dense layers
// rasterised), PNG images (3D figures) and a text-only title page with a table.
//
//   PdfDocument doc("handout.pdf");
//   doc.add_title_page({.title = "whirl report: paper", .table = {{"controller", "onset"}, {"pd", "0.42"}}});
//   doc.add_page(figure);
//   doc.close();
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <cairo.h>

#include "figure/figure.hpp"
#include "render/cairo_renderer.hpp"
#include "render/output_file.hpp"

namespace whirl {

struct TitlePage {
  std::string title;
  std::string subtitle;
  std::vector<std::string> lines;                 // paragraphs under the subtitle
  std::vector<std::vector<std::string>> table;    // first row is the header
  double width_pt = 595.276, height_pt = 841.89;  // A4
  std::string font_family = "DejaVu Sans";
};

// A design-review front sheet: title and facts, then headed blocks — badged sentences (the findings) and
// tables whose cells wrap (a badge column coloured by its word) — running onto further pages as needed.
struct Badge {
  std::string text;  // "reproduced", "not found", …
  Colour fill, ink;
};
struct SheetItem {
  std::optional<Badge> badge;
  std::string text;
};
struct SheetTable {
  std::vector<std::vector<std::string>> rows;  // first row is the header
  std::vector<double> widths;                  // column shares of the text width (sum 1)
  int badge_column = -1;                       // cells of this column drawn as badges
  std::vector<Badge> badges;                   // one per body row, for badge_column
};
struct SheetBlock {
  std::string heading;
  std::vector<SheetItem> items;  // numbered when `numbered`
  bool numbered = false;
  std::optional<SheetTable> table;
  double text_size = 9.5;
};
struct FrontSheet {
  std::string title;
  std::vector<std::string> facts;  // small lines under the title: study, commit, date
  std::string notice;              // a boxed caveat, may be empty
  std::vector<SheetBlock> blocks;
  std::string font_family = "DejaVu Sans";
};

// One figure on a figure page: vector (figure) or raster (png with its pixel size), with its caption.
struct FigureSlot {
  const Figure* figure = nullptr;
  std::string png;
  double png_width = 0, png_height = 0;
  std::string number;  // "R3"
  std::string caption;
};

class PdfDocument {
 public:
  explicit PdfDocument(const std::filesystem::path& path, const RenderOptions& options = {},
                       double page_width_pt = 595.276, double page_height_pt = 841.89);
  // Pages added with add_front_sheet and add_figures_page carry this footer on the left and
  // "page n" on the right.
  void set_footer(std::string footer) { footer_ = std::move(footer); }
  // The document's Title, Author, Subject and creation date (cairo_pdf_surface_set_metadata). `date` as
  // "YYYY-MM-DD hh:mm:ss[ UTC]" or ISO 8601; written as ISO 8601 (UTC); an unreadable one is left out.
  void set_metadata(const std::string& title, const std::string& author, const std::string& subject,
                    const std::string& date);
  // `leave_open`: its last page stays open, and the next add_figures_page draws below the sheet on it (a short
  // sheet's last page is not left mostly empty); front_sheet_room() says how much height is left there.
  void add_front_sheet(const FrontSheet& sheet, bool leave_open = false);
  double front_sheet_room() const { return front_room_; }
  // Figures stacked on a page of the document's size (or below a front sheet left open), each with its caption
  // below; each takes a share of the page in proportion to its height at the text width, all shrunk alike if they
  // do not fit.
  void add_figures_page(const std::vector<FigureSlot>& slots);
  ~PdfDocument();  // closes if still open (errors are then swallowed; call close() to see them)
  PdfDocument(const PdfDocument&) = delete;
  PdfDocument& operator=(const PdfDocument&) = delete;

  void add_page(const Figure& fig);
  void add_title_page(const TitlePage& page);
  // A raster page (e.g. a 3D figure rendered to PNG) of the given size in points, optional caption on top.
  void add_png_page(const std::string& png_bytes, double width_pt, double height_pt);
  // Finishes the file; throws std::runtime_error if it could not be written.
  void close();
  int page_count() const { return pages_; }
  // What each page carries, in order: its size and the page label drawn in its footer ("" when none).
  struct PageRecord {
    double width_pt, height_pt;
    std::string label;
  };
  const std::vector<PageRecord>& pages() const { return records_; }

 private:
  void begin_page(double width_pt, double height_pt);
  void finish_page();  // footer, show page, count it
  static cairo_status_t write_bytes(void* closure, const unsigned char* data, unsigned int length);
  std::filesystem::path path_;
  double front_room_ = 0.0;  // height left below the last front sheet, in points
  bool page_open_ = false;   // a front sheet's last page is open for the next figures
  double page_w_ = 595.276, page_h_ = 841.89;
  std::string footer_;
  double current_w_ = 0, current_h_ = 0;
  std::vector<PageRecord> records_;
  RenderOptions options_;
  std::unique_ptr<OutputFile> file_;        // every byte Cairo writes goes through the checked output file
  std::optional<OutputError> write_error_;  // the first failed write, thrown by close()
  cairo_surface_t* surface_ = nullptr;
  cairo_t* cr_ = nullptr;
  int pages_ = 0;
};

}  // namespace whirl
