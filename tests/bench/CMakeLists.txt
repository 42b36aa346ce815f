find_package(benchmark REQUIRED)
# Boost.odeint (Debian libboost-dev, header only) is the peer baseline in sweep_bench; benchmark-only and
# optional: without it sweep_bench still builds and skips the peer.
find_package(Boost 1.71 QUIET)

add_executable(core_bench core_bench.cpp)
target_link_libraries(core_bench PRIVATE whirl::core benchmark::benchmark whirl_warnings)

add_executable(render_bench render_bench.cpp)
target_link_libraries(render_bench PRIVATE whirl::render benchmark::benchmark whirl_warnings)

add_executable(sweep_bench sweep_bench.cpp)
target_link_libraries(sweep_bench PRIVATE whirl::core benchmark::benchmark whirl_warnings)
if(Boost_FOUND)
  target_link_libraries(sweep_bench PRIVATE Boost::headers)
  target_compile_definitions(sweep_bench PRIVATE WHIRL_HAVE_ODEINT=1)
  # The same peer as a whole process, timed against `whirl sweep` (docs/numerics.md).
  add_executable(odeint_peer odeint_peer.cpp)
  target_link_libraries(odeint_peer PRIVATE whirl_model Boost::headers whirl_warnings)
else()
  message(STATUS "Boost not found: sweep_bench runs without the Boost.odeint peer baseline")
endif()

# The stability pass by arclength against natural continuation on a study (not a google benchmark: one run).
add_executable(stability_bench stability_bench.cpp)
target_link_libraries(stability_bench PRIVATE whirl_pipeline whirl_warnings)
target_compile_definitions(stability_bench PRIVATE WHIRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(runup_bench runup_bench.cpp)
target_link_libraries(runup_bench PRIVATE whirl::core benchmark::benchmark whirl_warnings)

# The attractor census per speed against one full classification per start.
add_executable(census_bench census_bench.cpp)
target_link_libraries(census_bench PRIVATE whirl::core benchmark::benchmark whirl_warnings)

# The work estimate of a report, per stage (tests/bench/estimate_bench.sh sets it beside measured time).
add_executable(estimate_bench estimate_main.cpp)
target_link_libraries(estimate_bench PRIVATE whirl_pipeline whirl_warnings)
