whirl_test(integrate_tests
  SOURCES dopri5_test.cpp dop853_test.cpp hybrid_system_test.cpp hybrid_integrator_test.cpp stroboscope_test.cpp
          flow_test.cpp illinois_test.cpp
  LIBS whirl_integrate)
