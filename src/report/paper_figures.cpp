#include "report/paper_figures.hpp"

#include <algorithm>
#include <cmath>

#include "base/number_text.hpp"
#include "figure/naming.hpp"
#include "report/comparison.hpp"
#include "report/units_text.hpp"

namespace whirl {

namespace {

const DetailResult* detail_at(const ControllerResults& r, double omega) {
  for (const DetailResult& d : r.details)
    if (d.speed.Omega == omega) return &d;
  return nullptr;
}

std::string reason_at(const Study& study, double omega) {
  for (std::size_t i = 0; i < study.detail.speeds.size() && i < study.detail.reasons.size(); ++i)
    if (study.detail.speeds[i] == omega) return study.detail.reasons[i];
  return "";
}

void answer_bifurcation(PaperFigureAnswer& a, const std::vector<ClaimVerdict>& claims) {
  const std::string& c = a.figure.controller;
  a.figure_ids = {figure_stem(c, FigureKind::bifurcation_x), figure_stem(c, FigureKind::bifurcation_y),
                  compare_stem(FigureKind::regimes)};
  int total = 0, reproduced = 0, partly = 0;
  for (const ClaimVerdict& v : claims) {
    if (v.claim.controller != c) continue;
    ++total;
    if (v.verdict == Verdict::reproduced) ++reproduced;
    if (v.verdict == Verdict::partly_reproduced) ++partly;
  }
  if (total == 0) {
    a.verdict = Verdict::shown;
    a.found = "the study states no regime of this figure";
    return;
  }
  a.verdict = reproduced == total       ? Verdict::reproduced
              : reproduced + partly > 0 ? Verdict::partly_reproduced
                                        : Verdict::not_found;
  a.found = std::to_string(reproduced) + " of the " + std::to_string(total) +
            " regimes the paper reads off it reproduced" +
            (partly ? ", " + std::to_string(partly) + " partly" : std::string());
}

void answer_detail(PaperFigureAnswer& a, const Study& study, const ControllerResults& r) {
  const double omega = *a.figure.omega;
  const std::string& c = a.figure.controller;
  a.reason = reason_at(study, omega);
  const DetailResult* d = detail_at(r, omega);
  if (!d) {
    a.verdict = Verdict::not_found;
    a.found = "no detail run at this speed";
    return;
  }
  a.our_class = d->speed.classification.response;
  const bool struck = d->speed.section.empty();
  if (struck) {
    a.strike_tau = d->speed.end_tau;
    // No steady orbit: the orbit up to the strike and r(τ) answer every detail figure.
    a.figure_ids = {figure_stem(c, FigureKind::orbit, omega), figure_stem(c, FigureKind::radius, omega)};
    a.found = a.our_class->label() + " at τ = " + time_text(d->speed.end_tau, study.units, 1) +
              ": no steady orbit, spectrum or Poincaré map; "
              "the orbit up to the strike and r(τ) instead";
  } else {
    switch (a.figure.shows) {
      case PaperFigureShows::orbit:
        a.figure_ids = {figure_stem(c, FigureKind::orbit, omega), figure_stem(c, FigureKind::orbit_3d, omega)};
        break;
      case PaperFigureShows::spectrum:
        a.figure_ids = {figure_stem(c, FigureKind::spectrum, omega), figure_stem(c, FigureKind::full_spectrum, omega)};
        break;
      case PaperFigureShows::poincare: a.figure_ids = {figure_stem(c, FigureKind::poincare, omega)}; break;
      case PaperFigureShows::bifurcation: break;
    }
    a.found = a.our_class->label();
    if (!d->peaks.empty()) {
      const std::size_t strong = strong_lines(d->peaks).size();
      a.found += ", " + std::to_string(strong) + " spectral line" + (strong == 1 ? "" : "s") + " within " +
                 fixed(strong_line_db, 0) + " dB of the strongest";
    }
  }
  if (!a.figure.cls)
    a.verdict = Verdict::shown;
  else
    a.verdict = d->speed.classification.response == *a.figure.cls ? Verdict::reproduced : Verdict::not_found;
  if (a.verdict != Verdict::not_found || !a.figure.cls) return;
  // Where ours shows what the paper shows here: the nearest detail speed with the paper's class.
  const DetailResult* also = nullptr;
  for (const DetailResult& other : r.details)
    if (other.speed.classification.response == *a.figure.cls && !other.speed.section.empty() &&
        (!also || std::abs(other.speed.Omega - omega) < std::abs(also->speed.Omega - omega)))
      also = &other;
  if (!also) return;
  const double w = also->speed.Omega;
  a.also_omega = w;
  switch (a.figure.shows) {
    case PaperFigureShows::orbit: a.also_ids = {figure_stem(c, FigureKind::orbit, w)}; break;
    case PaperFigureShows::spectrum:
      a.also_ids = {figure_stem(c, FigureKind::spectrum, w), figure_stem(c, FigureKind::full_spectrum, w)};
      break;
    case PaperFigureShows::poincare: a.also_ids = {figure_stem(c, FigureKind::poincare, w)}; break;
    case PaperFigureShows::bifurcation: break;
  }
}

}  // namespace

std::vector<PaperFigureAnswer> answer_paper_figures(const Study& study, const StudyResults& results,
                                                    const std::vector<ClaimVerdict>& claims) {
  std::vector<PaperFigureAnswer> out;
  for (const PaperFigure& f : study.paper.figures) {
    const auto r = std::find_if(results.controllers.begin(), results.controllers.end(),
                                [&](const ControllerResults& c) { return c.spec.name == f.controller; });
    if (r == results.controllers.end()) continue;
    PaperFigureAnswer a;
    a.figure = f;
    a.label = r->spec.label;
    if (f.shows == PaperFigureShows::bifurcation)
      answer_bifurcation(a, claims);
    else
      answer_detail(a, study, *r);
    out.push_back(std::move(a));
  }
  return out;
}

}  // namespace whirl
