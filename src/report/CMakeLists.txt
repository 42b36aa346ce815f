# The study loader: the only code in whirl that reads TOML (DESIGN §4, STYLE §5).
add_library(whirl_study STATIC
  study.cpp)
target_include_directories(whirl_study PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(whirl_study PUBLIC whirl_integrate whirl_model PRIVATE tomlplusplus::tomlplusplus whirl_warnings)

# The report stage: from a study to runs, JSON, figures and documents.
add_library(whirl_report STATIC
  run_settings.cpp
  results_json.cpp)
target_include_directories(whirl_report PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(whirl_report PUBLIC whirl_study whirl::core whirl::render nlohmann_json::nlohmann_json
                      PRIVATE whirl_warnings)
add_library(whirl::report ALIAS whirl_report)
