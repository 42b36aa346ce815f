#include "output/handout.hpp"

#include <algorithm>
#include <iterator>
#include <optional>

#include "base/number_text.hpp"
#include "figure/naming.hpp"
#include "output/summary.hpp"
#include "render/pdf_document.hpp"
#include "report/status.hpp"
#include "report/units_text.hpp"

namespace whirl {

namespace {

SheetBlock block(std::string heading, double text_size, bool numbered = false) {
  SheetBlock b;
  b.heading = std::move(heading);
  b.text_size = text_size;
  b.numbered = numbered;
  return b;
}

// The four badge colours, the page's badge styles (css_class in verdict.hpp) drawn in the PDF.
enum class BadgeTone { agrees, partly, neutral, differs };

BadgeTone tone_of(Verdict v) {
  switch (v) {
    case Verdict::reproduced: return BadgeTone::agrees;
    case Verdict::partly_reproduced: return BadgeTone::partly;
    case Verdict::shown: return BadgeTone::neutral;
    case Verdict::not_found: break;
  }
  return BadgeTone::differs;
}

BadgeTone tone_of(FindingStatus status) {
  switch (status) {
    case FindingStatus::reproduced: return BadgeTone::agrees;
    case FindingStatus::partly: return BadgeTone::partly;
    case FindingStatus::beyond_paper: return BadgeTone::neutral;
    case FindingStatus::differs: break;
  }
  return BadgeTone::differs;
}

// A verdict's or a finding's words on its tone's colours.
Badge badge(std::string word, BadgeTone tone) {
  switch (tone) {
    case BadgeTone::agrees: return {std::move(word), rgb_hex(0xe3f2e6), rgb_hex(0x17542a)};
    case BadgeTone::partly: return {std::move(word), rgb_hex(0xfff3d6), rgb_hex(0x6b4a00)};
    case BadgeTone::neutral: return {std::move(word), rgb_hex(0xe8eef8), rgb_hex(0x1f3f70)};
    case BadgeTone::differs: break;
  }
  return {std::move(word), rgb_hex(0xfbe4e2), rgb_hex(0x8a1f17)};
}

// A table whose third column is a verdict drawn as a badge (the claims, the paper's figures).
SheetTable verdict_table(std::vector<std::string> header, std::vector<double> widths) {
  SheetTable t;
  t.rows.push_back(std::move(header));
  t.widths = std::move(widths);
  t.badge_column = 2;
  return t;
}
// A row of a verdict table: the first two cells, the verdict (its words in the badge column), the last cell.
void add_verdict_row(SheetTable& t, std::string first, std::string second, Verdict verdict, std::string found) {
  t.rows.push_back({std::move(first), std::move(second), to_string(verdict), std::move(found)});
  t.badges.push_back(badge(to_string(verdict), tone_of(verdict)));
}

// "0.61–0.68", or "0.73" for a band of one grid speed: with the decimals (2 to 4) that tell its ends apart, so
// that no band reads "0.73–0.73"; with the study's units, the rpm beside it.
using Units = std::optional<PhysicalUnits>;
std::string span_text(double from, double to, const Units& u) {
  int digits = 2;
  while (from != to && digits < 4 && fixed(from, digits) == fixed(to, digits)) ++digits;
  return speed_band_text(from, to, u, digits);
}

std::string bands_text(const std::vector<SpeedBand>& bands, const Units& u) {
  if (bands.empty()) return "—";
  std::string out;
  for (const SpeedBand& b : bands) out += (out.empty() ? "" : ", ") + span_text(b.from, b.to, u);
  return out;
}

// All of one controller's hysteresis bands in one cell: "0.61–0.68 synchronous ↑, struck-stator ↓; …".
std::string hysteresis_text(const std::vector<HysteresisBand>& bands, const Units& u) {
  std::string out;
  for (const HysteresisBand& h : bands)
    out += (out.empty() ? "" : "; ") + span_text(h.from, h.to, u) + " " + to_string(h.up) + " ↑, " + to_string(h.down) +
           " ↓";
  return out;
}

std::optional<SheetBlock> findings_block(const Comparison& cmp) {
  if (cmp.findings.empty()) return std::nullopt;
  SheetBlock findings = block("Findings, ranked", 9.5, true);
  for (const Finding& f : cmp.findings)
    findings.items.push_back({badge(to_string(f.status), tone_of(f.status)), f.sentence});
  return findings;
}

std::optional<SheetBlock> envelope_block(const Comparison& cmp, const Units& u) {
  if (cmp.envelope.empty()) return std::nullopt;
  SheetBlock envelope = block("Operating envelope (grid speeds Ω)", 8);
  SheetTable t;
  t.rows.push_back({"controller", "sweep", "synchronous", "non-synchronous", "struck-stator"});
  t.widths = {0.12, 0.08, 0.30, 0.25, 0.25};
  for (const ControllerEnvelope& e : cmp.envelope) {
    for (const DirectionEnvelope& d : e.directions)
      t.rows.push_back({e.label, to_string(d.direction), bands_text(d.synchronous, u), bands_text(d.non_synchronous, u),
                        bands_text(d.struck, u) + (e.census && !coexisting_safe_text(*e.census, d.struck, u).empty()
                                                       ? " (" + coexisting_safe_text(*e.census, d.struck, u) + ")"
                                                       : std::string())});
  }
  envelope.table = t;
  return envelope;
}

// What the machine does at each census speed (the attractor census), before what the sweeps found.
std::optional<SheetBlock> census_block(const Comparison& cmp, const Units& u) {
  SheetBlock census = block("What the machine does: attractor census (Ω)", 8);
  SheetTable t;
  t.rows.push_back({"controller", "safe", "safe if reached", "starts that strike, at worst", "no safe attractor"});
  t.widths = {0.12, 0.22, 0.22, 0.22, 0.22};
  for (const ControllerEnvelope& e : cmp.envelope)
    if (e.census)
      t.rows.push_back({e.label, census_bands_text(*e.census, EnvelopeVerdict::safe, u),
                        census_bands_text(*e.census, EnvelopeVerdict::safe_if_reached, u),
                        worst_unsafe_text(*e.census, u),
                        census_bands_text(*e.census, EnvelopeVerdict::no_safe_attractor, u)});
  if (t.rows.size() == 1) return std::nullopt;
  census.table = t;
  return census;
}

std::optional<SheetBlock> hysteresis_block(const Comparison& cmp, const Units& u) {
  SheetBlock hysteresis = block("Hysteresis: speeds where the upward (↑) and downward (↓) sweeps differ", 7.5);
  SheetTable h;
  h.rows.push_back({"controller", "Ω band: regime ↑, regime ↓"});
  h.widths = {0.12, 0.88};
  for (const ControllerEnvelope& e : cmp.envelope)
    if (!e.hysteresis.empty()) h.rows.push_back({e.label, hysteresis_text(e.hysteresis, u)});
  if (h.rows.size() == 1) return std::nullopt;
  hysteresis.table = h;
  return hysteresis;
}

SheetBlock onsets_block(const Study& study, const Comparison& cmp) {
  auto label_of = [&](const std::string& name) {
    const ControllerSpec* c = study.find_controller(name);
    return c ? c->label : name;
  };
  SheetBlock onsets = block("Onsets of non-synchronous response", 8);
  SheetTable o;
  o.rows.push_back({"controller", "gains", "onset up", "onset down", "paper", "difference"});
  o.widths = {0.12, 0.38, 0.12, 0.13, 0.10, 0.15};
  for (const OnsetComparison& c : cmp.onsets) {
    const ControllerSpec* spec = study.find_controller(c.controller);
    o.rows.push_back({c.label, spec ? gains_text(*spec) + (spec->calibrated ? " (calibrated, ours)" : " (paper)") : "",
                      c.up ? speed_text(*c.up, study.units, 4) : "none",
                      c.down ? speed_text(*c.down, study.units, 4) : "—", c.paper ? fixed(*c.paper, 2) : "—",
                      c.difference ? signed_fixed(*c.difference, 4) : "—"});
  }
  if (cmp.delay)
    o.rows.push_back({"delay", label_of(cmp.modulated) + " − " + label_of(cmp.baseline), fixed(*cmp.delay, 4), "",
                      cmp.paper_delay ? fixed(*cmp.paper_delay, 2) : "—",
                      cmp.delay_difference ? signed_fixed(*cmp.delay_difference, 4) : "—"});
  onsets.table = o;
  return onsets;
}

std::optional<SheetBlock> claims_block(const Comparison& cmp) {
  if (cmp.claims.empty()) return std::nullopt;
  SheetBlock claims = block("The paper's claims", 8);
  SheetTable c = verdict_table({"controller", "the paper's claim", "verdict", "what we found (upward sweep)"},
                               {0.12, 0.30, 0.20, 0.38});
  for (const ClaimVerdict& v : cmp.claims) {
    const std::string cls = v.claim.cls.synchronous() ? "synchronous" : v.claim.cls.label();
    add_verdict_row(c, v.label, cls + " for " + fixed(v.claim.from, 2) + " < Ω < " + fixed(v.claim.to, 2), v.verdict,
                    v.found);
  }
  claims.table = c;
  return claims;
}

// "R1, R2": the numbers of the figures with these ids that the report has.
std::string numbers_of(const FigureSet& figures, const std::vector<std::string>& ids) {
  std::string out;
  for (const std::string& id : ids)
    for (const ReportFigure& f : figures.figures)
      if (f.id == id) out += (out.empty() ? "" : ", ") + f.number;
  return out;
}

std::optional<SheetBlock> paper_figures_block(const Comparison& cmp, const FigureSet& figures) {
  if (cmp.paper_figures.empty()) return std::nullopt;
  // The paper figure set (figures.paper_set): its files are named after the paper's figures, so one line finds them.
  SheetBlock figs =
      block(figures.paper_set.empty()
                ? "The paper's figures and ours (R…: this report's numbering)"
                : "The paper's figures and ours (R…: our numbering; journal files: figures/paper/fig<n>…)",
            7.5);
  SheetTable f = verdict_table({"paper", "shows", "verdict", "what we found (our figures)"}, {0.09, 0.22, 0.17, 0.52});
  for (const PaperFigureAnswer& a : cmp.paper_figures) {
    std::string found = a.found;
    if (const std::string ours = numbers_of(figures, a.figure_ids); !ours.empty()) found += " (" + ours + ")";
    if (const std::string also = numbers_of(figures, a.also_ids); !also.empty())
      found +=
          "; the paper's " + a.figure.cls->label() + " is ours at Ω = " + format_omega(*a.also_omega) + ": " + also;
    add_verdict_row(f, "Fig. " + a.figure.number, a.figure.caption, a.verdict, found);
  }
  figs.table = f;
  return figs;
}

// What the handout leaves out of the page's figures: every one it does not draw, counted from what it draws.
std::optional<SheetBlock> left_out_block(const Study& study, const std::vector<std::string>& left_out,
                                         std::size_t page_figures, int total_pages) {
  if (left_out.empty()) return std::nullopt;
  std::string ids;
  for (const std::string& id : left_out) ids += (ids.empty() ? "" : ", ") + id;
  SheetBlock omitted = block("Not in this handout", 7);
  omitted.items.push_back(
      {std::nullopt, std::to_string(left_out.size()) + " of the page's " + std::to_string(page_figures) +
                         " figures are only in index.html and figures/ (the handout keeps the comparison and the "
                         "figures that answer the paper's on its " +
                         std::to_string(total_pages) + " pages, of the study's budget of " +
                         std::to_string(study.handout.max_pages) + "): " + ids + "."});
  return omitted;
}

// The report's status, as summary.md opens with it: the counts of checks and the one-line reason.
SheetBlock status_block(const Comparison& cmp) {
  const StatusLine status = status_line(cmp.status);
  SheetBlock b = block("Status", 9.5);
  const BadgeTone tone = status.word == "pass"   ? BadgeTone::agrees
                         : status.word == "fail" ? BadgeTone::differs
                                                 : BadgeTone::neutral;
  b.items.push_back({badge(status.word, tone), status.counts + ". " + status.reason});
  return b;
}

FrontSheet front_sheet(const Study& study, const Comparison& cmp, const FigureSet& figures, const std::string& date,
                       const std::string& commit, const std::vector<SheetBlock>& machine_blocks) {
  FrontSheet sheet;
  sheet.font_family = study.figures.font;
  sheet.title = study.title;
  sheet.facts = {
      "whirl design-review handout · study " + study.name + " (" + study.path.filename().string() + ")",
      "commit " + (commit.empty() ? std::string("unknown") : commit) + " · generated " + date,
      "Paper: Bifurcation onset delay in magnetic bearing systems with auxiliary bearing and time varying stiffness"};
  sheet.notice = study.notice;
  std::optional<SheetBlock> blocks[] = {status_block(cmp),
                                        findings_block(cmp),
                                        census_block(cmp, study.units),
                                        envelope_block(cmp, study.units),
                                        hysteresis_block(cmp, study.units),
                                        onsets_block(study, cmp),
                                        transient_sheet_block(cmp.transients),
                                        claims_block(cmp),
                                        paper_figures_block(cmp, figures)};
  for (std::size_t i = 0; i < std::size(blocks); ++i) {
    if (blocks[i]) sheet.blocks.push_back(std::move(*blocks[i]));
    if (i == 5)
      sheet.blocks.insert(sheet.blocks.end(), machine_blocks.begin(), machine_blocks.end());  // after the onsets
  }
  return sheet;
}

}  // namespace

std::vector<const ReportFigure*> handout_figures(const Study& study, const Comparison& comparison,
                                                 const FigureSet& figures) {
  // Detail figures the paper's figures ask about: (controller, speed) pairs.
  std::vector<std::pair<std::string, double>> asked;
  for (const PaperFigureAnswer& a : comparison.paper_figures)
    if (a.figure.omega) asked.push_back({a.figure.controller, *a.figure.omega});
  auto wanted = [&](const ReportFigure& f) {
    if (!f.handout) return false;
    if (!f.omega || study.paper.figures.empty()) return true;
    return std::find(asked.begin(), asked.end(), std::make_pair(f.controller, *f.omega)) != asked.end();
  };
  std::vector<const ReportFigure*> out;
  for (const bool compare : {true, false})
    for (const ReportFigure& f : figures.figures)
      if ((f.section == FigureSection::compare) == compare && wanted(f) &&
          std::none_of(out.begin(), out.end(), [&](const ReportFigure* g) { return g->id == f.id; }))
        out.push_back(&f);
  // In the page's numbering order (R1, R2, …): the comparison figures carry the lowest numbers.
  auto number_of = [](const ReportFigure* f) { return f->number.size() > 1 ? std::stoi(f->number.substr(1)) : 0; };
  std::stable_sort(out.begin(), out.end(),
                   [&](const ReportFigure* a, const ReportFigure* b) { return number_of(a) < number_of(b); });
  return out;
}

namespace {

// A figure's height on a page at the full text width, with its caption; the text height of a page.
constexpr double handout_margin = 56.0;
double text_height(double page_h) { return page_h - 2 * handout_margin - 20; }
double slot_height(const ReportFigure* f, double page_w) {
  const double text_w = page_w - 2 * handout_margin;
  double aspect = 0.7;
  if (f->figure && f->figure->width_pt > 0) aspect = f->figure->height_pt / f->figure->width_pt;
  const double caption_lines = 1.0 + static_cast<double>(f->caption.size() + f->id.size()) / 130.0;
  return aspect * text_w + 10.4 * caption_lines + 16;
}
double page_height_used(const std::vector<const ReportFigure*>& page, double page_w) {
  double used = 0;
  for (const ReportFigure* f : page) used += slot_height(f, page_w);
  return used;
}

}  // namespace

double handout_slot_height(const ReportFigure* f, double page_w) { return slot_height(f, page_w); }

double handout_page_fill(const std::vector<const ReportFigure*>& page, double page_w, double page_h) {
  return std::min(1.0, page_height_used(page, page_w) / text_height(page_h));
}

std::vector<std::vector<const ReportFigure*>> handout_pages(const std::vector<const ReportFigure*>& figures,
                                                            double page_w, double page_h) {
  const double text_h = text_height(page_h);
  std::vector<std::vector<const ReportFigure*>> pages;
  double used = 0;
  for (const ReportFigure* f : figures) {
    const double h = slot_height(f, page_w);
    if (!pages.empty() && pages.back().size() < 3 && used + h <= text_h * 1.2) {
      pages.back().push_back(f);
      used += h;
    } else {
      pages.push_back({f});
      used = h;
    }
  }
  // No page but the last more than a third empty: a page under two thirds full takes the next page's first
  // figure while all of them still fit shrunk to 5/8 (the figures keep their order).
  for (std::size_t i = 0; i + 1 < pages.size();) {
    const bool under = handout_page_fill(pages[i], page_w, page_h) < 2.0 / 3.0;
    const bool room = pages[i].size() < 3 &&
                      page_height_used(pages[i], page_w) + slot_height(pages[i + 1].front(), page_w) <= text_h * 1.6;
    if (!under || !room) {
      ++i;
      continue;
    }
    pages[i].push_back(pages[i + 1].front());
    pages[i + 1].erase(pages[i + 1].begin());
    if (pages[i + 1].empty()) pages.erase(pages.begin() + static_cast<std::ptrdiff_t>(i + 1));
  }
  return pages;
}

std::vector<std::vector<const ReportFigure*>> fit_handout(std::vector<const ReportFigure*> figures,
                                                          const std::vector<int>& priority, std::size_t max_pages,
                                                          double page_w, double page_h,
                                                          std::vector<const ReportFigure*>& left_out) {
  std::vector<int> rank = priority;
  rank.resize(figures.size(), 2);
  auto pages = handout_pages(figures, page_w, page_h);
  std::vector<std::pair<std::size_t, const ReportFigure*>> dropped;  // (original place, figure)
  std::vector<std::size_t> place(figures.size());
  for (std::size_t i = 0; i < place.size(); ++i) place[i] = i;
  while (pages.size() > max_pages && !figures.empty()) {
    // The last figure of the lowest priority present.
    std::size_t victim = figures.size() - 1;
    for (std::size_t i = figures.size(); i-- > 0;)
      if (rank[i] > rank[victim]) victim = i;
    dropped.emplace_back(place[victim], figures[victim]);
    figures.erase(figures.begin() + static_cast<std::ptrdiff_t>(victim));
    rank.erase(rank.begin() + static_cast<std::ptrdiff_t>(victim));
    place.erase(place.begin() + static_cast<std::ptrdiff_t>(victim));
    pages = handout_pages(figures, page_w, page_h);
  }
  std::sort(dropped.begin(), dropped.end());
  left_out.clear();
  for (const auto& d : dropped) left_out.push_back(d.second);
  return pages;
}

int write_handout(const std::filesystem::path& path, const Study& study, const Comparison& comparison,
                  const FigureSet& figures, const std::string& date, const std::string& commit,
                  std::vector<PdfDocument::PageRecord>* pages_out, const std::vector<SheetBlock>& machine_blocks) {
  RenderOptions options;
  options.dpi = study.figures.dpi;
  PdfDocument doc(path, options, study.handout.width_pt(), study.handout.height_pt());
  doc.set_footer("whirl · " + study.name + " · " + (commit.empty() ? std::string("unknown commit") : commit) + " · " +
                 date);
  // The front sheet is planned for at most two pages; the figure pages get the rest of the budget but the last
  // page. Over
  // budget, the figures that answer neither the comparison nor the paper's figures go first, then the maps.
  const std::vector<const ReportFigure*> shown = handout_figures(study, comparison, figures);
  std::vector<std::string> asked;
  for (const PaperFigureAnswer& a : comparison.paper_figures)
    asked.insert(asked.end(), a.figure_ids.begin(), a.figure_ids.end());
  std::vector<int> priority;
  for (const ReportFigure* f : shown)
    priority.push_back(
        f->section == FigureSection::compare || std::find(asked.begin(), asked.end(), f->id) != asked.end() ? 0
        : f->section == FigureSection::maps                                                                 ? 1
                                                                                                            : 2);
  // The front sheet's real length: laid out once in a scratch document (text only, cheap), with the height its
  // last page has left, where the first figures go (no front-sheet page is left mostly empty).
  const FrontSheet sheet = front_sheet(study, comparison, figures, date, commit, machine_blocks);
  int front_pages = 0;
  double front_room = 0.0;
  {
    const std::filesystem::path scratch = path.parent_path() / (".scratch-" + path.filename().string());
    PdfDocument count(scratch, options, study.handout.width_pt(), study.handout.height_pt());
    count.set_footer("whirl");
    count.add_front_sheet(sheet, true);
    front_room = count.front_sheet_room();
    count.close();
    front_pages = count.page_count();
    std::error_code ignored;
    std::filesystem::remove(scratch, ignored);
  }
  // The figure pages get what the budget leaves after the front sheet and, when the handout does not choose every
  // figure, the last page's list of what it leaves out.
  const auto fit = [&](bool list_page, std::vector<const ReportFigure*>& dropped) {
    const int reserved = front_pages + (list_page ? 1 : 0);
    const std::size_t budget = static_cast<std::size_t>(std::max(0, study.handout.max_pages - reserved));
    auto planned = fit_handout(shown, priority, budget, study.handout.width_pt(), study.handout.height_pt(), dropped);
    // Below the front sheet: the earliest figures that fit there shrunk to no less than 2/3 (a tall one waits for
    // its own page), so the sheet's last page is not left mostly empty.
    std::vector<const ReportFigure*> below;
    double used = 0.0;
    for (std::size_t p = 0; p < planned.size() && p < 2;) {
      bool moved = false;
      for (std::size_t k = 0; k < planned[p].size(); ++k) {
        const double h = handout_slot_height(planned[p][k], study.handout.width_pt());
        if ((used + h) * (2.0 / 3.0) > front_room) continue;
        used += h;
        below.push_back(planned[p][k]);
        planned[p].erase(planned[p].begin() + static_cast<std::ptrdiff_t>(k));
        moved = true;
        break;
      }
      if (planned[p].empty())
        planned.erase(planned.begin() + static_cast<std::ptrdiff_t>(p));
      else if (!moved)
        ++p;
    }
    if (!below.empty()) planned.insert(planned.begin(), below);
    return std::make_pair(planned, !below.empty());
  };
  std::vector<const ReportFigure*> dropped;
  auto planned = fit(shown.size() < figures.figures.size(), dropped);
  if (shown.size() == figures.figures.size() && !dropped.empty())
    planned = fit(true, dropped);  // dropped to fit: the list needs its page too
  const std::vector<std::vector<const ReportFigure*>> pages = std::move(planned.first);
  const bool first_below_sheet = planned.second;
  // Not in the handout: every figure of the page that no handout page draws (those not chosen, those dropped to
  // fit, and any without a drawing), in the page's order.
  std::vector<const ReportFigure*> in_order;
  for (const ReportFigure& f : figures.figures) in_order.push_back(&f);
  const auto number_of = [](const ReportFigure* f) {
    return f->number.size() > 1 ? std::stoi(f->number.substr(1)) : 0;
  };
  std::stable_sort(in_order.begin(), in_order.end(),
                   [&](const ReportFigure* a, const ReportFigure* b) { return number_of(a) < number_of(b); });
  std::vector<std::string> left_out;
  for (const ReportFigure* figure : in_order) {
    const ReportFigure& f = *figure;
    const bool drawn = (f.figure || f.png.size() > 24) &&
                       std::any_of(pages.begin(), pages.end(), [&](const std::vector<const ReportFigure*>& page) {
                         return std::find(page.begin(), page.end(), &f) != page.end();
                       });
    if (!drawn) left_out.push_back(f.number + " " + f.id);
  }
  doc.set_metadata(study.title, study.author.empty() ? "whirl (study " + study.name + ")" : study.author,
                   "whirl design-review handout of study " + study.name + " (" + study.path.filename().string() +
                       "): bifurcation onset of PD and TVS control of an AMB rotor with auxiliary-bearing contact",
                   date);
  doc.add_front_sheet(sheet, first_below_sheet);
  for (const auto& page : pages) {
    std::vector<FigureSlot> slots;
    for (const ReportFigure* f : page) {
      FigureSlot slot;
      slot.number = f->number;
      slot.caption = f->caption + " [" + f->id + "]";
      if (f->figure) {
        slot.figure = &*f->figure;
      } else if (f->png.size() > 24) {
        // The image's pixel size is big-endian in the PNG's IHDR (bytes 16–23).
        auto be32 = [&](std::size_t at) {
          return (static_cast<unsigned char>(f->png[at]) << 24) | (static_cast<unsigned char>(f->png[at + 1]) << 16) |
                 (static_cast<unsigned char>(f->png[at + 2]) << 8) | static_cast<unsigned char>(f->png[at + 3]);
        };
        slot.png = f->png;
        slot.png_width = be32(16);
        slot.png_height = be32(20);
      } else {
        continue;
      }
      slots.push_back(std::move(slot));
    }
    if (!slots.empty()) doc.add_figures_page(slots);
  }
  // The last page: what the handout leaves out (the only page that may be mostly empty).
  const int total_pages =
      front_pages + static_cast<int>(pages.size()) - (first_below_sheet ? 1 : 0) + (left_out.empty() ? 0 : 1);
  if (auto omitted = left_out_block(study, left_out, figures.figures.size(), total_pages)) {
    FrontSheet last;
    last.font_family = study.figures.font;
    last.blocks.push_back(std::move(*omitted));
    doc.add_front_sheet(last);
  }
  doc.close();
  if (pages_out) *pages_out = doc.pages();
  return doc.page_count();
}

}  // namespace whirl
