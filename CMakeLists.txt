cmake_minimum_required(VERSION 3.25)
project(whirl VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Headless visual reports of AMB rotor dynamics with auxiliary-bearing contact")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(WHIRL_BUILD_TESTS "Build the GoogleTest suite" ON)
option(WHIRL_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)  # the page's gzip-compressed table downloads
find_path(KAINJOW_MUSTACHE_INCLUDE_DIR kainjow/mustache.hpp REQUIRED)
# MPI is optional: found → `mpirun -np N whirl map …` deals map chains over ranks; else threads only.
find_package(MPI COMPONENTS CXX QUIET)
option(WHIRL_WITH_MPI "Run map chains on MPI ranks under mpirun (needs Open MPI)" ${MPI_CXX_FOUND})
if(WHIRL_WITH_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "WHIRL_WITH_MPI is on but no MPI (libopenmpi-dev) was found")
endif()
message(STATUS "whirl: MPI map ranks ${WHIRL_WITH_MPI}")

# Our own code compiles without warnings; third-party headers are included as SYSTEM by their targets.
add_library(whirl_warnings INTERFACE)
target_compile_options(whirl_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wmissing-declarations)
# .ci/run builds with warnings as errors (scripts/test passes WHIRL_WERROR through).
option(WHIRL_WERROR "Treat compiler warnings as errors" OFF)
if(WHIRL_WERROR)
  target_compile_options(whirl_warnings INTERFACE -Werror)
endif()
# The hot core's per-step invariants (WHIRL_DEBUG_ASSERT, src/base/check.hpp); on in scripts/sanitize.
option(WHIRL_DEBUG_ASSERTS "Check the hot core's per-step invariants" OFF)
if(WHIRL_DEBUG_ASSERTS)
  add_compile_definitions(WHIRL_DEBUG_ASSERTS=1)
endif()
# Sanitizers for every target, e.g. -DWHIRL_SANITIZE=address,undefined or =thread (scripts/sanitize).
set(WHIRL_SANITIZE "" CACHE STRING "Comma-separated -fsanitize= list for every target (empty: none)")
if(WHIRL_SANITIZE)
  add_compile_options(-fsanitize=${WHIRL_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${WHIRL_SANITIZE})
endif()

# gcov counters (scripts/coverage) for the listed src/ folders, e.g. "report;output", or "all": those folders
# compile at -O1 --coverage, the rest as the build type says; every binary links the gcov runtime.
set(WHIRL_COVERAGE "" CACHE STRING "src/ folders compiled with gcov counters (empty: none; all: every folder)")
if(WHIRL_COVERAGE)
  add_link_options(--coverage)
endif()

# Where the binary looks for templates when not told (--templates) and not installed.
set(WHIRL_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

include(GNUInstallDirs)  # before src/: the binary's help names the install folders
add_subdirectory(src)

# Installed: the binary, its templates (found at ../share/whirl/templates), the example studies and the
# man page.
install(DIRECTORY templates/ DESTINATION ${CMAKE_INSTALL_DATADIR}/whirl/templates)
install(FILES reports/paper.toml reports/quick.toml DESTINATION ${CMAKE_INSTALL_DATADIR}/whirl/studies)
install(FILES docs/whirl.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
# The documentation the report and the help texts name (share/doc/whirl/).
install(FILES README.md docs/model.md docs/numerics.md docs/calibration.md docs/interfaces.md docs/maps.md
              docs/summary.schema.json DESTINATION ${CMAKE_INSTALL_DOCDIR})

if(WHIRL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
