#include "render/pdf_document.hpp"

#include <cairo-pdf.h>

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "render/painter.hpp"
#include "render/text.hpp"

namespace whirl {
namespace {

struct ByteReader {
  const std::string& bytes;
  std::size_t pos = 0;
};

cairo_status_t read_bytes(void* closure, unsigned char* data, unsigned int length) {
  auto* r = static_cast<ByteReader*>(closure);
  if (r->pos + length > r->bytes.size()) return CAIRO_STATUS_READ_ERROR;
  std::copy_n(r->bytes.data() + r->pos, length, reinterpret_cast<char*>(data));
  r->pos += length;
  return CAIRO_STATUS_SUCCESS;
}

}  // namespace

// Cairo streams the document into the checked output file; the first failure is kept for close().
cairo_status_t PdfDocument::write_bytes(void* closure, const unsigned char* data, unsigned int length) {
  auto* doc = static_cast<PdfDocument*>(closure);
  if (doc->write_error_) return CAIRO_STATUS_WRITE_ERROR;
  try {
    doc->file_->append(std::string_view(reinterpret_cast<const char*>(data), length));
  } catch (const OutputError& e) {
    doc->write_error_ = e;
    return CAIRO_STATUS_WRITE_ERROR;
  }
  return CAIRO_STATUS_SUCCESS;
}

PdfDocument::PdfDocument(const std::filesystem::path& path, const RenderOptions& options)
    : path_(path), options_(options), file_(std::make_unique<OutputFile>(path)) {
  surface_ = cairo_pdf_surface_create_for_stream(&PdfDocument::write_bytes, this, 595.276, 841.89);
  cr_ = cairo_create(surface_);
  if (cairo_surface_status(surface_) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error("cannot create " + path.string());
}

PdfDocument::~PdfDocument() {
  try {
    close();
  } catch (...) {
  }
}

void PdfDocument::begin_page(double width_pt, double height_pt) {
  if (!surface_) throw std::logic_error("PdfDocument: page added after close()");
  cairo_pdf_surface_set_size(surface_, width_pt, height_pt);
}

void PdfDocument::add_page(const Figure& fig) {
  begin_page(fig.width_pt, fig.height_pt);
  cairo_save(cr_);
  TextEngine text(cr_, fig.style.font_family, false);
  paint_figure(cr_, fig, text, {options_.raster_dpi / 72.0, options_.raster_threshold});
  cairo_restore(cr_);
  cairo_show_page(cr_);
  ++pages_;
}

namespace {

// Greedy word wrap to `width` points with the engine's own metrics.
std::vector<std::string> wrap_words(TextEngine& text, const std::string& paragraph, double size, double width) {
  std::vector<std::string> lines;
  std::string line, word;
  std::istringstream words(paragraph);
  while (words >> word) {
    const std::string candidate = line.empty() ? word : line + " " + word;
    if (!line.empty() && text.measure(candidate, size).width > width) {
      lines.push_back(line);
      line = word;
    } else {
      line = candidate;
    }
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

}  // namespace

void PdfDocument::add_title_page(const TitlePage& page) {
  begin_page(page.width_pt, page.height_pt);
  cairo_save(cr_);
  cairo_set_source_rgb(cr_, 1, 1, 1);
  cairo_paint(cr_);
  TextEngine text(cr_, page.font_family, false);
  const double margin = 64, fs = 10, width = page.width_pt - 2 * margin;
  double y = margin + 20;
  for (const std::string& line : wrap_words(text, page.title, 20, width)) {
    text.draw(line, margin, y, 20, Anchor::bottom_left, palette::black);
    y += 24;
  }
  if (!page.subtitle.empty()) {
    text.draw(page.subtitle, margin, y, 12, Anchor::bottom_left, palette::dark_grey);
    y += 22;
  }
  if (!page.table.empty()) {
    y += 14;
    std::size_t cols = 0;
    for (const auto& row : page.table) cols = std::max(cols, row.size());
    std::vector<double> widths(cols, 0);
    for (const auto& row : page.table)
      for (std::size_t c = 0; c < row.size(); ++c) widths[c] = std::max(widths[c], text.measure(row[c], fs).width);
    double row_h = 1.6 * fs, gap = 1.6 * fs;
    double total = 0;
    for (double w : widths) total += w + gap;
    for (std::size_t r = 0; r < page.table.size(); ++r) {
      double x = margin;
      for (std::size_t c = 0; c < page.table[r].size(); ++c) {
        text.draw(page.table[r][c], x, y, fs, Anchor::bottom_left, palette::black);
        x += widths[c] + gap;
      }
      if (r == 0 || r + 1 == page.table.size()) {  // booktabs-style rules: under the header, under the last row
        cairo_set_source_rgb(cr_, 0, 0, 0);
        cairo_set_line_width(cr_, r == 0 ? 0.5 : 0.8);
        cairo_move_to(cr_, margin, y + 0.45 * fs);
        cairo_line_to(cr_, margin + total - gap, y + 0.45 * fs);
        cairo_stroke(cr_);
      }
      if (r == 0) {  // top rule
        cairo_set_line_width(cr_, 0.8);
        cairo_move_to(cr_, margin, y - 1.1 * fs);
        cairo_line_to(cr_, margin + total - gap, y - 1.1 * fs);
        cairo_stroke(cr_);
      }
      y += row_h;
    }
    y += 14;
  }
  // The paragraphs, bulleted and wrapped; they run on to further pages when they do not fit.
  const double indent = 12;
  for (const auto& paragraph : page.lines) {
    const auto lines = wrap_words(text, paragraph, fs, width - indent);
    for (std::size_t i = 0; i < lines.size(); ++i) {
      if (y > page.height_pt - margin) {
        cairo_restore(cr_);
        cairo_show_page(cr_);
        ++pages_;
        begin_page(page.width_pt, page.height_pt);
        cairo_save(cr_);
        y = margin + 20;
      }
      if (i == 0) text.draw("•", margin, y, fs, Anchor::bottom_left, palette::black);
      text.draw(lines[i], margin + indent, y, fs, Anchor::bottom_left, palette::black);
      y += 1.4 * fs;
    }
    y += 0.4 * fs;
  }
  cairo_restore(cr_);
  cairo_show_page(cr_);
  ++pages_;
}

void PdfDocument::add_png_page(const std::string& png_bytes, double width_pt, double height_pt) {
  ByteReader reader{png_bytes};
  cairo_surface_t* image = cairo_image_surface_create_from_png_stream(read_bytes, &reader);
  if (cairo_surface_status(image) != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(image);
    throw std::runtime_error("PdfDocument: not a PNG image");
  }
  begin_page(width_pt, height_pt);
  cairo_save(cr_);
  double sx = width_pt / cairo_image_surface_get_width(image), sy = height_pt / cairo_image_surface_get_height(image);
  cairo_scale(cr_, sx, sy);
  cairo_set_source_surface(cr_, image, 0, 0);
  cairo_paint(cr_);
  cairo_restore(cr_);
  cairo_surface_destroy(image);
  cairo_show_page(cr_);
  ++pages_;
}

void PdfDocument::close() {
  if (!surface_) return;
  cairo_destroy(cr_);
  cairo_surface_finish(surface_);
  cairo_status_t status = cairo_surface_status(surface_);
  cairo_surface_destroy(surface_);
  surface_ = nullptr, cr_ = nullptr;
  if (write_error_) throw *write_error_;
  if (status != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error("cannot write " + path_.string() + ": " + cairo_status_to_string(status));
  file_->close();
}

}  // namespace whirl
