whirl_test(output_tests
  SOURCES html_test.cpp handout_test.cpp junit_test.cpp summary_test.cpp summary_markdown_test.cpp report_csv_test.cpp
          report_diff_test.cpp report_figures_test.cpp figure_writer_test.cpp machine_test.cpp map_output_test.cpp page_media_test.cpp
          paper_figure_set_test.cpp machine_figures_test.cpp write_root_test.cpp
  LIBS whirl_output)

whirl_test(report_run_tests
  SOURCES report_test.cpp
  LIBS whirl_output)

# The page's first screens and weight, in headless Chromium (skipped without it).
add_test(NAME Page.FirstScreenShowsTheStatusAndThreeFindings
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/first_screen_test.sh $<TARGET_FILE:whirl> ${PROJECT_SOURCE_DIR})
set_tests_properties(Page.FirstScreenShowsTheStatusAndThreeFindings PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
