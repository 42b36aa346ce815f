# whirl_base: what every layer may use and that belongs to none: how numbers are written into text, splitting,
# joining and trimming strings, a stopwatch for stage times, and WHIRL_ASSERT for invariants. No dependency.
add_library(whirl_base STATIC
  number_text.cpp
  strings.cpp
  check.cpp)
target_include_directories(whirl_base PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(whirl_base PRIVATE whirl_warnings)
