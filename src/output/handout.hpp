// handout.pdf: a design-review handout drawn with Cairo's PDF surface, every page the study's paper size
// (A4 unless [report] handout_paper = "letter") and numbered. A front sheet — title, study, commit, date;
// the ranked findings; the operating envelope; the paper's claims and figures with their verdicts; the
// gains, marked as calibrated — then the key figures, comparison first, each once, numbered as on the
// page (R1, R2, …) and captioned, two to a page, within [report] handout_pages.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "output/report_figures.hpp"
#include "render/pdf_document.hpp"
#include "report/comparison.hpp"
#include "study/study.hpp"

namespace whirl {

// The figures the handout shows, in order: the comparison figures marked for it, then the others marked
// for it — detail figures only at the speeds and for the controllers the paper's figures show, when the
// study lists them. Each id once.
std::vector<const ReportFigure*> handout_figures(const Study& study, const Comparison& comparison,
                                                 const FigureSet& figures);

// The figures split into pages in order: as many per page (at most three) as fit at the text width with
// their captions, shrunk by at most a sixth to share a page; a figure taller than the page is alone. Then no
// page but the last is more than a third empty where the next figure fits shrunk to 5/8 beside it.
std::vector<std::vector<const ReportFigure*>> handout_pages(const std::vector<const ReportFigure*>& figures,
                                                            double page_width_pt, double page_height_pt);

// A figure's height with its caption on a handout page at the full text width, in points.
double handout_slot_height(const ReportFigure* f, double page_w);
// How full a page of these figures is at the text width: their heights with captions over the text height, at
// most 1 (then they are shrunk to fit).
double handout_page_fill(const std::vector<const ReportFigure*>& page, double page_width_pt, double page_height_pt);

// What the handout keeps when its figures need more than `max_pages` pages: figures leave lowest priority
// first (priority: 0 the comparison and the figures that answer the paper's, 1 the maps, 2 the rest), the
// last of a priority first; the rest keep their order. `left_out` receives the figures dropped, in order.
std::vector<std::vector<const ReportFigure*>> fit_handout(std::vector<const ReportFigure*> figures,
                                                          const std::vector<int>& priority, std::size_t max_pages,
                                                          double page_width_pt, double page_height_pt,
                                                          std::vector<const ReportFigure*>& left_out);

// Writes the handout; returns its page count. Throws std::runtime_error if it cannot be written.
// `pages`, when given, receives each page's size and footer label.
// `machine_blocks` (output/machine.hpp, machine_sheet_blocks) go on the front sheet after the onsets.
int write_handout(const std::filesystem::path& path, const Study& study, const Comparison& comparison,
                  const FigureSet& figures, const std::string& date, const std::string& commit = "",
                  std::vector<PdfDocument::PageRecord>* pages = nullptr,
                  const std::vector<SheetBlock>& machine_blocks = {});

}  // namespace whirl
