# How it is written (docs/architecture.md): the report's files — the HTML page from templates/, the PDF
# handout, summary.json and summary.md, JUnit, the CSV tables and figure files, the diff of two reports —
# staged and published atomically; and run_report, which runs the pipeline and writes them.
add_library(whirl_output STATIC
  results_json.cpp
  figure_writer.cpp
  report_csv.cpp
  machine.cpp
  machine_figures.cpp
  report_figures.cpp
  paper_figure_set.cpp
  map_output.cpp
  census_output.cpp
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
  html.cpp
  publish.cpp
  report.cpp)
target_include_directories(whirl_output PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_include_directories(whirl_output SYSTEM PRIVATE ${KAINJOW_MUSTACHE_INCLUDE_DIR})
target_link_libraries(whirl_output PUBLIC whirl_report PRIVATE whirl_warnings ZLIB::ZLIB)
set_source_files_properties(report.cpp PROPERTIES COMPILE_DEFINITIONS "WHIRL_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
add_library(whirl::output ALIAS whirl_output)
