// whirl: rotor studies to figures and reports. Exit status: 0 done, 1 failure, 2 bad input, 3 `report --check`
// found a failed check, 4 `diff` found drift beyond tolerance.
#include <iostream>
#include <new>
#include <nlohmann/json.hpp>

#include <CLI/CLI.hpp>

#include "cli/commands.hpp"
#include "cli/exit_status.hpp"
#include "cli/help_text.hpp"
#include "output/publish.hpp"
#include "pipeline/map_ranks.hpp"
#include "study/study.hpp"
#include "study/study_schema.hpp"

namespace {

// A numeric option checked against its range in the schema (docs/study.md, "Command-line options").
CLI::Validator in_schema(const std::string& option) {
  return CLI::Validator(
      [option](std::string& text) -> std::string {
        std::size_t used = 0;
        double value = 0.0;
        try {
          value = std::stod(text, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used == 0 || used != text.size()) return option + " must be a number (got " + text + ")";
        return whirl::option_problem(option, value).value_or("");
      },
      "", option);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace whirl::cli;
  // Under mpirun: every rank parses and validates alike; only rank 0 speaks (and writes).
  whirl::start_ranks(argc, argv);
  struct RanksGuard {
    ~RanksGuard() { whirl::finish_ranks(); }
  } ranks_guard;
  if (whirl::rank_index() != 0) std::cerr.rdbuf(nullptr);
  CLI::App app{"whirl — headless visual reports of rotors in magnetic bearings with auxiliary-bearing contact"};
  app.set_version_flag("--version", std::string("whirl ") + WHIRL_VERSION);
  app.require_subcommand(1);

  OrbitOptions orbit;
  CLI::App* orbit_cmd = app.add_subcommand("orbit", "Simulate one speed: section points, class, multipliers, peaks");
  orbit_cmd->add_option("study", orbit.study, help::study_option)->required();
  orbit_cmd->add_option("--controller", orbit.controller, help::controller_option)->required();
  orbit_cmd->add_option("--omega", orbit.omega, "Speed ratio Ω = ω/ω_n, finite and > 0")->required();
  orbit_cmd->add_option("--format", orbit.format, help::orbit_format_option)->check(CLI::IsMember({"json", "csv"}));
  orbit_cmd->add_option("--set", orbit.overrides, help::set_option);

  SweepOptions sweep;
  CLI::App* sweep_cmd = app.add_subcommand("sweep", "Bifurcation sweep over Ω for one controller");
  sweep_cmd->add_option("study", sweep.study, help::study_option)->required();
  sweep_cmd->add_option("--controller", sweep.controller, help::controller_option)->required();
  sweep_cmd->add_option("--omega", sweep.omega, help::omega_range_option);
  sweep_cmd->add_option("--direction", sweep.direction, help::direction_option);
  sweep_cmd->add_option("--format", sweep.format, help::sweep_format_option)->check(CLI::IsMember({"json", "csv"}));
  sweep_cmd->add_option("--jobs", sweep.jobs, help::jobs_option)->check(in_schema("--jobs"));
  sweep_cmd->add_option("--set", sweep.overrides, help::set_option);

  RunupOptions runup;
  CLI::App* runup_cmd = app.add_subcommand(
      "runup", "Run-up or coast-down at one or more rates from the attractor at FROM: passes, contacts or strikes");
  runup_cmd->add_option("study", runup.study, help::study_option)->required();
  runup_cmd->add_option("--controller", runup.controller, help::controller_option)->required();
  runup_cmd->add_option("--omega", runup.omega, help::ramp_omega_option);
  runup_cmd->add_option("--rate", runup.rate, help::rate_option);
  runup_cmd->add_option("--format", runup.format, help::runup_format_option)->check(CLI::IsMember({"json", "csv"}));
  runup_cmd->add_option("--samples-per-period", runup.samples_per_period, help::samples_option)
      ->check(in_schema("--samples-per-period"));
  runup_cmd->add_option("--branch-speeds", runup.branch_speeds, help::branch_option)
      ->check(in_schema("--branch-speeds"));
  runup_cmd->add_option("--out", runup.out, help::runup_out_option);
  runup_cmd->add_flag("--force", runup.force, help::force_option);
  runup_cmd->add_option("--set", runup.overrides, help::set_option);

  DropOptions drop;
  CLI::App* drop_cmd = app.add_subcommand(
      "drop", "Drop onto the auxiliary bearing: cut the control (and bias) current at drop.tau, spinning at Ω");
  drop_cmd->add_option("study", drop.study, help::study_option)->required();
  drop_cmd->add_option("--controller", drop.controller, help::controller_option)->required();
  drop_cmd->add_option("--omega", drop.omega,
                       "Spin speed ratio Ω at the drop, in [0.001, 1000] (default: the study's drop.omega, else 0.5)");
  drop_cmd->add_option("--format", drop.format, help::drop_format_option)->check(CLI::IsMember({"json", "csv"}));
  drop_cmd->add_option("--out", drop.out, help::drop_out_option);
  drop_cmd->add_flag("--force", drop.force, help::force_option);
  drop_cmd->add_option("--set", drop.overrides, help::set_option);

  MapOptions map;
  CLI::App* map_cmd = app.add_subcommand("map", "Two-parameter map: the sweep over Ω repeated over a study key");
  map_cmd->add_option("study", map.study, help::study_option)->required();
  map_cmd->add_option("--controller", map.controller, help::controller_option)->required();
  map_cmd->add_option("--param", map.param, help::param_option)->required();
  map_cmd->add_option("--omega", map.omega, help::omega_range_option);
  map_cmd->add_option("--direction", map.direction, help::direction_option);
  map_cmd->add_option("--format", map.format, help::map_format_option)->check(CLI::IsMember({"json", "csv"}));
  map_cmd->add_option("--jobs", map.jobs, help::jobs_option)->check(in_schema("--jobs"));
  map_cmd->add_option("--out", map.out, help::map_out_option);
  map_cmd->add_flag("--force", map.force, help::force_option);
  map_cmd->add_option("--set", map.overrides, help::set_option);

  AttractorsOptions attractors;
  CLI::App* attractors_cmd = app.add_subcommand(
      "attractors", "Attractor census: every attractor at a speed, its basin fraction and the starts that reach it");
  attractors_cmd->add_option("study", attractors.study, help::study_option)->required();
  attractors_cmd->add_option("--controller", attractors.controller, help::controller_option)->required();
  attractors_cmd->add_option("--omega", attractors.omega, help::census_omega_option)->required();
  attractors_cmd->add_option("--starts", attractors.starts, help::census_starts_option);
  attractors_cmd->add_option("--format", attractors.format, help::census_format_option)
      ->check(CLI::IsMember({"json", "csv"}));
  attractors_cmd->add_option("--jobs", attractors.jobs, help::jobs_option)->check(in_schema("--jobs"));
  attractors_cmd->add_option("--out", attractors.out, help::census_out_option);
  attractors_cmd->add_flag("--force", attractors.force, help::force_option);
  attractors_cmd->add_option("--set", attractors.overrides, help::set_option);

  ReportCommandOptions report;
  CLI::App* report_cmd =
      app.add_subcommand("report", "Run a study and write its HTML report, handout, summary and data");
  report_cmd->add_option("study", report.study, help::study_option)->required();
  report_cmd->add_option("--out", report.out, help::out_option);
  report_cmd->add_option("--jobs", report.jobs, help::jobs_option)->check(in_schema("--jobs"));
  report_cmd->add_flag("--no-cache", report.no_cache, "Recompute every result instead of reusing the cache");
  report_cmd->add_option("--templates", report.templates, help::templates_option);
  report_cmd->add_flag("--force", report.force, help::force_option);
  report_cmd->add_option("--set", report.overrides, help::set_option);
  report_cmd->add_flag("--check", report.check,
                       "Exit 3 when a check against the study's claims fails (paper onsets beyond "
                       "paper.onset_tolerance, the delay beyond paper.delay_tolerance, a stated regime not "
                       "reproduced) unless [[paper.expected_failures]] lists it, and also when a listed one passes; "
                       "the report is written either way. Without --check the exit status ignores them");

  DiffOptions diff;
  CLI::App* diff_cmd = app.add_subcommand(
      "diff",
      "Compare two reports: the inputs first, then every verdict kind (onsets, delay, envelope, per-speed classes, "
      "section points, claims, maps, details, paper figures, findings). Exit 0 when nothing changed beyond "
      "--tolerance, 4 when some kind did, 2 when OLD or NEW cannot be read");
  diff_cmd->add_option("old", diff.old_report, "OLD: a report folder or its summary.json")->required();
  diff_cmd->add_option("new", diff.new_report, "NEW: a report folder or its summary.json")->required();
  diff_cmd->add_option("--format", diff.format, "md (Markdown, for a CI step summary) or json")
      ->check(CLI::IsMember({"md", "json"}));
  diff_cmd->add_option("--tolerance", diff.tolerance,
                       "Largest drift that passes: in Ω for onsets, the delay, envelope edges and map onsets, in units "
                       "of the magnet gap for section points and radii, absolute for multipliers and other envelope "
                       "numbers (default: OLD's status.onset_tolerance, else 0.01; never NEW's)");
  diff_cmd->add_option("--out", diff.out,
                       "Also write DIR/diff.md, DIR/diff.json and DIR/<controller>-diff-bifurcation-x.{svg,png} "
                       "(old grey, new in colour). DIR is new, empty or one whirl wrote, like a report's");
  diff_cmd->add_flag("--force", diff.force, help::force_option);

  app.footer(help::top);
  orbit_cmd->footer(help::orbit);
  sweep_cmd->footer(help::sweep);
  report_cmd->footer(help::report);
  diff_cmd->footer(help::diff);
  map_cmd->footer(help::map);
  runup_cmd->footer(help::runup);
  drop_cmd->footer(help::drop);
  attractors_cmd->footer(help::attractors);

  // An unknown command (or none) is named with the list of commands, not only "A subcommand is required".
  std::string commands;
  bool known = false;
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
    commands += (commands.empty() ? "" : ", ") + sub->get_name();
    if (argc > 1 && sub->check_name(argv[1])) known = true;
  }
  if (argc > 1 && argv[1][0] != '-' && !known) {
    std::cerr << "whirl: unknown command '" << argv[1] << "'; the commands are " << commands
              << " (whirl --help, whirl COMMAND --help)\n";
    return whirl::exit_status::bad_input;
  }
  if (argc == 1) {
    std::cerr << "whirl: a command is required: " << commands << " (whirl --help, whirl COMMAND --help)\n";
    return whirl::exit_status::bad_input;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int status = app.exit(e);
    return status == 0 ? 0 : 2;
  }
  // Only map chains and census speeds are dealt over ranks; the other commands run once, on rank 0.
  if (whirl::rank_index() != 0 && !*map_cmd && !*report_cmd && !*attractors_cmd) return 0;
  const int status = [&]() -> int {
    try {
      if (*orbit_cmd) return run_orbit_command(orbit);
      if (*sweep_cmd) return run_sweep_command(sweep);
      if (*report_cmd) return run_report_command(report);
      if (*diff_cmd) return run_diff_command(diff);
      if (*map_cmd) return run_map_command(map);
      if (*runup_cmd) return run_runup_command(runup);
      if (*drop_cmd) return run_drop_command(drop);
      if (*attractors_cmd) return run_attractors_command(attractors);
    } catch (const whirl::StudyError& e) {
      std::cerr << e.what() << '\n';
      return whirl::exit_status::bad_input;
    } catch (const whirl::ReportInputError& e) {  // an --out whirl must not replace, an unwritable folder
      std::cerr << e.what() << '\n';
      return whirl::exit_status::bad_input;
    } catch (const std::bad_alloc&) {
      std::cerr << "whirl: out of memory (the run needed more than this process may allocate: its RAM or its "
                   "address-space limit, ulimit -v); fewer sweep speeds, section points or census starts\n";
      return whirl::exit_status::failure;
    } catch (const std::exception& e) {
      std::cerr << "whirl: " << e.what() << '\n';
      return whirl::exit_status::failure;
    }
    return whirl::exit_status::failure;
  }();
  // Rank 0 failed (bad --out, I/O) while other ranks may wait for map chains: end them too.
  if (status == whirl::exit_status::failure || status == whirl::exit_status::bad_input) whirl::abort_ranks(status);
  return status;
}
