whirl_test(output_tests
  SOURCES html_test.cpp handout_test.cpp junit_test.cpp summary_test.cpp summary_markdown_test.cpp report_csv_test.cpp
          report_diff_test.cpp report_figures_test.cpp figure_writer_test.cpp machine_test.cpp map_output_test.cpp page_media_test.cpp
          write_root_test.cpp
  LIBS whirl_output)

whirl_test(report_run_tests
  SOURCES report_test.cpp
  LIBS whirl_output)
