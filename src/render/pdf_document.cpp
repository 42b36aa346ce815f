#include "render/pdf_document.hpp"

#include <cairo-pdf.h>

#include <algorithm>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "base/check.hpp"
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

PdfDocument::PdfDocument(const std::filesystem::path& path, const RenderOptions& options, double page_width_pt,
                         double page_height_pt)
    : path_(path),
      page_w_(page_width_pt),
      page_h_(page_height_pt),
      options_(options),
      file_(std::make_unique<OutputFile>(path)) {
  surface_ = cairo_pdf_surface_create_for_stream(&PdfDocument::write_bytes, this, page_w_, page_h_);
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

void PdfDocument::set_metadata(const std::string& title, const std::string& author, const std::string& subject,
                               const std::string& date) {
  WHIRL_ASSERT(surface_, "PdfDocument: metadata set after close()");
  cairo_pdf_surface_set_metadata(surface_, CAIRO_PDF_METADATA_TITLE, title.c_str());
  cairo_pdf_surface_set_metadata(surface_, CAIRO_PDF_METADATA_AUTHOR, author.c_str());
  cairo_pdf_surface_set_metadata(surface_, CAIRO_PDF_METADATA_SUBJECT, subject.c_str());
  cairo_pdf_surface_set_metadata(surface_, CAIRO_PDF_METADATA_CREATOR, "whirl");
  // "2026-12-22 07:30:00 UTC" → "2026-12-22T07:30:00Z"; anything else that is not already ISO 8601 is left out.
  const auto digits = [&](std::size_t from, std::size_t count) {
    if (date.size() < from + count) return false;
    for (std::size_t i = from; i < from + count; ++i)
      if (date[i] < '0' || date[i] > '9') return false;
    return true;
  };
  const bool iso = digits(0, 4) && date.size() >= 19 && date[4] == '-' && digits(5, 2) && date[7] == '-' &&
                   digits(8, 2) && (date[10] == ' ' || date[10] == 'T') && digits(11, 2) && date[13] == ':' &&
                   digits(14, 2) && date[16] == ':' && digits(17, 2);
  if (iso) {
    const std::string stamp = date.substr(0, 10) + "T" + date.substr(11, 8) + "Z";
    cairo_pdf_surface_set_metadata(surface_, CAIRO_PDF_METADATA_CREATE_DATE, stamp.c_str());
  }
}

void PdfDocument::begin_page(double width_pt, double height_pt) {
  if (page_open_) {
    page_open_ = false;
    finish_page();
  }
  WHIRL_ASSERT(surface_, "PdfDocument: page added after close()");
  cairo_pdf_surface_set_size(surface_, width_pt, height_pt);
  current_w_ = width_pt, current_h_ = height_pt;
}

void PdfDocument::add_page(const Figure& fig) {
  begin_page(fig.width_pt, fig.height_pt);
  cairo_save(cr_);
  TextEngine text(cr_, fig.style.font_family, false);
  paint_figure(cr_, fig, text, {options_.raster_dpi / 72.0, options_.raster_threshold});
  cairo_restore(cr_);
  cairo_show_page(cr_);
  records_.push_back({current_w_, current_h_, ""});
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
        records_.push_back({current_w_, current_h_, ""});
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
  records_.push_back({current_w_, current_h_, ""});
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
  records_.push_back({current_w_, current_h_, ""});
  ++pages_;
}

namespace {

constexpr double sheet_margin = 50;
constexpr double footer_size = 7.5;

void set_colour(cairo_t* cr, const Colour& c) { cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a); }

void rounded_box(cairo_t* cr, double x, double y, double w, double h, double r) {
  cairo_new_sub_path(cr);
  cairo_arc(cr, x + w - r, y + r, r, -std::numbers::pi / 2, 0);
  cairo_arc(cr, x + w - r, y + h - r, r, 0, std::numbers::pi / 2);
  cairo_arc(cr, x + r, y + h - r, r, std::numbers::pi / 2, std::numbers::pi);
  cairo_arc(cr, x + r, y + r, r, std::numbers::pi, 1.5 * std::numbers::pi);
  cairo_close_path(cr);
}

// A badge whose top-left corner is at (x, top); returns its width.
double draw_badge(cairo_t* cr, TextEngine& text, const Badge& b, double x, double top, double size) {
  const double w = text.measure(b.text, size).width + size;
  const double h = 1.45 * size;
  rounded_box(cr, x, top, w, h, h / 2);
  set_colour(cr, b.fill);
  cairo_fill_preserve(cr);
  set_colour(cr, b.ink);
  cairo_set_line_width(cr, 0.5);
  cairo_stroke(cr);
  text.draw(b.text, x + size / 2, top + 1.08 * size, size, Anchor::bottom_left, b.ink);
  return w;
}

}  // namespace

