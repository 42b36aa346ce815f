whirl_test(model_tests
  SOURCES params_test.cpp forces_test.cpp forcing_test.cpp rhs_test.cpp ramp_system_test.cpp units_test.cpp
  LIBS whirl_model)
