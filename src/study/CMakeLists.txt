# The study layer: the only code in whirl that reads TOML (docs/interfaces.md) — a TOML reader with source
# positions, the `--set` override parser, the study schema — and the run settings a study gives the analysis.
add_library(whirl_study STATIC
  toml_reader.cpp
  overrides.cpp
  study.cpp
  study_schema.cpp
  schema_reader.cpp
  study_reference.cpp
  units_reader.cpp
  run_settings.cpp
  transient_spec.cpp
  transient_study.cpp
  map_study.cpp
  comparison_roles.cpp)
target_include_directories(whirl_study PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(whirl_study PUBLIC whirl_analysis whirl_integrate whirl_model whirl_figure
                      PRIVATE whirl_base tomlplusplus::tomlplusplus whirl_warnings)
