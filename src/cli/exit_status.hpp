// whirl's exit statuses (docs/interfaces.md, "Exit status"), named once: every command returns one of these.
#pragma once

namespace whirl::exit_status {

inline constexpr int done = 0;       // also --help and --version
inline constexpr int failure = 1;    // I/O or an internal error
inline constexpr int bad_input = 2;  // a study, override, option or --out refused, before any computation
inline constexpr int check_failed =
    3;  // report --check: a check failed that the study does not list, or a listed one passed
inline constexpr int changed = 4;  // diff: a verdict kind changed beyond its tolerance, or could not be compared

}  // namespace whirl::exit_status
