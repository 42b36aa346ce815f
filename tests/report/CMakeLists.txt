whirl_test(report_tests
  SOURCES study_test.cpp
  LIBS whirl_study)