void PdfDocument::finish_page() {
  cairo_save(cr_);
  TextEngine text(cr_, "DejaVu Sans", false);
  const double y = page_h_ - sheet_margin / 2;
  cairo_set_source_rgb(cr_, 0.6, 0.6, 0.6);
  cairo_set_line_width(cr_, 0.4);
  cairo_move_to(cr_, sheet_margin, y - footer_size - 3);
  cairo_line_to(cr_, page_w_ - sheet_margin, y - footer_size - 3);
  cairo_stroke(cr_);
  text.draw(footer_, sheet_margin, y, footer_size, Anchor::bottom_left, palette::dark_grey);
  const std::string label = "page " + std::to_string(pages_ + 1);
  text.draw(label, page_w_ - sheet_margin, y, footer_size, Anchor::bottom_right, palette::dark_grey);
  cairo_restore(cr_);
  cairo_show_page(cr_);
  records_.push_back({current_w_, current_h_, label});
  ++pages_;
}

void PdfDocument::add_front_sheet(const FrontSheet& sheet, bool leave_open) {
  begin_page(page_w_, page_h_);
  TextEngine text(cr_, sheet.font_family, false);
  const double left = sheet_margin, width = page_w_ - 2 * sheet_margin;
  const double bottom = page_h_ - sheet_margin - 2 * footer_size;
  double y = sheet_margin;
  auto room = [&](double needed) {  // a new page when the next piece does not fit; true if it began one
    if (y + needed <= bottom) return false;
    finish_page();
    begin_page(page_w_, page_h_);
    y = sheet_margin;
    return true;
  };
  for (const std::string& line : wrap_words(text, sheet.title, 17, width)) {
    y += 20;
    text.draw(line, left, y, 17, Anchor::bottom_left, palette::black);
  }
  y += 4;
  for (const std::string& fact : sheet.facts) {
    y += 11;
    text.draw(fact, left, y, 8.5, Anchor::bottom_left, palette::dark_grey);
  }
  if (!sheet.notice.empty()) {
    const auto lines = wrap_words(text, sheet.notice, 9, width - 16);
    const double h = 12.0 * lines.size() + 10;
    y += 10;
    cairo_rectangle(cr_, left, y, width, h);
    cairo_set_source_rgb(cr_, 1.0, 0.953, 0.839);
    cairo_fill_preserve(cr_);
    cairo_set_source_rgb(cr_, 0.878, 0.722, 0.361);
    cairo_set_line_width(cr_, 0.8);
    cairo_stroke(cr_);
    double ty = y + 4;
    for (const std::string& l : lines) {
      ty += 12;
      text.draw(l, left + 8, ty, 9, Anchor::bottom_left, rgb_hex(0x6b4a00));
    }
    y += h;
  }
  for (const SheetBlock& block : sheet.blocks) {
    const double fs = block.text_size, lh = 1.35 * fs;
    room(30 + 3 * lh + 12);  // a heading stays with its first lines (a table's header and first row)
    y += 20;
    text.draw(block.heading, left, y, 11.5, Anchor::bottom_left, palette::black);
    y += 4;
    cairo_set_source_rgb(cr_, 0, 0, 0);
    cairo_set_line_width(cr_, 0.6);
    cairo_move_to(cr_, left, y);
    cairo_line_to(cr_, left + width, y);
    cairo_stroke(cr_);
    y += 4;
    for (std::size_t i = 0; i < block.items.size(); ++i) {
      const SheetItem& item = block.items[i];
      const std::string lead = block.numbered ? std::to_string(i + 1) + "." : "";
      const double indent = block.numbered ? 14 : 0;
      double badge_w = 0;
      if (item.badge) badge_w = text.measure(item.badge->text, 0.8 * fs).width + 0.8 * fs + 5;
      // The first line runs beside the badge, the rest under it.
      std::vector<std::string> lines;
      {
        std::string rest = item.text;
        const auto first = wrap_words(text, rest, fs, width - indent - badge_w);
        if (!first.empty()) {
          lines.push_back(first.front());
          std::string remaining = rest.substr(std::min(rest.size(), first.front().size()));
          for (const std::string& l : wrap_words(text, remaining, fs, width - indent)) lines.push_back(l);
        }
      }
      room(lh * lines.size() + 4);
      y += 4;
      for (std::size_t k = 0; k < lines.size(); ++k) {
        y += lh;
        double x = left + indent;
        if (k == 0) {
          if (!lead.empty()) text.draw(lead, left, y, fs, Anchor::bottom_left, palette::black);
          if (item.badge) x += draw_badge(cr_, text, *item.badge, x, y - 1.1 * fs, 0.8 * fs) + 5;
        }
        text.draw(lines[k], x, y, fs, Anchor::bottom_left, palette::black);
      }
    }
    if (block.table) {
      const SheetTable& t = *block.table;
      std::vector<double> col_w(t.widths.size()), col_x(t.widths.size());
      double x = left;
      for (std::size_t c = 0; c < t.widths.size(); ++c) {
        col_x[c] = x;
        col_w[c] = t.widths[c] * width;
        x += col_w[c];
      }
      auto cells_of = [&](std::size_t r, std::size_t& lines) {
        std::vector<std::vector<std::string>> cells;
        lines = 1;
        for (std::size_t c = 0; c < t.rows[r].size() && c < col_w.size(); ++c) {
          cells.push_back(static_cast<int>(c) == t.badge_column && r > 0
                              ? std::vector<std::string>{""}
                              : wrap_words(text, t.rows[r][c], fs, col_w[c] - 6));
          lines = std::max(lines, cells.back().size());
        }
        return cells;
      };
      auto draw_row = [&](std::size_t r, const std::vector<std::vector<std::string>>& cells, std::size_t lines) {
        const double top = y;
        for (std::size_t c = 0; c < cells.size(); ++c) {
          if (static_cast<int>(c) == t.badge_column && r > 0 && r - 1 < t.badges.size()) {
            draw_badge(cr_, text, t.badges[r - 1], col_x[c], top + 3, 0.8 * fs);
            continue;
          }
          double ly = top;
          for (const std::string& l : cells[c]) {
            ly += lh;
            text.draw(l, col_x[c], ly, fs, Anchor::bottom_left, r == 0 ? palette::dark_grey : palette::black);
          }
        }
        y = top + lh * lines + 4;
        cairo_set_source_rgb(cr_, r == 0 ? 0.0 : 0.85, r == 0 ? 0.0 : 0.85, r == 0 ? 0.0 : 0.85);
        cairo_set_line_width(cr_, r == 0 ? 0.6 : 0.4);
        cairo_move_to(cr_, left, y);
        cairo_line_to(cr_, left + width, y);
        cairo_stroke(cr_);
      };
      for (std::size_t r = 0; r < t.rows.size(); ++r) {
        std::size_t lines = 1;
        const auto cells = cells_of(r, lines);
        if (room(lh * lines + 6) && r > 0) {  // a table continued on a new page repeats its header row
          std::size_t header_lines = 1;
          const auto header = cells_of(0, header_lines);
          draw_row(0, header, header_lines);
        }
        draw_row(r, cells, lines);
      }
    }
  }
  front_room_ = std::max(0.0, bottom - y);
  if (leave_open)
    page_open_ = true;
  else
    finish_page();
}

