// A synthetic study and its results for the report-layer tests: three controllers (pd-mean, pd, tvs) on the
// grid Ω = 0.40, 0.41, …, 0.80 with known classes, onsets and paper claims, so every number the comparison,
// findings and summary derive from them is known by construction.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "pipeline/runs.hpp"
#include "study/comparison_roles.hpp"
#include "study/study.hpp"

namespace whirl::synthetic {

// On the grid Ω = 0.40, 0.41, …, 0.80 (each speed i/100 exactly, so a
// claim's ends at 0.42 or 0.46 hit grid speeds exactly): every number below is known by construction.
inline ResponseClass cls(const std::string& label) { return parse_response_class(label); }

inline ChainResult chain(Direction direction, const std::function<std::string(double)>& class_at) {
  ChainResult c;
  c.spec.direction = direction;
  for (int i = 40; i <= 80; ++i) {
    SpeedResult s;
    s.Omega = i / 100.0;
    s.classification.response = cls(class_at(s.Omega));
    c.spec.omegas.push_back(s.Omega);
    c.speeds.push_back(s);
  }
  return c;
}

inline Onset onset_at(double last_synchronous, double first_grid, double refined, const std::string& after) {
  Onset o;
  o.found = true;
  o.last_synchronous = last_synchronous;
  o.first_grid = first_grid;
  o.refined = refined;
  o.after = cls(after);
  return o;
}

inline ControllerSpec pd_spec(const std::string& name, double p) {
  ControllerSpec s;
  s.name = name;
  s.label = name == "pd" ? "PD" : "PD-mean";
  s.gains.kind = ControllerKind::pd;
  s.gains.p = p;
  s.gains.d = 0.045;
  return s;
}

inline ControllerSpec tvs_spec() {
  ControllerSpec s;
  s.name = "tvs";
  s.label = "TVS";
  s.gains.kind = ControllerKind::tvs;
  s.gains.P1 = 1.8;
  s.gains.P2 = 0.05;
  s.gains.d = 0.045;
  return s;
}

// PD: synchronous below 0.43, period-2 at 0.43–0.44, quasi-periodic 0.45–0.49, struck from 0.50.
inline std::string pd_up(double w) {
  return w < 0.425 ? "period-1" : w < 0.445 ? "period-2" : w < 0.495 ? "quasi-periodic" : "struck-stator";
}
// Sweeping down PD keeps the quasi-periodic response down to 0.41 (hysteresis at 0.41–0.42).
inline std::string pd_down(double w) { return w < 0.405 ? "period-1" : w < 0.425 ? "quasi-periodic" : pd_up(w); }
inline std::string tvs_up(double w) { return w < 0.705 ? "period-1" : "quasi-periodic"; }
inline std::string mean_up(double w) { return w < 0.695 ? "period-1" : "quasi-periodic"; }

inline ControllerResults results_of(const ControllerSpec& spec, std::vector<ChainResult> chains,
                                    std::vector<Onset> onsets) {
  ControllerResults r;
  r.spec = spec;
  r.chains = std::move(chains);
  r.onsets = std::move(onsets);
  return r;
}

struct Synthetic {
  Study study;
  StudyResults results;
};

// Controllers in the order pd-mean, pd, tvs: the PD-kind controller listed first is the mean-gain control
// (p = P1), so the inferred roles (study/comparison_roles.hpp) measure the delay from "pd", not from it.
inline Synthetic synthetic() {
  Synthetic s;
  s.study.controllers = {pd_spec("pd-mean", 1.8), pd_spec("pd", 1.255), tvs_spec()};
  s.study.roles = infer_roles(s.study.controllers);
  s.study.sweep.from = 0.40;
  s.study.sweep.to = 0.80;
  s.study.sweep.onset_tol = 1e-4;
  s.study.detail.speeds.clear();
  s.study.paper.onset = {{"pd", 0.42}, {"tvs", 0.70}};
  s.study.paper.delay = 0.28;
  s.study.paper.intervals = {
      {"pd", 0.42, 0.46, parse_response_class("period-2"), "Fig. 3a"},  // p1 p2 p2 qp qp: 40% → partly
      {"pd", 0.42, 0.46, parse_response_class("period-1"), ""},  // 1 of 5 = 20%: partly, exactly at the threshold
      {"tvs", 0.67, 0.71, parse_response_class("period-1"),
       "Fig. 7"},  // 4 of 5 = 80%: reproduced, exactly at the threshold
      {"tvs", 0.72, 0.76, parse_response_class("quasi-periodic"), ""},  // 5 of 5
      {"pd", 0.60, 0.65, parse_response_class("chaotic"), ""},          // all struck: not found
      {"pd", 0.90, 0.95, parse_response_class("period-1"), ""},         // outside the sweep
  };
  s.results.controllers = {
      results_of(s.study.controllers[0], {chain(Direction::up, mean_up)},
                 {onset_at(0.69, 0.70, 0.6952, "quasi-periodic")}),
      results_of(s.study.controllers[1], {chain(Direction::up, pd_up), chain(Direction::down, pd_down)},
                 {onset_at(0.42, 0.43, 0.4253, "period-2"), onset_at(0.40, 0.41, 0.4101, "quasi-periodic")}),
      results_of(s.study.controllers[2], {chain(Direction::up, tvs_up)},
                 {onset_at(0.70, 0.71, 0.7051, "quasi-periodic")})};
  return s;
}

}  // namespace whirl::synthetic
