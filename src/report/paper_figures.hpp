// The paper's figures answered by ours: for each [[paper.figures]] entry, which of our figures show the same
// thing, and whether what we see there is what the paper reads off its figure. Where the paper's case is a
// struck rotor in our run (no steady orbit), the answer is the path to the strike.
#pragma once

#include "figure/naming.hpp"

#include <optional>
#include <string>
#include <vector>

#include "pipeline/runs.hpp"
#include "report/verdict.hpp"
#include "study/study.hpp"

namespace whirl {

struct ClaimVerdict;

struct PaperFigureAnswer {  // filled by report/paper_figures.cpp, one per paper figure
  PaperFigure figure;
  std::string label;                       // the controller's display label
  Verdict verdict = Verdict::not_found;    // shown: the figure claims no class
  std::string found;                       // what our run shows there, in words
  std::optional<ResponseClass> our_class;  // our class at the figure's speed (none for a bifurcation figure)
  std::optional<double> strike_tau;        // when our rotor strikes the stator at the figure's speed
  std::vector<std::string> figure_ids;     // our figures that answer it, in showing order (some may be absent)
  std::string reason;                      // the study's reason for this detail speed, if given
  // When our class at the figure's speed is not the paper's: the nearest other detail speed of the same
  // controller where ours is the paper's class (PD's period-5 at Ω = 0.475 for Figs 4–6), with its figures of
  // the same kind. None when there is no such speed.
  std::optional<double> also_omega;
  std::vector<std::string> also_ids;
};

std::vector<PaperFigureAnswer> answer_paper_figures(const Study& study, const StudyResults& results,
                                                    const std::vector<ClaimVerdict>& claims);

}  // namespace whirl
