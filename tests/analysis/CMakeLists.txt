whirl_test(analysis_tests
  SOURCES spectrum_test.cpp mathieu_test.cpp
  LIBS whirl::core)
