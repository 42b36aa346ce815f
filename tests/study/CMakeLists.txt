whirl_test(study_tests
  SOURCES study_test.cpp toml_reader_test.cpp overrides_test.cpp run_settings_test.cpp transient_study_test.cpp
          units_study_test.cpp map_study_test.cpp key_ranges_test.cpp
          comparison_roles_test.cpp study_reference_test.cpp
  LIBS whirl_study whirl_figure tomlplusplus::tomlplusplus)

# Prints docs/study.md from the schema (scripts/update-study-reference).
add_executable(study_reference study_reference_main.cpp)
target_link_libraries(study_reference PRIVATE whirl_study whirl_warnings)