void PdfDocument::add_figures_page(const std::vector<FigureSlot>& slots) {
  const bool below_sheet = page_open_;  // on a front sheet's last page, under its text
  page_open_ = false;
  const double bottom = page_h_ - sheet_margin - 2 * footer_size;
  const double top = below_sheet ? bottom - front_room_ + 14 : sheet_margin * 0.8;
  if (!below_sheet) begin_page(page_w_, page_h_);
  cairo_save(cr_);
  if (!below_sheet) {
    cairo_set_source_rgb(cr_, 1, 1, 1);
    cairo_paint(cr_);
  }
  TextEngine text(cr_, "DejaVu Sans", false);
  const double left = sheet_margin, width = page_w_ - 2 * sheet_margin;
  const double fs = 8, lh = 1.3 * fs;
  // Each slot gets a share of the page in proportion to its height at the full text width (figure and
  // caption), so a short figure beside a tall one is not shrunk to half the page.
  std::vector<std::vector<std::string>> captions;
  std::vector<double> natural;
  for (const FigureSlot& slot : slots) {
    captions.push_back(wrap_words(text, "Figure " + slot.number + ". " + slot.caption, fs, width));
    const double fw = slot.figure ? slot.figure->width_pt : slot.png_width;
    const double fh = slot.figure ? slot.figure->height_pt : slot.png_height;
    natural.push_back((fw > 0 && fh > 0 ? fh * width / fw : 0.0) + lh * captions.back().size() + 16);
  }
  double total = 0;
  for (double n : natural) total += n;
  const double shrink = total > bottom - top ? (bottom - top) / total : 1.0;
  double y0 = top;
  for (std::size_t i = 0; i < slots.size(); ++i) {
    const FigureSlot& slot = slots[i];
    const double slot_h = natural[i] * shrink;
    const auto& caption = captions[i];
    const double caption_h = lh * caption.size() + 6;
    const double fw = slot.figure ? slot.figure->width_pt : slot.png_width;
    const double fh = slot.figure ? slot.figure->height_pt : slot.png_height;
    if (fw <= 0 || fh <= 0) continue;
    const double scale = std::min(width / fw, (slot_h - caption_h - 10) / fh);
    const double x0 = left + (width - fw * scale) / 2;
    cairo_save(cr_);
    cairo_translate(cr_, x0, y0);
    cairo_scale(cr_, scale, scale);
    if (slot.figure) {
      TextEngine figure_text(cr_, slot.figure->style.font_family, false);
      paint_figure(cr_, *slot.figure, figure_text, {options_.raster_dpi / 72.0 / scale, options_.raster_threshold});
    } else {
      ByteReader reader{slot.png};
      cairo_surface_t* image = cairo_image_surface_create_from_png_stream(read_bytes, &reader);
      if (cairo_surface_status(image) == CAIRO_STATUS_SUCCESS) {
        cairo_scale(cr_, fw / cairo_image_surface_get_width(image), fh / cairo_image_surface_get_height(image));
        cairo_set_source_surface(cr_, image, 0, 0);
        cairo_paint(cr_);
      }
      cairo_surface_destroy(image);
    }
    cairo_restore(cr_);
    double y = y0 + fh * scale + 4;
    for (const std::string& l : caption) {
      y += lh;
      text.draw(l, left, y, fs, Anchor::bottom_left,
                l.starts_with("Figure ") && &l == &caption.front() ? palette::black : palette::dark_grey);
    }
    y0 += slot_h;
  }
  cairo_restore(cr_);
  finish_page();
}

void PdfDocument::close() {
  if (!surface_) return;
  if (page_open_) {  // a front sheet left open and no figures after it
    page_open_ = false;
    finish_page();
  }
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
