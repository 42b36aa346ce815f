add_executable(whirl
  main.cpp
  progress.cpp
  orbit_command.cpp
  sweep_command.cpp
  report_command.cpp
  diff_command.cpp
  map_command.cpp
  runup_command.cpp
  drop_command.cpp
  transient_output.cpp
  attractors_command.cpp)
target_include_directories(whirl PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(whirl PRIVATE whirl_study whirl_output CLI11::CLI11 whirl_warnings)
target_compile_definitions(whirl PRIVATE WHIRL_VERSION="${PROJECT_VERSION}"
                           WHIRL_STUDIES_DIR="${CMAKE_INSTALL_FULL_DATADIR}/whirl/studies"
                           WHIRL_DOC_DIR="${CMAKE_INSTALL_FULL_DOCDIR}")
install(TARGETS whirl RUNTIME DESTINATION bin)
