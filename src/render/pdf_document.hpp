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

class PdfDocument {
 public:
  explicit PdfDocument(const std::filesystem::path& path, const RenderOptions& options = {});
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

 private:
  void begin_page(double width_pt, double height_pt);
  static cairo_status_t write_bytes(void* closure, const unsigned char* data, unsigned int length);
  std::filesystem::path path_;
  RenderOptions options_;
  std::unique_ptr<OutputFile> file_;  // every byte Cairo writes goes through the checked output file
  std::optional<OutputError> write_error_;  // the first failed write, thrown by close()
  cairo_surface_t* surface_ = nullptr;
  cairo_t* cr_ = nullptr;
  int pages_ = 0;
};

}  // namespace whirl
