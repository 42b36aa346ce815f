whirl_test(cli_tests
  SOURCES report_test.cpp
  LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(cli_tests PRIVATE WHIRL_BINARY="$<TARGET_FILE:whirl>")
add_dependencies(cli_tests whirl)

# Hostile and careless input against the built binary (tiny studies, seconds).
whirl_test(hostile_tests
  SOURCES hostile_test.cpp
  LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(hostile_tests PRIVATE WHIRL_BINARY="$<TARGET_FILE:whirl>")
add_dependencies(hostile_tests whirl)

whirl_test(cli_ci_tests
  SOURCES diff_command_test.cpp status_agreement_test.cpp
  LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(cli_ci_tests PRIVATE WHIRL_BINARY="$<TARGET_FILE:whirl>")
add_dependencies(cli_ci_tests whirl)

whirl_test(cli_help_tests
  SOURCES main_test.cpp
  LIBS)
target_compile_definitions(cli_help_tests PRIVATE WHIRL_BINARY="$<TARGET_FILE:whirl>" WHIRL_BINARY_DIR="${CMAKE_BINARY_DIR}")
add_dependencies(cli_help_tests whirl)

whirl_test(map_command_tests
  SOURCES map_command_test.cpp
  LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(map_command_tests PRIVATE WHIRL_BINARY="$<TARGET_FILE:whirl>")
add_dependencies(map_command_tests whirl)

whirl_test(transient_command_tests
  SOURCES transient_command_test.cpp
  LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(transient_command_tests PRIVATE WHIRL_BINARY="$<TARGET_FILE:whirl>")
add_dependencies(transient_command_tests whirl)

whirl_test(attractors_command_tests
  SOURCES attractors_command_test.cpp
  LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(attractors_command_tests PRIVATE WHIRL_BINARY="$<TARGET_FILE:whirl>")
add_dependencies(attractors_command_tests whirl)

whirl_test(units_command_tests
  SOURCES units_command_test.cpp
  LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(units_command_tests PRIVATE WHIRL_BINARY="$<TARGET_FILE:whirl>")
add_dependencies(units_command_tests whirl)
