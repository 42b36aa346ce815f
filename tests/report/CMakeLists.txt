whirl_test(html_tests
  SOURCES html_test.cpp page_media_test.cpp
  LIBS whirl_report)

whirl_test(report_run_tests
  SOURCES report_test.cpp cache_test.cpp
  LIBS whirl_report)

whirl_test(findings_tests
  SOURCES envelope_test.cpp findings_test.cpp comparison_test.cpp bifurcation_text_test.cpp summary_test.cpp paper_figures_test.cpp
          verdict_test.cpp
  LIBS whirl_report)

whirl_test(handout_tests
  SOURCES handout_test.cpp strike_trace_test.cpp
  LIBS whirl_report)

whirl_test(method_tests
  SOURCES method_test.cpp
  LIBS whirl_report)

whirl_test(report_ci_tests
  SOURCES status_test.cpp summary_markdown_test.cpp junit_test.cpp report_diff_test.cpp
  LIBS whirl_report)

whirl_test(map_tests
  SOURCES map_study_test.cpp map_output_test.cpp map_stage_test.cpp
  LIBS whirl_report)

whirl_test(report_figures_tests
  SOURCES report_figures_test.cpp figure_captions_test.cpp figure_writer_test.cpp report_csv_test.cpp
  LIBS whirl_report)

whirl_test(machine_tests
  SOURCES machine_test.cpp
  LIBS whirl_report)
