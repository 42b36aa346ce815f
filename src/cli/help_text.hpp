// The text `whirl --help` and each subcommand's help end with: what the output is, the exit status, and one
// example. It stands alone (a user with only the binary can act on it); docs/interfaces.md and docs/whirl.1
// say the same at length.
#pragma once

// Where `cmake --install` puts the example studies and the documentation (src/cli/CMakeLists.txt sets both).
#ifndef WHIRL_STUDIES_DIR
#define WHIRL_STUDIES_DIR "/usr/local/share/whirl/studies"
#endif
#ifndef WHIRL_DOC_DIR
#define WHIRL_DOC_DIR "/usr/local/share/doc/whirl"
#endif

namespace whirl::cli::help {

// Option descriptions shared by several subcommands.
inline constexpr const char* study_option = "Study file (TOML): model, controllers, numerics, sweep, paper claims";
inline constexpr const char* controller_option =
    "Controller NAME: a [controller.NAME] table of the study (pd, tvs, pd-mean)";
inline constexpr const char* jobs_option =
    "Worker threads, 0 … 1024 (0: the study's [report] jobs, else all cores); results do not depend on it";
inline constexpr const char* set_option =
    "Override a study key before validation, repeatable: KEY=VALUE with VALUE a TOML value (model.U=0.25)";
inline constexpr const char* out_option =
    "Output folder (default: reports/<name>/ beside the study; name: [report] name, else the file stem)";
inline constexpr const char* force_option =
    "Replace the --out folder even though it holds files whirl did not write (without it, exit 2 naming them)";
inline constexpr const char* templates_option =
    "Folder holding report.html.mustache (default: the installed templates, else the source tree's)";
inline constexpr const char* omega_range_option =
    "FROM:TO:COUNT: COUNT ≥ 2 evenly spaced speeds, both ends included (default: the study's [sweep])";
inline constexpr const char* direction_option =
    "up, down or both: the continuation direction(s) (default: the study's sweep.directions)";
inline constexpr const char* sweep_format_option =
    "csv (default: one row per section point) or json (speeds, onsets, intervals); see below";
inline constexpr const char* orbit_format_option =
    "json (default: one object, see below) or csv (the time series tau,x,y,vx,vy)";

inline constexpr const char* param_option =
    "KEY=FROM:TO:COUNT: the numeric study key to map (model.U, controller.NAME.p|d|P1|P2, simulation.…)\n"
    "over COUNT ≥ 2 evenly spaced values, both ends included; each value is validated like --set";
inline constexpr const char* map_format_option =
    "csv (default: param,omega,direction,class,period,max_radius) or json (onset curves); see below";
inline constexpr const char* map_out_option =
    "Also write DIR/<controller>-map-<key>.{png,svg,csv,json}: the regime map with onset curve(s).\n"
    "DIR is new, empty or one whirl wrote (.whirl-report); it is replaced whole, never written into";
inline constexpr const char* census_omega_option =
    "A speed W, or FROM:TO:COUNT (COUNT ≥ 2 evenly spaced speeds, both ends included)";
inline constexpr const char* census_starts_option =
    "Sampled starts per speed, 1 … 4096 (default: the study's attractors.starts, else 64)";
inline constexpr const char* census_format_option =
    "csv (default: omega,attractor,class,period,basin_fraction,basin_low,basin_high,max_radius,\n"
    "contact_fraction,starts) or json (adds orbits, multipliers, the start table, verdicts, branches)";
inline constexpr const char* census_out_option =
    "Also write DIR/<controller>-attractors.{csv,json}.\n"
    "DIR is new, empty or one whirl wrote (.whirl-report); it is replaced whole, never written into";

inline constexpr const char* ramp_omega_option =
    "FROM:TO: the ramp's start and end speed ratios in [0.001, 1000]; FROM > TO is a coast-down.\n"
    "Without --omega and --rate: the study's [[runup]] tables of the controller";
inline constexpr const char* rate_option =
    "R[,R…]: |dΩ/dτ| of each ramp, > 0 (one ramp per rate, each from the same attractor at FROM)";
inline constexpr const char* runup_format_option =
    "json (default: the outcome per rate, see below) or csv (the time history)";
inline constexpr const char* drop_format_option = "json (default: the outcome, see below) or csv (the time history)";
inline constexpr const char* samples_option = "History rows per forcing period in the csv (default 16)";
inline constexpr const char* branch_option =
    "Steady-state speeds (evenly spaced over the ramp, a continuation chain) to compare the ramp with\n"
    "(default 0: no comparison; ≥ 2)";

inline constexpr const char* runup_out_option =
    "Also write DIR/<controller>-runup-radius.<fmt> (radius against Ω per rate over the steady largest\n"
    "radius, both directions, at --branch-speeds or 40 speeds), DIR/<controller>-runup-spectrogram-<i>.<fmt>\n"
    "per rate, and the json and csv. DIR is new, empty or one whirl wrote (.whirl-report); replaced whole";
inline constexpr const char* drop_out_option =
    "Also write DIR/<controller>-drop-orbit.<fmt> (the orbit coloured by time), DIR/<controller>-drop-time.<fmt>\n"
    "(r and the contact force against τ), and the json and csv. DIR as for runup --out";

inline constexpr const char* top =
    "Turns a rotor study (TOML: the model, controllers, numerics, sweep and the paper's claims) into\n"
    "figures, an HTML report, a PDF handout and data. All quantities are nondimensional: lengths in units\n"
    "of the magnet air gap, time τ = ω_n t, speeds as the ratio Ω = ω/ω_n.\n"
    "Run `whirl COMMAND --help` for a command's options, formats and an example. The examples use the\n"
    "studies installed with whirl, " WHIRL_STUDIES_DIR " (reports/ in a clone); `man whirl` and\n" WHIRL_DOC_DIR
    " hold the documentation.\n"
    "\n"
    "Exit status: 0 done; 1 failure (I/O or internal; names the path and the reason); 2 bad input\n"
    "(file:line:column, key and value, before any computation); 3 `report --check` found a failed\n"
    "check against the paper's claims (or an expected failure passed); 4 `diff` found a change beyond\n"
    "its tolerance.\n"
    "\n"
    "Example:\n"
    "  whirl report " WHIRL_STUDIES_DIR "/quick.toml --out /tmp/quick";

inline constexpr const char* report =
    "Writes DIR/index.html (self-contained page), handout.pdf, summary.json (results for scripts),\n"
    "study.toml, figures/<controller>-<kind>[-<Ω>].<png|svg|pdf> and data/*.csv (every figure's data;\n"
    "data/<controller>-sweep-<direction>.csv as `whirl sweep --format csv`). Prints the path of\n"
    "index.html. Results are cached in .whirl-cache/ beside DIR; a failed run leaves the previous\n"
    "report untouched. Also summary.md (a Markdown digest) and junit.xml (one test case per check).\n"
    "With --check the exit status is 3 when a check against the paper's claims fails that the study\n"
    "does not list in [[paper.expected_failures]], or when a listed one passes (strict, like xfail).\n"
    "Under `mpirun -np N` the maps' chains and the [attractors] census are dealt over the ranks\n"
    "(threads inside each); rank 0 runs the rest and writes, bitwise the same report.\n"
    "\n"
    "Example:\n"
    "  whirl report " WHIRL_STUDIES_DIR "/paper.toml --out /tmp/paper --jobs 4 --set 'figures.formats=[\"png\"]'";

inline constexpr const char* sweep =
    "Each speed starts from the previous speed's attractor (from the initial state after a strike).\n"
    "csv: header omega,direction,class,period,x,y and one row per section point (a struck speed: one row\n"
    "with empty x, y). json: {controller, chains: [{direction, onset, intervals, seconds, speeds}]}.\n"
    "Classes: period-n (period-1 = synchronous), quasi-periodic, chaotic, struck-stator, diverged, unresolved.\n"
    "A study with [units] adds omega_rpm,omega_hz,x_um,y_um to the csv and a physical object to each json speed.\n"
    "\n"
    "Example:\n"
    "  whirl sweep " WHIRL_STUDIES_DIR "/paper.toml --controller pd --omega 0.40:0.50:21 --direction both";

inline constexpr const char* orbit =
    "json: one object with controller, omega, class, period, evidence, poincare (section points\n"
    "[x, y, x', y']), orbit (the Newton-refined period-n points), multipliers (Floquet, [re, im], largest\n"
    "first), lyapunov, max_radius, contact_fraction, struck_tau, transient_periods, settled, peaks\n"
    "({frequency, power_db, label}) and stats. csv: the time series tau,x,y,vx,vy of the recorded periods.\n"
    "A study with [units] adds t_s,x_um,y_um,vx_m_s,vy_m_s,i_x_A,i_y_A to the csv and to the json a physical\n"
    "object (rpm, µm, N) with the bearing loads (coil currents, margin to i_max, contact force, penetration).\n"
    "\n"
    "Example:\n"
    "  whirl orbit " WHIRL_STUDIES_DIR "/paper.toml --controller pd --omega 0.475";

inline constexpr const char* diff =
    "Opens with what differs in the inputs (study keys, overrides, parameters, numerics revision, whirl\n"
    "version, commit), then one row per verdict kind, also when it has no change: onsets, delay, envelope\n"
    "(bands: edges, classes, every band field), classes (per speed of every sweep direction, from\n"
    "data/*-sweep-*.csv, grouped into bands), section-points, claims (check statuses), maps (onset\n"
    "curves), details (class, period, multipliers, largest radius), paper-figures (verdicts) and\n"
    "findings (statuses). Two bare summary.json files give all but classes and section points, which\n"
    "are then \"not compared\".\n"
    "Prints Markdown (md) or JSON. Exit status: 0 no change beyond --tolerance; 4 when any kind changed;\n"
    "2 when OLD or NEW cannot be read, is not a whirl report or has another schema_version.\n"
    "\n"
    "Example:\n"
    "  whirl diff /tmp/quick-before /tmp/quick --out /tmp/quick-diff";

inline constexpr const char* map =
    "For each value of KEY: the continuation chain(s) in Ω, the class at every speed, the onset bisected\n"
    "to sweep.onset_tol and the struck-stator bands. csv: param,omega,direction,class,period,max_radius,\n"
    "one row per speed. json: {controller, key, values, omegas, directions, onset: {DIR: [{value, onset}]},\n"
    "struck: {DIR: [{value, bands}]}, slope}. A gain key must belong to --controller. Under\n"
    "`mpirun -np N` the chains are dealt over the ranks (threads inside each); rank 0 prints and writes,\n"
    "bitwise the same numbers as one process.\n"
    "\n"
    "Example:\n"
    "  whirl map " WHIRL_STUDIES_DIR "/quick.toml --controller tvs --param controller.tvs.P2=0:0.1:6 --omega 0.5:0.9:9";

inline constexpr const char* runup =
    "Settles on the attractor at FROM (as `whirl orbit`), then drives Ω(τ) = FROM ± R·τ to TO with the\n"
    "imbalance at the instantaneous phase (its tangential term U·dΩ/dτ included) and the TVS gain at the\n"
    "same phase. json: {controller, ramps: [{rate, verdict (passes | contacts | strikes-stator | diverged |\n"
    "unresolved | struck-at-start), strike_tau, strike_omega, first_contact_omega, max_radius,\n"
    "max_radius_omega, contact_time, contacts, max_contact_force, left_branch_omega, branch, stats}]}.\n"
    "csv: tau,omega,x,y,vx,vy,r,contact_force,rate — --samples-per-period rows per forcing period, each\n"
    "ramp's rows in turn. A rate whose ramp would exceed simulation.step_budget is refused (exit 2).\n"
    "\n"
    "Example:\n"
    "  whirl runup " WHIRL_STUDIES_DIR "/quick.toml --controller pd --omega 0.1:2.0 --rate 1e-4,1e-3";

inline constexpr const char* drop =
    "Settles on the attractor at Ω under gravity model.W (which must be > 0), then at [drop] tau cuts the\n"
    "control current (bias = \"off\": the bias too) and follows the fall onto the auxiliary bearing for\n"
    "[drop] duration, spinning at Ω (or coasting down at [drop] deceleration). json: first_impact_tau,\n"
    "first_impact_speed, first_impact_force, max_contact_force, bounces, sustained_contact_tau,\n"
    "whirl_direction (angular momentum x·y' − y·x'), whirl_frequency (full spectrum of x + i·y; < 0\n"
    "backward), settled_state (bouncing | rolling | full backward whirl | full forward whirl |\n"
    "struck-stator). csv: tau,omega,x,y,vx,vy,r,contact_force, [drop] samples_per_period rows per period.\n"
    "\n"
    "Example:\n"
    "  whirl drop " WHIRL_STUDIES_DIR "/quick.toml --controller tvs --omega 0.5 --set model.W=0.05 --set model.Kc=20";

inline constexpr const char* attractors =
    "For each speed: starts from a Halton set (positions r ≤ attractors.position_radius, velocities\n"
    "|v| ≤ attractors.velocity_bound) plus the initial state and the linear synchronous orbit, each run\n"
    "on the stroboscopic map until it enters a known attractor's verified neighbourhood, strikes the\n"
    "stator, or settles and is classified (Newton-verified periodic orbits, Lyapunov exponents).\n"
    "Periodic attractors are one when their refined orbits coincide (cyclic shift); clouds when they\n"
    "occupy the same cells. Basin fractions count the sampled starts only, with Wilson 95% intervals.\n"
    "Each speed is safe (every start reaches a safe attractor), safe-if-reached (a safe attractor\n"
    "exists, some starts strike) or no-safe-attractor. Bitwise the same for any --jobs and under\n"
    "`mpirun -np N` (speeds dealt over the ranks; rank 0 prints and writes).\n"
    "\n"
    "Example:\n"
    "  whirl attractors " WHIRL_STUDIES_DIR "/paper.toml --controller pd --omega 1.9 --starts 32 --format json";

}  // namespace whirl::cli::help
