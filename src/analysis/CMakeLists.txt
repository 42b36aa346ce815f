add_library(whirl_analysis STATIC
  shooting.cpp
  lyapunov.cpp
  classify.cpp
  sweep.cpp
  onset.cpp
  continuation.cpp
  speed_continuation.cpp
  stability.cpp
  spectrum.cpp
  mathieu.cpp
  param_map.cpp
  arclength.cpp
  runup.cpp
  drop.cpp
  attractor_census.cpp
  attractor_continuation.cpp
  bearing_loads.cpp
  sensitivity.cpp)
target_include_directories(whirl_analysis PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(whirl_analysis PUBLIC whirl_integrate whirl_model PkgConfig::FFTW3 Threads::Threads
                      PRIVATE whirl_base whirl_warnings)
