whirl_test(cli_tests
  SOURCES report_test.cpp
  LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(cli_tests PRIVATE WHIRL_BINARY="$<TARGET_FILE:whirl>")
add_dependencies(cli_tests whirl)

whirl_test(cli_ci_tests
  SOURCES diff_command_test.cpp
  LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(cli_ci_tests PRIVATE WHIRL_BINARY="$<TARGET_FILE:whirl>")
add_dependencies(cli_ci_tests whirl)
