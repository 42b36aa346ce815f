find_package(benchmark REQUIRED)

add_executable(core_bench core_bench.cpp)
target_link_libraries(core_bench PRIVATE whirl::core benchmark::benchmark whirl_warnings)

add_executable(render_bench render_bench.cpp)
target_link_libraries(render_bench PRIVATE whirl::render benchmark::benchmark whirl_warnings)

add_executable(sweep_bench sweep_bench.cpp)
target_link_libraries(sweep_bench PRIVATE whirl::core benchmark::benchmark whirl_warnings)
