// The controllers' roles in the comparison (docs/study.md, "[comparison]"): the baseline PD, the modulated TVS
// and the mean-gain control, declared by the study or inferred once here, so that the delay, its split, the
// map attribution and the handout read one answer.
#pragma once

#include <vector>

#include "study/study.hpp"
#include "study/toml_reader.hpp"

namespace whirl {

// The documented default for each role a study does not declare: modulated = the first "tvs" controller;
// mean_gain = the first "pd" controller with p equal to the modulated one's P1 and the same d; baseline = the
// first "pd" controller that is not the mean-gain one (file order, override-created controllers last).
ComparisonRoles infer_roles(const std::vector<ControllerSpec>& controllers);

// Whether `pd` is a PD controller at the mean gain of the TVS controller `tvs`: p = P1 and the same d, to 1e-12
// relative. The delay's split is stated only when the mean-gain role is (a map row that varies P1 keeps the
// declared role but moves P1 away from it).
bool is_mean_gain_of(const ControllerGains& pd, const ControllerGains& tvs);

// Read [comparison] (baseline, modulated, mean_gain: controller names), then infer what it leaves out. Refused
// with StudyError (file:line, key, value): an unknown name; a baseline or mean_gain that is not "pd", a
// modulated that is not "tvs"; one controller as both baseline and mean_gain.
void read_comparison(const toml_reader::Section& top, Study& study);

}  // namespace whirl
