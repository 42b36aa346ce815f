whirl_test(base_tests
  SOURCES number_text_test.cpp strings_test.cpp stopwatch_test.cpp check_test.cpp
  LIBS whirl_base)
