// The HTML page's template context (templates/report.html.mustache): every value already formatted as
// text; only figure SVG markup and data: URIs are inserted raw by the template.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include "output/report_figures.hpp"
#include "pipeline/provenance.hpp"
#include "pipeline/runs.hpp"
#include "report/comparison.hpp"
#include "study/study.hpp"

namespace whirl {

nlohmann::json page_context(const Study& study, const StudyResults& results, const Comparison& comparison,
                            const FigureSet& figures, const Provenance& provenance, const std::string& summary_text);

}  // namespace whirl
