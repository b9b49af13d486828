# Benchmarks: executables, never ctests.
add_executable(trace_bench trace_bench.cpp)
target_link_libraries(trace_bench PRIVATE q3light)
set_target_properties(trace_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
add_executable(lightmap_compare lightmap_compare.cpp)
target_link_libraries(lightmap_compare PRIVATE q3bsp PkgConfig::STB)
set_target_properties(lightmap_compare PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
