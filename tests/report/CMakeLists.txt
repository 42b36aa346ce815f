whirl_test(report_tests
  SOURCES envelope_test.cpp findings_test.cpp comparison_test.cpp bifurcation_text_test.cpp paper_figures_test.cpp
          verdict_test.cpp onset_attribution_test.cpp status_test.cpp figure_captions_test.cpp method_test.cpp
          transients_test.cpp units_text_test.cpp
  LIBS whirl_output)
