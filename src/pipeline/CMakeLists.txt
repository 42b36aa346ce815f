# What runs (docs/architecture.md): the stages of a report over a study — sweeps, onsets, details, cascade,
# Mathieu, stability, maps, census — with the result cache, the work estimate, the provenance of a run and
# the one mechanism that deals tasks to threads and MPI ranks.
add_library(whirl_pipeline STATIC
  provenance.cpp
  cache.cpp
  strike_trace.cpp
  census_result.cpp
  census_stage.cpp
  map_stage.cpp
  runs.cpp
  transient_stage.cpp
  machine_report.cpp
  work_estimate.cpp)
target_include_directories(whirl_pipeline PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(whirl_pipeline PUBLIC whirl_base whirl_study whirl::core whirl_render nlohmann_json::nlohmann_json
                      PRIVATE whirl_warnings)
execute_process(COMMAND git -C ${PROJECT_SOURCE_DIR} rev-parse --short=12 HEAD
                OUTPUT_VARIABLE WHIRL_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT WHIRL_GIT_COMMIT)
  set(WHIRL_GIT_COMMIT unknown)
endif()
set_source_files_properties(provenance.cpp PROPERTIES COMPILE_DEFINITIONS
  "WHIRL_VERSION=\"${PROJECT_VERSION}\";WHIRL_GIT_COMMIT=\"${WHIRL_GIT_COMMIT}\";WHIRL_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
# Map chains and census speeds over MPI ranks when Open MPI is found (WHIRL_WITH_MPI), else on threads only.
if(WHIRL_WITH_MPI)
  target_sources(whirl_pipeline PRIVATE map_ranks_mpi.cpp)
  target_link_libraries(whirl_pipeline PUBLIC MPI::MPI_CXX)
  target_compile_definitions(whirl_pipeline PUBLIC WHIRL_WITH_MPI=1)
else()
  target_sources(whirl_pipeline PRIVATE map_ranks_local.cpp)
endif()
add_library(whirl::pipeline ALIAS whirl_pipeline)
