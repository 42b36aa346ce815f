# The report stage: from a study to runs, JSON, figures and documents.
add_library(whirl_report STATIC
  method.cpp
  results_json.cpp
  cache.cpp
  strike_trace.cpp
  runs.cpp
  envelope.cpp
  verdict.cpp
  paper_figures.cpp
  findings.cpp
  bifurcation_text.cpp
  comparison.cpp
  figure_captions.cpp
  figure_writer.cpp
  report_csv.cpp
  machine.cpp
  machine_figures.cpp
  report_figures.cpp
  paper_figure_set.cpp
  status.cpp
  summary.cpp
  summary_markdown.cpp
  junit.cpp
  report_diff.cpp
  report_diff_text.cpp
  report_side.cpp
  handout.cpp
  data_uri.cpp
  page_media.cpp
  page_context.cpp
  provenance.cpp
  html.cpp
  work_estimate.cpp
  map_study.cpp
  map_output.cpp
  census_output.cpp
  map_stage.cpp
  publish.cpp
  report.cpp)
target_include_directories(whirl_report PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_include_directories(whirl_report SYSTEM PRIVATE ${KAINJOW_MUSTACHE_INCLUDE_DIR})
target_link_libraries(whirl_report PUBLIC whirl_base whirl_study whirl::core whirl::render nlohmann_json::nlohmann_json
                      PRIVATE whirl_warnings ZLIB::ZLIB)
execute_process(COMMAND git -C ${PROJECT_SOURCE_DIR} rev-parse --short=12 HEAD
                OUTPUT_VARIABLE WHIRL_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT WHIRL_GIT_COMMIT)
  set(WHIRL_GIT_COMMIT unknown)
endif()
target_compile_definitions(whirl_report PRIVATE
  WHIRL_VERSION="${PROJECT_VERSION}"
  WHIRL_GIT_COMMIT="${WHIRL_GIT_COMMIT}"
  WHIRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Map chains over MPI ranks when Open MPI is found (WHIRL_WITH_MPI), else on threads only.
if(WHIRL_WITH_MPI)
  target_sources(whirl_report PRIVATE map_ranks_mpi.cpp)
  target_link_libraries(whirl_report PUBLIC MPI::MPI_CXX)
  target_compile_definitions(whirl_report PUBLIC WHIRL_WITH_MPI=1)
else()
  target_sources(whirl_report PRIVATE map_ranks_local.cpp)
endif()
add_library(whirl::report ALIAS whirl_report)
