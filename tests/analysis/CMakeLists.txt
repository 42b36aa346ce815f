whirl_test(analysis_tests
  SOURCES
    classify_test.cpp
    lyapunov_test.cpp
    sweep_test.cpp
    onset_test.cpp
    shooting_test.cpp
    stability_test.cpp
    continuation_test.cpp
    speed_continuation_test.cpp
    spectrum_test.cpp
    mathieu_test.cpp
    param_map_test.cpp
    parallel_test.cpp
    arclength_test.cpp
    bearing_loads_test.cpp
    sensitivity_test.cpp
  LIBS whirl::core)
