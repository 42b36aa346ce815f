# What is said (docs/architecture.md): computed facts into words — the comparison with the paper, the
# findings, the operating envelope, the verdicts and claim checks, what moves the onset, the captions and
# the Method facts. No file format is written here.
add_library(whirl_report STATIC
  method.cpp
  transients.cpp
  units_text.cpp
  envelope.cpp
  verdict.cpp
  paper_figures.cpp
  onset_attribution.cpp
  findings.cpp
  bifurcation_text.cpp
  comparison.cpp
  figure_captions.cpp
  status.cpp)
target_include_directories(whirl_report PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(whirl_report PUBLIC whirl_pipeline PRIVATE whirl_warnings)
add_library(whirl::report ALIAS whirl_report)
