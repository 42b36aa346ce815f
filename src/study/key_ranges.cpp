#include "study/key_ranges.hpp"

#include <array>
#include <string>

#include "analysis/attractor_census.hpp"
#include "base/check.hpp"
#include "model/rotor_system.hpp"

namespace whirl {

namespace {

using toml_reader::Range;
constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double two_pi = 2.0 * 3.14159265358979323846;

const std::array ranges{
    KeyRange{"simulation.initial_state.velocity",
             {-100.0, 100.0, false, false},
             false,
             false,
             "x', y' in units of g0·ω_n: a hundred gaps per radian, far beyond any whirl"},
    KeyRange{"simulation.section_phase",
             {-two_pi, two_pi, false, false},
             false,
             false,
             "a forcing phase in radians: one turn either way names every section"},
    KeyRange{"simulation.transient_periods", {1, 1e6, false, false}, true, false, "forcing periods"},
    KeyRange{"simulation.min_transient_periods",
             {0, 1e6, false, false},
             true,
             true,
             "forcing periods, at most simulation.transient_periods"},
    KeyRange{"simulation.settle_tol", {0.0, inf, true, false}, false, false, "a distance in units of g0"},
    KeyRange{"simulation.settle_cloud_tol",
             {0.0, 0.1, false, true},
             false,
             false,
             "0 turns the test off; from 0.1 on it passes on noise"},
    KeyRange{"simulation.section_points", {1, 1e5, false, false}, true, false, "points per speed"},
    KeyRange{"simulation.samples_per_period", {8, 4096, false, false}, true, false, "samples per period"},
    KeyRange{"simulation.tolerance",
             {1e-13, 1e-3, false, false},
             false,
             false,
             "below 1e-13 the error target is under the rounding of the state"},
    KeyRange{"simulation.steps_per_period", {16, 1e6, false, false}, true, false, "RK4 steps per period"},
    KeyRange{"simulation.step_budget", {1, 2e9, false, false}, true, false, "integrator steps per run"},
    KeyRange{"sweep.from", {1e-3, 1e3, false, false}, false, true, "speed ratios a run can resolve"},
    KeyRange{"sweep.to", {1e-3, 1e3, false, false}, false, true, "speed ratios a run can resolve"},
    KeyRange{"sweep.count", {2, 1e5, false, false}, true, false, "sweep speeds"},
    KeyRange{"sweep.section_points", {1, 1e5, false, false}, true, false, "points per speed"},
    KeyRange{"sweep.onset_tol",
             {1e-9, 1.0, false, false},
             false,
             false,
             "below 1e-9 in Ω a bisection resolves nothing a sweep tells apart"},
    KeyRange{"detail.spectrum_periods", {8, 65536, false, false}, true, false, "periods per spectrum"},
    KeyRange{"figures.dpi", {50, 1200, false, false}, true, false, "raster resolution"},
    KeyRange{"figures.cascade_speeds", {2, 1000, false, false}, true, false, "speeds in the cascade"},
    KeyRange{"stability.mathieu_P2_max", {0.0, inf, true, false}, false, false, "the Mathieu chart's P2 axis"},
    KeyRange{"paper.onset_tolerance", {0.0, inf, true, false}, false, false, "in Ω"},
    KeyRange{"paper.delay_tolerance", {0.0, inf, true, false}, false, false, "in Ω"},
    KeyRange{"attractors.starts", {1, CensusSettings::max_starts, false, false}, true, false, "starts per speed"},
    KeyRange{"attractors.position_radius", {0.0, pole_face_limit, true, true}, false, false, "inside the pole faces"},
    KeyRange{"attractors.velocity_bound", {0.0, 10.0, true, false}, false, false, "in units of g0·ω_n"},
    KeyRange{"attractors.match_tol", {0.0, 0.1, true, false}, false, false, "∞-norm between two orbits"},
    KeyRange{"attractors.radius_limit", {0.0, pole_face_limit, true, false}, false, false, "inside the pole faces"},
    KeyRange{"attractors.contact_limit", {0.0, 1.0, false, false}, false, false, "a fraction of time"},
    KeyRange{"report.jobs", {0, 1024, false, false}, true, false, "worker threads (also --jobs)"},
    KeyRange{"report.handout_pages", {2, 200, false, false}, true, false, "handout pages"},
};

}  // namespace

std::span<const KeyRange> numeric_key_ranges() { return ranges; }

const KeyRange& key_range(std::string_view key) {
  for (const KeyRange& r : ranges)
    if (r.key == key) return r;
  WHIRL_ASSERT(false, "key_range: no range for " + std::string(key));
  return ranges.front();
}

}  // namespace whirl
