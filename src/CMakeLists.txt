# One static library per layer; data flows model → integrate → analysis → figure → render, then study →
# pipeline (what runs) → report (what is said) → output (how it is written) → cli; src/base is what they
# all may use. tests/docs/layering_test.py fails on an include that goes up or sideways.
add_subdirectory(base)
add_subdirectory(model)
add_subdirectory(integrate)
add_subdirectory(analysis)
add_subdirectory(figure)
add_subdirectory(render)

# whirl::core is the simulation and analysis stack; whirl::render the figure layer and its back ends.
add_library(whirl_core INTERFACE)
target_link_libraries(whirl_core INTERFACE whirl_model whirl_integrate whirl_analysis)
add_library(whirl::core ALIAS whirl_core)

add_library(whirl_render_stack INTERFACE)
target_link_libraries(whirl_render_stack INTERFACE whirl_figure whirl_render)
add_library(whirl::render ALIAS whirl_render_stack)

add_subdirectory(study)
add_subdirectory(pipeline)
add_subdirectory(report)
add_subdirectory(output)
add_subdirectory(cli)

# scripts/coverage: gcov counters in the folders WHIRL_COVERAGE names (the top-level CMakeLists.txt).
set(whirl_folders base model integrate analysis figure render study pipeline report output cli)
set(whirl_counted ${WHIRL_COVERAGE})
if(WHIRL_COVERAGE STREQUAL "all")
  set(whirl_counted ${whirl_folders})
endif()
foreach(folder IN LISTS whirl_counted)
  if(NOT folder IN_LIST whirl_folders)
    message(FATAL_ERROR "WHIRL_COVERAGE: '${folder}' is not a src/ folder (${whirl_folders})")
  endif()
  set(target whirl_${folder})
  if(folder STREQUAL "cli")
    set(target whirl)
  endif()
  target_compile_options(${target} PRIVATE -O1 --coverage)
endforeach()
