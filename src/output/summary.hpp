// summary.json (docs/interfaces.md): onsets per controller and direction, regime intervals, the Mathieu check,
// the paper's claims with our differences and verdicts, parameters and provenance. Apart from the
// provenance's date and seconds, the same study gives the same bytes.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include "output/report_figures.hpp"
#include "pipeline/provenance.hpp"
#include "pipeline/runs.hpp"
#include "report/comparison.hpp"
#include "study/study.hpp"

namespace whirl {

nlohmann::json summary_json(const Study& study, const StudyResults& results, const Comparison& comparison,
                            const FigureSet& figures, const Provenance& provenance, int handout_pages);

// The study's parameters as a table: symbol, study key, value, and whether it is the paper's or ours.
struct ParameterRow {
  std::string symbol, key, value, source;
};
std::vector<ParameterRow> parameter_rows(const Study& study);

}  // namespace whirl
