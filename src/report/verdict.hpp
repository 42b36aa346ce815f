// How far our run reproduces something the paper states (a regime claim, a figure): a fact, kept as an enum;
// its words and its page style are made from it here.
#pragma once

namespace whirl {

enum class Verdict {
  reproduced,         // the claimed class at (nearly) every speed, or every regime of the figure
  partly_reproduced,  // at some
  not_found,          // at (almost) none, or no speed to judge
  shown,              // a paper figure that claims no class: drawn for comparison, nothing to judge
};

const char* to_string(Verdict v);  // "reproduced", "partly reproduced", "not found", "shown"
const char* css_class(Verdict v);  // the page's badge style: "reproduced", "partial", "not-found", "beyond"

}  // namespace whirl
