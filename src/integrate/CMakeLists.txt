add_library(whirl_integrate STATIC
  flow.cpp
  stroboscope.cpp)
target_include_directories(whirl_integrate PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(whirl_integrate PUBLIC whirl_model whirl_base PRIVATE whirl_warnings)
