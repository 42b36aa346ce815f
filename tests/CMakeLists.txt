find_package(GTest REQUIRED)
include(GoogleTest)

# whirl_test(<name> SOURCES <files...> LIBS <targets...>): one GoogleTest binary, its tests registered with CTest.
function(whirl_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main whirl_warnings)
  target_compile_definitions(${name} PRIVATE WHIRL_SOURCE_DIR="${WHIRL_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

add_subdirectory(model)
add_subdirectory(integrate)
add_subdirectory(analysis)
add_subdirectory(figure)
add_subdirectory(render)
add_subdirectory(report)
add_subdirectory(cli)
add_subdirectory(docs)

if(WHIRL_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
