#include "report/method.hpp"

#include <cmath>

#include "analysis/drop.hpp"
#include "analysis/runup.hpp"
#include "base/number_text.hpp"
#include "base/strings.hpp"
#include "figure/naming.hpp"
#include "model/rotor_system.hpp"
#include "study/run_settings.hpp"

namespace whirl {

std::string tolerance_text(double value) {
  // 12 significant digits hide binary noise (1e-9 / 100 prints as 1e-11); small values read as mantissa·1eN.
  if (value == 0.0 || !std::isfinite(value)) return value == 0.0 ? "0" : round_trip_text(value);
  int exponent = static_cast<int>(std::floor(std::log10(std::abs(value))));
  if (exponent >= -3) return significant_text(value, 12);
  std::string mantissa = significant_text(value / std::pow(10.0, exponent), 11);
  if (mantissa == "10" || mantissa == "-10") {  // rounding carried into the next decade
    mantissa = mantissa == "10" ? "1" : "-1";
    ++exponent;
  }
  return mantissa + "e" + std::to_string(exponent);
}

namespace {

// "[0, 0, 0, 0]". (Built by append: GCC 12's -Wrestrict misfires on `"[" + string`.)
std::string state_text(const State& s) {
  std::string text("[");
  for (int i = 0; i < 4; ++i) text.append(i ? ", " : "").append(tolerance_text(s[i]));
  return text.append("]");
}

bool has_tvs(const Study& study) {
  for (const ControllerSpec& c : study.controllers)
    if (time_varying(c.gains.kind)) return true;
  return false;
}

// The Method table's rows, added in order.
class FactList {
 public:
  void add(std::string id, std::string stage, std::string setting, std::string value) {
    facts_.push_back({std::move(id), std::move(stage), std::move(setting), std::move(value)});
  }
  std::vector<MethodFact> take() { return std::move(facts_); }

