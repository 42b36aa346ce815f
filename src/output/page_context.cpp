#include "output/page_context.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>

#include "base/check.hpp"
#include "base/number_text.hpp"
#include "figure/naming.hpp"
#include "output/data_uri.hpp"
#include "output/page_media.hpp"
#include "output/report_figures.hpp"
#include "output/summary.hpp"
#include "pipeline/map_stage.hpp"
#include "report/bifurcation_text.hpp"
#include "report/method.hpp"
#include "report/status.hpp"
#include "report/units_text.hpp"

#include <algorithm>

namespace whirl {

namespace {

// The page's figure, lighter than its file (page_media.hpp): path data at 0.1 pt without repeated strokes,
// raster layers at 2 pixels per point, a 3D image at most page_image_pixels wide.
constexpr int page_image_pixels = 800;
// What the page embeds of its data tables at most (base64 bytes).
constexpr std::size_t page_table_budget = 384 << 10;

std::string page_png(const std::string& png) {
  if (png.size() < 24) return png;
  const auto be32 = [&](std::size_t at) {
    return (static_cast<unsigned>(static_cast<unsigned char>(png[at])) << 24) |
           (static_cast<unsigned>(static_cast<unsigned char>(png[at + 1])) << 16) |
           (static_cast<unsigned>(static_cast<unsigned char>(png[at + 2])) << 8) |
           static_cast<unsigned>(static_cast<unsigned char>(png[at + 3]));
  };
  const double width = be32(16);  // the IHDR's width
  return width > page_image_pixels ? downscale_png(png, page_image_pixels / width) : png;
}

nlohmann::json figure_entry(const ReportFigure& f, TableEmbedder& tables) {
  const TableLink link = tables.link("data/" + f.id + ".csv", f.csv);
  const bool embed = !f.csv.empty() && !link.beside;
  return {
      {"id", f.id},
      {"number", f.number},
      {"caption", f.caption},
      {"alt", f.caption.substr(0, f.caption.find(". ") == std::string::npos ? f.caption.size() : f.caption.find(". "))},
      {"svg", f.svg.empty() ? std::string() : shrink_svg_images(compact_svg_paths(f.svg), 2.0)},
      {"png", f.svg.empty() && !f.png.empty() ? data_uri("image/png", page_png(f.png)) : ""},
      {"csv_href", embed ? link.href : ""},
      {"csv_name", embed ? link.download : ""},
      {"csv_file", f.csv.empty() ? "" : "data/" + f.id + ".csv"},
      {"file", "figures/" + f.id + (f.svg.empty() ? ".png" : ".svg")}};
}

const char* status_class(FindingStatus s) {
  switch (s) {
    case FindingStatus::reproduced: return "reproduced";
    case FindingStatus::partly: return "partial";
    case FindingStatus::differs: return "not-found";
    case FindingStatus::beyond_paper: break;
  }
  return "beyond";
}

// With the study's units each band has its rpm beside it (report/units_text.hpp).
std::string bands_text(const std::vector<SpeedBand>& bands, const std::optional<PhysicalUnits>& u) {
  if (bands.empty()) return "—";
  std::string out;
  for (const SpeedBand& b : bands) out += (out.empty() ? "" : ", ") + speed_band_text(b.from, b.to, u, 3);
  return out;
}

const ReportFigure* find_figure(const FigureSet& figures, const std::string& id) {
  for (const ReportFigure& f : figures.figures)
    if (f.id == id) return &f;
  return nullptr;
}

std::string ranges_text(const std::vector<OmegaRange>& ranges) {
  if (ranges.empty()) return "none";
  std::string out;
  for (const OmegaRange& r : ranges) out += (out.empty() ? "" : ", ") + fixed(r.lo, 4) + "–" + fixed(r.hi, 4);
  return out;
}

// The onset table of the summary and the delay it measures.
nlohmann::json summary_section(const Comparison& cmp, const std::optional<PhysicalUnits>& u) {
  nlohmann::json rows = nlohmann::json::array();
  for (const OnsetComparison& o : cmp.onsets)
    rows.push_back({{"label", o.label},
                    {"name", o.controller},
                    {"onset_up", o.up ? speed_text(*o.up, u, 4) : "none"},
                    {"onset_down", o.down ? speed_text(*o.down, u, 4) : "—"},
                    {"paper_onset", o.paper ? fixed(*o.paper, 2) : "—"},
                    {"difference", o.difference ? signed_fixed(*o.difference, 4) : "—"},
                    {"class_after", o.beyond.empty() ? (o.class_after.empty() ? "—" : o.class_after) : o.beyond}});
  nlohmann::json delay = nullptr;
  if (cmp.delay)
    delay = {{"ours", fixed(*cmp.delay, 4) +
                          (u ? " (" + digit_groups(std::llround(u->rpm(*cmp.delay))) + " rpm)" : std::string())},
             {"paper", cmp.paper_delay ? fixed(*cmp.paper_delay, 2) : "—"},
             {"difference", cmp.delay_difference ? signed_fixed(*cmp.delay_difference, 4) : "—"}};
  // The split sentence is already among the summary sentences; the template's separate slot stays empty.
  const nlohmann::json mean_gain = nullptr;
  const nlohmann::json sentences = cmp.sentences;
  return {{"rows", rows}, {"delay", delay}, {"sentences", sentences}, {"mean_gain", mean_gain}};
}

// "the bifurcation diagrams zoomed to each controller's onset window (PD 0.38 ≤ Ω ≤ 0.8, TVS 0.62 ≤ Ω ≤ 0.84) and
// the regime strip to 0.38 ≤ Ω ≤ 0.8": the windows the paper figure set drew (output/paper_figure_set.cpp).
std::string paper_set_windows_text(const Study& study, const Comparison& cmp) {
  if (study.figures.windows.empty()) return "";
  const auto& first = study.figures.windows.front();
  const auto window_text = [](double lo, double hi) { return format_omega(lo) + " ≤ Ω ≤ " + format_omega(hi); };
  std::string each;
  for (const OnsetComparison& o : cmp.onsets) {
    const Extent w = onset_window(study.figures.windows, o.up).value_or(Extent{first[0], first[1]});
    each += (each.empty() ? "" : ", ") + o.label + " " + window_text(w.lo, w.hi);
  }
  return "the bifurcation diagrams zoomed to each controller's onset window (" + each + ") and the regime strip to " +
         window_text(first[0], first[1]);
}

nlohmann::json claims_rows(const Comparison& cmp, const std::optional<PhysicalUnits>& u) {
  nlohmann::json claims = nlohmann::json::array();
  for (const ClaimVerdict& v : cmp.claims) {
    const std::string cls = v.claim.cls.synchronous() ? "synchronous (period-1)" : v.claim.cls.label();
    claims.push_back({{"controller", v.label},
                      {"claim", cls + " for " + speed_interval_text(v.claim.from, v.claim.to, u)},
                      {"source", v.claim.source},
                      {"verdict", to_string(v.verdict)},
                      {"verdict_class", css_class(v.verdict)},
                      {"found", v.found + " of " + std::to_string(v.speeds) + " speeds"}});
  }
  return claims;
}

nlohmann::json finding_rows(const Comparison& cmp) {
  nlohmann::json findings = nlohmann::json::array();
  for (std::size_t i = 0; i < cmp.findings.size(); ++i) {
    const Finding& f = cmp.findings[i];
    findings.push_back({{"rank", i + 1},
                        {"id", f.id},
                        {"status", to_string(f.status)},
                        {"status_class", status_class(f.status)},
                        {"sentence", f.sentence},
                        {"lead", f.lead}});
  }
  return findings;
}

nlohmann::json envelope_rows(const Comparison& cmp, const std::optional<PhysicalUnits>& u) {
  nlohmann::json envelope = nlohmann::json::array();
  for (const ControllerEnvelope& e : cmp.envelope)
    for (const DirectionEnvelope& d : e.directions)
      envelope.push_back({{"controller", e.label},
                          {"name", e.controller},
                          {"direction", to_string(d.direction)},
                          {"synchronous", bands_text(d.synchronous, u)},
                          {"non_synchronous", bands_text(d.non_synchronous, u)},
                          {"struck", bands_text(d.struck, u)},
                          {"coexisting", e.census ? coexisting_safe_text(*e.census, d.struck, u) : std::string()},
                          {"struck_width", fixed(d.width(Regime::struck), 2)}});
  return envelope;
}

nlohmann::json census_rows(const Comparison& cmp, const std::optional<PhysicalUnits>& u) {
  nlohmann::json rows = nlohmann::json::array();
  for (const ControllerEnvelope& e : cmp.envelope)
    if (e.census)
      rows.push_back({{"controller", e.label},
                      {"name", e.controller},
                      {"safe", census_bands_text(*e.census, EnvelopeVerdict::safe, u)},
                      {"partly", census_bands_text(*e.census, EnvelopeVerdict::safe_if_reached, u)},
                      {"worst", worst_unsafe_text(*e.census, u)},
                      {"none", census_bands_text(*e.census, EnvelopeVerdict::no_safe_attractor, u)},
                      {"starts", e.census->starts},
                      {"position_radius", fixed(e.census->position_radius, 2)},
                      {"velocity_bound", fixed(e.census->velocity_bound, 2)}});
  return rows;
}

nlohmann::json hysteresis_rows(const Comparison& cmp, const std::optional<PhysicalUnits>& u) {
  nlohmann::json hysteresis = nlohmann::json::array();
  for (const ControllerEnvelope& e : cmp.envelope)
    for (const HysteresisBand& h : e.hysteresis)
      hysteresis.push_back({{"controller", e.label},
                            {"band", speed_band_text(h.from, h.to, u, 3)},
                            {"up", to_string(h.up)},
                            {"down", to_string(h.down)}});
  return hysteresis;
}

nlohmann::json paper_figure_rows(const Comparison& cmp, const FigureSet& figures,
                                 const std::optional<PhysicalUnits>& u) {
  nlohmann::json paper_figures = nlohmann::json::array();
  for (const PaperFigureAnswer& a : cmp.paper_figures) {
    nlohmann::json ours = nlohmann::json::array();
    for (const std::string& id : a.figure_ids)
      if (const ReportFigure* f = find_figure(figures, id)) ours.push_back({{"id", id}, {"number", f->number}});
    nlohmann::json also = nlohmann::json::array();
    for (const std::string& id : a.also_ids)
      if (const ReportFigure* f = find_figure(figures, id)) also.push_back({{"id", id}, {"number", f->number}});
    nlohmann::json journal = nlohmann::json::array();  // the paper figure set's files (figures/paper/)
    for (const PaperSetFile& p : figures.paper_set)
      if (p.paper == a.figure.number) journal.push_back({{"stem", p.stem}});
    paper_figures.push_back({{"number", a.figure.number},
                             {"caption", a.figure.caption},
                             {"controller", a.label},
                             {"omega", a.figure.omega ? omega_text(*a.figure.omega, u) : "sweep"},
                             {"paper_class", a.figure.cls ? a.figure.cls->label() : "—"},
                             {"verdict", to_string(a.verdict)},
                             {"verdict_class", css_class(a.verdict)},
                             {"found", a.found},
                             {"reason", a.reason},
                             {"ours", ours},
                             {"also_omega", a.also_omega ? omega_text(*a.also_omega, u) : ""},
                             {"also", also},
                             {"journal", journal}});
  }
  return paper_figures;
}

// The figures of one section of the page; `omega`: only those of that detail speed (none: the sweep-level ones).
// `controller`: a controller's own section (its name), else the shared `section`.
nlohmann::json section_figures(const FigureSet& figures, TableEmbedder& tables, FigureSection section,
                               const std::string& controller = {}, std::optional<double> omega = std::nullopt) {
  nlohmann::json list = nlohmann::json::array();
  for (const ReportFigure& f : figures.figures)
    if (f.section == section && f.controller == controller && (omega ? f.omega && *f.omega == *omega : !f.omega))
      list.push_back(figure_entry(f, tables));
  return list;
}

// A folded group's summary line: "9 figures — bifurcation-x, bifurcation-y, multipliers, …" (the kinds, from the
// ids without the group's prefix and speed).
std::string figures_summary(const nlohmann::json& entries, const std::string& prefix) {
  std::string kinds;
  for (const nlohmann::json& e : entries) {
    std::string id = e["id"].get<std::string>();
    if (id.starts_with(prefix + "-")) id = id.substr(prefix.size() + 1);
    const std::size_t digit = id.find_first_of("0123456789");
    if (digit != std::string::npos && digit > 0 && id[digit - 1] == '-') id = id.substr(0, digit - 1);
    kinds += (kinds.empty() ? "" : ", ") + id;
  }
  return std::to_string(entries.size()) + (entries.size() == 1 ? " figure" : " figures") + " — " + kinds;
}

// With the study's units, a detail run's size in the machine's terms: "Largest radius 0.523 (262 µm) against the
// clearance c = 0.5 (250 µm); in contact 34% of the recorded time." Empty without units (the page stays as it was).
std::string orbit_size_text(const Study& study, const DetailResult& d) {
  if (!study.units) return "";
  const bool struck = d.speed.classification.response.kind == ResponseKind::struck_stator;
  const std::string size = "Largest radius " + length_text(d.speed.max_radius, study.units) +
                           (struck ? " up to the strike" : "") +
                           " against the clearance c = " + length_text(study.rotor.clearance, study.units, 2);
  if (struck) return size + ".";
  return size + "; in contact " + fixed(100.0 * d.speed.contact_fraction, 0) + "% of the recorded time.";
}

nlohmann::json detail_rows(const Study& study, const ControllerResults& r, const FigureSet& figures,
                           TableEmbedder& tables) {
  nlohmann::json details = nlohmann::json::array();
  for (const DetailResult& d : r.details) {
    std::string reason;
    for (std::size_t k = 0; k < study.detail.speeds.size() && k < study.detail.reasons.size(); ++k)
      if (study.detail.speeds[k] == d.speed.Omega) reason = study.detail.reasons[k];
    details.push_back(
        {{"omega", format_omega(d.speed.Omega)},
         {"omega_text", omega_text(d.speed.Omega, study.units)},
         {"class", d.speed.classification.response.label()},
         {"reason", reason},
         {"anchor", r.spec.name + "-" + format_omega(d.speed.Omega)},
         {"evidence", d.speed.classification.evidence},
         {"orbit_size", orbit_size_text(study, d)},
         {"figures", section_figures(figures, tables, FigureSection::controller, r.spec.name, d.speed.Omega)}});
    details.back()["figures_summary"] = figures_summary(details.back()["figures"], r.spec.name);
  }
  return details;
}

std::string onset_text(const ControllerResults& r, const std::optional<PhysicalUnits>& units) {
  std::string text;
  for (std::size_t i = 0; i < r.chains.size(); ++i) {
    const Onset& o = r.onsets[i];
    text += std::string(text.empty() ? "" : " ") + to_string(r.chains[i].spec.direction) + "ward sweep: " +
            (o.found ? "synchronous up to Ω = " + fixed(o.last_synchronous, 4) + ", onset refined to " +
                           speed_text(o.refined, units, 4) + " (" + o.after.label() + " beyond)."
                     : "synchronous over the whole sweep.");
  }
  return text;
}

nlohmann::json bifurcation_rows(const ControllerResults& r) {
  nlohmann::json list = nlohmann::json::array();
  if (r.stability)
    for (const Bifurcation& b : r.stability->bifurcations)
      list.push_back(
          {{"omega", fixed(b.Omega, 4)},
           {"type", bifurcation_type_name(b.type)},
           {"note", bifurcation_note(b) + " (crossing multiplier " + fixed(b.multiplier.real(), 4) +
                        (b.multiplier.imag() < 0 ? " − " : " + ") + fixed(std::abs(b.multiplier.imag()), 4) + "i)"}});
  return list;
}

nlohmann::json controller_section(const Study& study, const ControllerResults& r, const FigureSet& figures,
                                  TableEmbedder& tables) {
  nlohmann::json mathieu = nullptr;
  if (!r.mathieu.points.empty())
    mathieu = {{"verdict", r.mathieu.stable ? "stable at every sweep speed" : "unstable over part of the sweep"},
               {"max_multiplier",
                fixed(r.mathieu.max_multiplier, 4) + " at Ω = " + speed_text(r.mathieu.Omega_at_max, study.units, 4)},
               {"unstable_ranges", ranges_text(r.mathieu.unstable_ranges)}};
  const nlohmann::json sweep_figures = section_figures(figures, tables, FigureSection::controller, r.spec.name);
  return {{"name", r.spec.name},
          {"label", r.spec.label},
          {"kind", kind_description(r.spec.gains.kind)},
          {"gains", gains_text(r.spec)},
          {"calibrated", r.spec.calibrated},
          {"onset_text", onset_text(r, study.units)},
          {"figures", sweep_figures},
          {"figures_summary", figures_summary(sweep_figures, r.spec.name)},
          {"details", detail_rows(study, r, figures, tables)},
          {"mathieu", mathieu},
          {"bifurcations", bifurcation_rows(r)}};
}

nlohmann::json comparison_section(const StudyResults& results, const FigureSet& figures, TableEmbedder& tables) {
  nlohmann::json comparison_figures = nlohmann::json::array();
  for (const ReportFigure& f : figures.figures)
    if (f.section == FigureSection::compare) comparison_figures.push_back(figure_entry(f, tables));
  nlohmann::json intervals = nlohmann::json::array();
  for (const ControllerResults& r : results.controllers)
    for (const ChainResult& chain : r.chains)
      for (const RegimeInterval& iv : regime_intervals(chain))
        intervals.push_back({{"controller", r.spec.label},
                             {"direction", to_string(chain.spec.direction)},
                             {"from", fixed(iv.from, 4)},
                             {"to", fixed(iv.to, 4)},
                             {"class", iv.response.label()}});
  return {{"figures", comparison_figures}, {"intervals", intervals}, {"intervals_count", intervals.size()}};
}

// Maps (docs/maps.md): their figures, and what moves the onset, computed from them.
nlohmann::json maps_section(const Study& study, const StudyResults& results, const Comparison& cmp,
                            const FigureSet& figures, TableEmbedder& tables) {
  nlohmann::json map_figures = nlohmann::json::array(), map_rows = nlohmann::json::array();
  for (const ReportFigure& f : figures.figures)
    if (f.section == FigureSection::maps) map_figures.push_back(figure_entry(f, tables));
  for (const MapResult& map : results.maps)
    for (Direction d : map.spec.directions) {
      const OnsetSlope fit = onset_slope(map.chains, d);
      int found = 0;
      for (const MapChain& c : map.chains) found += c.direction == d && c.onset.found ? 1 : 0;
      map_rows.push_back(
          {{"controller", study.find_controller(map.spec.controller)->label},
           {"key", map.spec.param.key},
           {"direction", to_string(d)},
           {"range", decimal_text(map.spec.rows.front().value) + "–" + decimal_text(map.spec.rows.back().value)},
           {"rows", std::to_string(found) + " of " + std::to_string(map.spec.rows.size())},
           {"slope", std::isfinite(fit.slope) ? fixed(fit.slope, 4) : "—"}});
    }
  const auto& attribution = cmp.map_attribution;
  return {{"has_maps", !results.maps.empty()},
          {"figures", map_figures},
          {"figures_summary", figures_summary(map_figures, "")},
          {"rows", map_rows},
          // With the PD-mean control case the steps' shifts are its (the findings'): the maps give their slopes.
          {"attribution", !attribution ? ""
                          : cmp.split  ? attribution->result.slopes_sentence +
                                            " What the step from PD to TVS buys is measured directly, by the " +
                                            cmp.split->mean_gain_label + " control case (Findings)."
                                      : attribution->result.sentence}};
}

// The integration work of each chain, beside the Method section's settings.
nlohmann::json event_rows(const StudyResults& results) {
  nlohmann::json events = nlohmann::json::array();
  for (const ControllerResults& r : results.controllers)
    for (const ChainResult& chain : r.chains) {
      IntegrationStats total;
      for (const SpeedResult& s : chain.speeds) total += s.stats;
      events.push_back({{"controller", r.spec.label},
                        {"direction", to_string(chain.spec.direction)},
                        {"speeds", std::to_string(chain.speeds.size())},
                        {"steps", digit_groups(total.steps)},
                        {"rhs", digit_groups(total.rhs_evaluations)},
                        {"events", digit_groups(total.events)},
                        {"seconds", fixed(chain.seconds, 2)}});
    }
  return events;
}

nlohmann::json provenance_rows(const StudyResults& results, const Provenance& provenance) {
  nlohmann::json prov =
      nlohmann::json::array({{{"name", "whirl version"}, {"value", provenance.version}},
                             {{"name", "git commit"}, {"value", provenance.commit}},
                             {{"name", "date (UTC)"}, {"value", provenance.date}},
                             {{"name", "machine"}, {"value", provenance.machine}},
                             {{"name", "threads"}, {"value", std::to_string(provenance.threads)}},
                             {{"name", "cache hits"}, {"value", std::to_string(results.cache_hits)}}});
  // Say which stages ran and which were read back from the cache: "sweeps 0.00 s" alone reads as a bug.
  for (const auto& [stage, s] : provenance.seconds) {
    std::string value = fixed(s, 2) + " s";
    if (auto c = results.cached.find(stage); c != results.cached.end()) {
      const auto [hits, total] = c->second;
      value += hits == 0       ? ", computed"
               : hits == total ? ", all " + std::to_string(total) + " from the cache"
                               : ", " + std::to_string(hits) + " of " + std::to_string(total) +
                                     " from the cache, the rest computed";
    } else if (stage == "onsets" && results.cached.count("sweeps") && results.cached.at("sweeps").first > 0) {
      value += ", cached with their sweeps";
    }
    prov.push_back({{"name", "wall time: " + stage}, {"value", value}});
  }
  return prov;
}

nlohmann::json download_rows(const Study& study, const StudyResults& results, const FigureSet& figures,
                             const std::string& summary_text, TableEmbedder& tables) {
  const TableLink summary = tables.link("summary.json", summary_text, "application/json");
  nlohmann::json downloads = nlohmann::json::array({{{"name", "summary.json"},
                                                     {"href", summary.href},
                                                     {"download", summary.download},
                                                     {"size", byte_size_text(summary_text.size())},
                                                     {"what", "every number of this report"},
                                                     {"beside", summary.beside}},
                                                    {{"name", study.path.filename().string()},
                                                     {"href", data_uri("application/toml", study.text)},
                                                     {"download", study.path.filename().string()},
                                                     {"size", byte_size_text(study.text.size())},
                                                     {"what", "the study file"},
                                                     {"beside", false}}});
  // Every data file: embedded when small (compressed when larger), else linked beside the page (and the link
  // says so). A table held only on disk (bytes beyond what the figure writer keeps) can only be beside.
  auto data_file = [&](const std::string& name, std::size_t bytes, const std::string& text, const std::string& what) {
    const TableLink link = tables.link("data/" + name, text.size() == bytes ? std::string_view(text) : "");
    downloads.push_back({{"name", "data/" + name},
                         {"href", link.href},
                         {"download", link.download},
                         {"size", byte_size_text(bytes)},
                         {"what", what},
                         {"beside", link.beside}});
  };
  // The sweep and branch tables as the figure writer wrote them: their sizes (and, when small, their text).
  auto table = [&](const std::string& file, const std::string& what) {
    const DataTable* t = figures.find_table(file);
    WHIRL_ASSERT(t, "the figure writer writes every sweep and branch table");
    data_file(file, t->bytes, t->text, what);
  };
  for (const ControllerResults& r : results.controllers) {
    for (const ChainResult& chain : r.chains)
      table(sweep_table_stem(r.spec.name, to_string(chain.spec.direction)) + ".csv",
            r.spec.label + " " + to_string(chain.spec.direction) + "ward sweep: every section point");
    if (r.stability && r.stability->ran)
      table(branch_table_stem(r.spec.name) + ".csv",
            r.spec.label + " continued branches: every arc point, its largest |multiplier| and stability");
  }
  // A figure's data is offered once, under the figure (the same link, not a second copy of its bytes).
  for (const ReportFigure& f : figures.figures) {
    if (f.csv.empty()) continue;
    const TableLink link = tables.link("data/" + f.id + ".csv", f.csv);
    downloads.push_back(
        {{"name", "data/" + f.id + ".csv"},
         {"href", link.beside ? link.href : "#fig-" + f.id},
         {"download", ""},
         {"size", byte_size_text(f.csv.size())},
         {"what", "the data of Figure " + f.number + (link.beside ? "" : " (its download is under the figure)")},
         {"beside", link.beside}});
  }
  return downloads;
}

// Every figure by number, the comparison's first: the page's list of figures.
nlohmann::json figure_list_rows(const FigureSet& figures) {
  nlohmann::json figure_list = nlohmann::json::array();
  for (const bool compare : {true, false})
    for (const ReportFigure& f : figures.figures) {
      if (compare != (f.section == FigureSection::compare)) continue;
      figure_list.push_back({{"id", f.id}, {"number", f.number}});
    }
  std::sort(figure_list.begin(), figure_list.end(), [](const nlohmann::json& a, const nlohmann::json& b) {
    return std::stoi(a["number"].get<std::string>().substr(1)) < std::stoi(b["number"].get<std::string>().substr(1));
  });
  return figure_list;
}

// The checks the study lists in [[paper.expected_failures]], with their reason and what this run found.
nlohmann::json expected_failure_rows(const Study& study, const Comparison& cmp) {
  nlohmann::json rows = nlohmann::json::array();
  if (study.paper.expected_failures.empty()) return rows;
  for (const Check& c : cmp.status.checks) {
    if (c.expected_reason.empty()) continue;
    const bool as_expected = c.status == CheckStatus::expected_fail;
    rows.push_back({{"id", c.id},
                    {"name", c.name},
                    {"reason", c.expected_reason},
                    {"status", as_expected                                ? "failed as expected"
                               : c.status == CheckStatus::unexpected_pass ? "passed: remove it from expected_failures"
                                                                          : "not compared"},
                    {"status_class", as_expected ? "partial" : "not-found"},
                    {"detail", c.detail}});
  }
  return rows;
}

// Which files beside the page hold what the page does not carry: the tables too large to embed.
std::string data_beside_text(const nlohmann::json& downloads) {
  int beside = 0;
  std::string names;
  for (const nlohmann::json& d : downloads)
    if (d.value("beside", false)) {
      if (beside < 3) names += (names.empty() ? "" : ", ") + d["name"].get<std::string>();
      ++beside;
    }
  std::string text =
      "the report folder holds every figure in figures/ (PNG, SVG, PDF) and every table in full in data/ (CSV). ";
  if (beside == 0) return text + "This page embeds every table too (compressed ones download as .csv.gz).";
  return text + std::to_string(beside) + " table" + (beside > 1 ? "s are" : " is") +
         " only there, too large to embed (" + names + (beside > 3 ? ", …" : "") +
         ": see Downloads); the others are embedded in this page (compressed ones download as .csv.gz).";
}

}  // namespace

nlohmann::json page_context(const Study& study, const StudyResults& results, const Comparison& cmp,
                            const FigureSet& figures, const Provenance& provenance, const std::string& summary_text) {
  // What the page embeds of its tables, within one budget: the comparison's first, then summary.json and the
  // sweep tables, then each controller's, then the maps'; the rest stays beside the page, and the page says so.
  TableEmbedder tables(page_table_budget);
  const nlohmann::json comparison = comparison_section(results, figures, tables);
  nlohmann::json downloads = download_rows(study, results, figures, summary_text, tables);
  nlohmann::json controllers = nlohmann::json::array();
  for (const ControllerResults& r : results.controllers)
    controllers.push_back(controller_section(study, r, figures, tables));
  const nlohmann::json maps = maps_section(study, results, cmp, figures, tables);
  nlohmann::json missing = nlohmann::json::array();
  for (const MissingFigure& m : figures.missing) missing.push_back({{"figure", m.file}, {"reason", m.reason}});
  nlohmann::json parameters = nlohmann::json::array();
  for (const ParameterRow& p : parameter_rows(study))
    parameters.push_back({{"symbol", p.symbol}, {"key", p.key}, {"value", p.value}, {"source", p.source}});
  // The Method section: the same facts docs/numerics.md tabulates (tests/report/method_test.cpp).
  nlohmann::json solver = nlohmann::json::array();
  for (const MethodFact& f : method_facts(study))
    solver.push_back({{"id", f.id}, {"stage", f.stage}, {"name", f.setting}, {"value", f.value}});
  const StatusLine status = status_line(cmp.status);
  const std::string beside = data_beside_text(downloads);
  return {
      {"title", study.title},
      {"status", {{"word", status.word}, {"counts", status.counts}, {"reason", status.reason}, {"css", status.css}}},
      {"data_beside", beside},
      {"description", study.description},
      {"study_name", study.name},
      {"notice", study.notice},
      {"findings", finding_rows(cmp)},
      {"envelope", envelope_rows(cmp, study.units)},
      {"census", census_rows(cmp, study.units)},
      {"census_starts", study.attractors.census.starts},
      {"census_radius", fixed(study.attractors.census.position_radius, 2)},
      {"census_velocity", fixed(study.attractors.census.velocity_bound, 2)},
      {"hysteresis", hysteresis_rows(cmp, study.units)},
      {"paper_figures", paper_figure_rows(cmp, figures, study.units)},
      {"has_paper_set", !figures.paper_set.empty()},
      {"paper_set_window", paper_set_windows_text(study, cmp)},
      {"figure_list", figure_list_rows(figures)},
      {"generated", provenance.date},
      {"summary", summary_section(cmp, study.units)},
      {"claims", claims_rows(cmp, study.units)},
      {"expected_failures", expected_failure_rows(study, cmp)},
      {"controllers", controllers},
      {"comparison", comparison},
      {"maps", maps},
      {"transient_figures", section_figures(figures, tables, FigureSection::transients)},
      {"has_transient_figures", !section_figures(figures, tables, FigureSection::transients).empty()},
      {"missing_3d", missing},
      {"notes", figures.notes},
      {"parameters", parameters},
      {"solver", solver},
      {"events", event_rows(results)},
      {"study_text", study.text},
      {"overrides", study.overrides},
      {"provenance", provenance_rows(results, provenance)},
      {"downloads", downloads},
      {"downloads_count", downloads.size()}};
}

}  // namespace whirl
