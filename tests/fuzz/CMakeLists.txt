# Fuzz harnesses, one per family of readers (fuzz_target.h). In the normal
# build each links replay_main.cpp and a unit test replays its regression
# files and seed inputs; with -DQ3L_FUZZ=ON (clang, scripts/fuzz.sh) each
# links libFuzzer instead and explores.
set(Q3L_FUZZ_HARNESSES bsp map text vfs model image hdr pages cache)
set(fuzz_libs_bsp q3bsp)
set(fuzz_libs_map q3map)
set(fuzz_libs_text q3bsp q3shaders)
set(fuzz_libs_vfs q3vfs)
set(fuzz_libs_model q3map)
set(fuzz_libs_image q3image)
set(fuzz_libs_hdr q3hdr)
set(fuzz_libs_pages q3l_utilities q3image)
set(fuzz_libs_cache q3l_incremental)

add_library(q3fuzzscratch STATIC fuzz_scratch.cpp)
target_include_directories(q3fuzzscratch PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
if(NOT Q3L_FUZZ)
  add_library(q3fuzzreplay STATIC replay_main.cpp)
  target_link_libraries(q3fuzzreplay PUBLIC q3fuzzscratch)
endif()

foreach(h ${Q3L_FUZZ_HARNESSES})
  add_executable(fuzz_${h} fuzz_${h}.cpp)
  target_link_libraries(fuzz_${h} PRIVATE q3fuzzscratch ${fuzz_libs_${h}})
  set_target_properties(fuzz_${h} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
  if(Q3L_FUZZ)
    target_link_options(fuzz_${h} PRIVATE -fsanitize=fuzzer)
  else()
    target_link_libraries(fuzz_${h} PRIVATE q3fuzzreplay)
    # Every crash the fuzzers found, and the small seeds kept in the tree.
    add_test(NAME fuzz_replay_${h}
             COMMAND fuzz_${h} ${CMAKE_CURRENT_SOURCE_DIR}/../fuzz_regressions/${h} ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${h})
    set_tests_properties(fuzz_replay_${h} PROPERTIES LABELS "${Q3L_UNIT_LABELS}" TIMEOUT 300)
  endif()
endforeach()
