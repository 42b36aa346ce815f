add_library(whirl_model STATIC
  params.cpp
  forces.cpp
  rhs.cpp
  rotor_system.cpp)
target_include_directories(whirl_model PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(whirl_model PUBLIC Eigen3::Eigen PRIVATE whirl_base whirl_warnings)