 private:
  std::vector<MethodFact> facts_;
};

void integration_facts(FactList& f, const Study& study, const SolverSettings& solver) {
  if (solver.method != Method::rk4) {
    f.add("integrator", "integration", "stepper",
          solver.method == Method::dopri5 ? "dopri5: adaptive Dormand–Prince 5(4) with 4th-order dense output"
                                          : "dop853: adaptive Dormand–Prince 8(5,3) with 7th-order dense output");
    f.add("tolerance", "integration", "step tolerance (simulation.tolerance)",
          "relative " + tolerance_text(solver.rtol) + ", absolute " + tolerance_text(solver.atol));
    f.add("max_step", "integration", "longest step", tolerance_text(solver.max_step_periods) + " forcing periods");
  } else {
    f.add("integrator", "integration", "stepper",
          "rk4: fixed-step Runge–Kutta 4, " + std::to_string(solver.steps_per_period) + " steps per forcing period");
  }
  std::vector<std::string> events{"contact onset and release"};
  if (study.rotor.saturation.enabled) events.push_back("coil clip points");
  events.push_back("pole faces");
  f.add("events", "integration", "located events",
        join(events, ", ") +
            (solver.locate_events ? ": roots on the dense output, the step ends there" : ": not located"));
  f.add("strike", "integration", "struck-stator when", "x or y reaches ±" + tolerance_text(pole_face_limit));
  f.add("step_budget", "integration", "step budget per speed (simulation.step_budget)",
        std::to_string(solver.step_budget) +
            " steps, shooting and Lyapunov runs included; past it the speed is unresolved");
}

void section_facts(FactList& f, const Study& study, const SimulationSettings& sim) {
  f.add("start", "section", "every run starts",
        "at τ = 0 from " + state_text(sim.initial_state) + " (simulation.initial_state)");
  f.add("section", "section", "section times",
        "τ_k = (2πk + φ)/Ω with φ = " + tolerance_text(sim.section_phase) + ", landed on exactly");
  f.add("settle_tol", "section", "transient ends when the section points repeat to",
        tolerance_text(sim.settle_tol) + " (∞-norm, period n ≤ " + std::to_string(max_settle_period) +
            ", two repetitions)");
  f.add("settle_cloud_tol", "section", "transient of a non-repeating attractor ends when two windows agree to",
        sim.settle_cloud_tol > 0.0
            ? tolerance_text(sim.settle_cloud_tol) + " of the spread (weighted mean and spread of " +
                  std::to_string(cloud_window) + "-period windows, for " + std::to_string(cloud_hold) + " periods)"
            : std::string("off (simulation.settle_cloud_tol = 0)"));
  f.add("transient_periods", "section", "transient length",
        "at least " + std::to_string(sim.min_transient_periods) + ", at most " + std::to_string(sim.transient_periods) +
            " forcing periods");
  f.add("section_points", "section", "recorded section points",
        std::to_string(sim.section_points) + " per sweep speed, " + std::to_string(detail_section_points(study)) +
            " per detail speed");
}

void classification_facts(FactList& f, const ClassifySettings& classify) {
  f.add("candidate_tol", "classification", "period-n candidates repeat to",
        tolerance_text(classify.candidate_tol) + " × orbit size (loose: " +
            tolerance_text(classify.loose_candidate_tol) + "), n ≤ " + std::to_string(classify.max_period));
  f.add("newton", "classification", "Newton shooting on the n-fold map",
        "residual below " + tolerance_text(classify.shooting.residual_tol) + " (∞-norm) within " +
            std::to_string(classify.shooting.max_iterations) + " updates, each at most " +
            tolerance_text(classify.shooting.max_step));
  f.add("accepted", "classification", "a period-n orbit is accepted when",
        "its largest Floquet multiplier modulus is below 1 and the section points approach it");
  f.add("lyapunov", "classification", "otherwise: largest Lyapunov exponent (Benettin)",
        std::to_string(classify.lyapunov.periods) + " periods after " +
            std::to_string(classify.lyapunov.discard_periods) + " discarded, separation " +
            tolerance_text(classify.lyapunov.separation) + "; within a factor 2 of the threshold, doubled up to " +
            std::to_string(classify.lyapunov.max_periods) + " periods");
  f.add("chaos_threshold", "classification", "chaotic above",
        tolerance_text(classify.chaos_threshold) + " per forcing period");
}

void sweep_facts(FactList& f, const Study& study, const SweepSettings& sweep) {
  f.add("sweep", "sweep", "speeds",
        std::to_string(study.sweep.count) + " from Ω = " + format_omega(study.sweep.from) + " to " +
            format_omega(study.sweep.to) + ", directions " + join(direction_names(study.sweep.directions), ", "));
  f.add("restart", "sweep", "each speed starts",
        sweep.start == ChainStart::continuation
            ? std::string("from the previous speed's attractor (the initial state after a strike)")
            : std::string("from the initial state"));
  f.add("onset_tol", "sweep", "onset",
        "first non-synchronous grid speed, bisected to " + tolerance_text(study.sweep.onset_tol) + " in Ω");
}

void census_facts(FactList& f, const Study& study) {
  if (!study.attractors.enabled) return;
  const AttractorSpec& a = study.attractors;
  const CensusSettings& c = a.census;
  f.add("census", "census", "attractor census",
        std::to_string(a.speeds.size()) + " speeds from Ω = " + format_omega(a.speeds.front()) + " to " +
            format_omega(a.speeds.back()) + ", " + std::to_string(c.starts) + " Halton starts each (r ≤ " +
            tolerance_text(c.position_radius) + ", speed ≤ " + tolerance_text(c.velocity_bound) +
            ") plus the initial state, the linear orbit and the sweeps' states");
  f.add("census_match", "census", "starts reach one attractor when",
        "captured within " + tolerance_text(c.capture_radius) + " of a stable orbit obeying its linearised map, or " +
            std::to_string(c.capture_periods) + " periods in a cloud's cells (" + tolerance_text(c.cell_size) +
            "); refined orbits agree to " + tolerance_text(c.match_tol) + " (cyclic shift)");
  f.add("census_safe", "census", "an attractor is safe when",
        "no strike, largest radius ≤ " + tolerance_text(a.limits.radius_limit) + ", contact fraction ≤ " +
            tolerance_text(a.limits.contact_limit) + "; basin fractions with Wilson 95% intervals");
}

void stability_facts(FactList& f, const Study& study, const StabilitySettings& stability) {
  if (study.stability.floquet) {
    f.add("continuation", "stability", "period-1 branch continued",
          "by pseudo-arclength in (x, Ω) from the last stable synchronous speed to the grid onset + " +
              tolerance_text(stability.beyond_onset) + ", arclength step " +
              tolerance_text(stability.arc.initial_step) + " (" + tolerance_text(stability.arc.min_step) + " to " +
              tolerance_text(stability.arc.max_step) + "), at most " + std::to_string(stability.arc.max_points) +
              " points; a period-2 branch of at most " + std::to_string(stability.doubled_points) +
              " points from each period doubling");
    f.add("crossing", "stability", "multiplier crossings",
          "bisected to " + tolerance_text(stability.crossing.tol) + " along the arc; folds and period doublings to " +
              tolerance_text(stability.arc.locate_tol));
  } else {
    f.add("continuation", "stability", "period-1 branch continued", "not computed (stability.floquet = false)");
  }
  f.add("mathieu", "stability", "Mathieu check",
        "contact-free linearisation at every sweep speed, Gauss–Legendre order 8");
  if (has_tvs(study) && study.figures.wants(FigureKind::mathieu))
    f.add("mathieu_chart", "stability", "Mathieu chart (TVS)",
          std::to_string(study.stability.mathieu_omega_count) + " × " +
              std::to_string(study.stability.mathieu_P2_count) + " grid in Ω × P2, P2 from 0 to " +
              tolerance_text(study.stability.mathieu_P2_max));
}

void spectrum_facts(FactList& f, const Study& study, const SimulationSettings& sim) {
  const PeakOptions peaks;
  f.add("spectrum", "spectrum", "spectra",
        "Hann window, " + std::to_string(study.detail.spectrum_periods) + " forcing periods at the detail speeds" +
            (study.figures.wants(FigureKind::cascade) ? ", " + std::to_string(cascade_periods) + " in the cascade"
                                                      : std::string()) +
            ", " + std::to_string(sim.samples_per_period) + " samples per period");
  f.add("peaks", "spectrum", "labelled peaks",
        "the " + std::to_string(peaks.max_peaks) + " strongest within " + tolerance_text(peaks.floor_db) +
            " dB of the largest");
}

void transient_facts(FactList& f, const Study& study) {
  if (!study.runups.empty()) {
    const RunupSettings defaults;
    const RunupSpec& first = study.runups.front();
    f.add("runup", "run-up", "each ramp",
          "Ω(τ) = Ω_a ± R τ from the settled attractor at Ω_a, forcing at the phase ∫Ω dτ with the tangential term; " +
              std::to_string(first.samples_per_period) +
              " history rows per forcing period; refused when its forcing periods × " +
              tolerance_text(ramp_steps_per_period) +
              " steps exceed the step budget; off its branch where its radius differs "
              "from the sweep's by more than " +
              tolerance_text(defaults.branch_tolerance) + " of it and " + tolerance_text(ramp_branch_floor));
  }
  if (study.drop) {
    const DropSettings defaults;
    f.add("drop", "drop", "the drop",
          "settled at Ω, currents cut at τ_d, " + tolerance_text(study.drop->duration) +
              " τ after it; the settled motion judged over the last " + tolerance_text(defaults.settle_fraction) +
              " of it (whirl direction from x·y′ − y·x′, frequency from the spectrum of x + i·y)");
  }
}

}  // namespace

std::vector<MethodFact> method_facts(const Study& study) {
  const SweepSettings sweep = sweep_settings(study, study.sweep.section_points);
  FactList facts;
  integration_facts(facts, study, sweep.simulation.solver);
  section_facts(facts, study, sweep.simulation);
  classification_facts(facts, sweep.classify);
  sweep_facts(facts, study, sweep);
  census_facts(facts, study);
  stability_facts(facts, study, stability_settings(study));
  spectrum_facts(facts, study, sweep.simulation);
  transient_facts(facts, study);
  return facts.take();
}

}  // namespace whirl
