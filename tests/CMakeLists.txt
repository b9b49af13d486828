find_package(GTest REQUIRED)

add_library(q3testsupport STATIC support/test_support.cpp)
target_include_directories(q3testsupport PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(q3testsupport PUBLIC q3bsp PkgConfig::MINIZIP GTest::gtest)
target_compile_definitions(q3testsupport PUBLIC Q3MAP2_BINARY="$<TARGET_FILE:q3map2>")
add_dependencies(q3testsupport q3map2)

# Fast tests (label "unit") and the real-corpus group (label "corpus").
function(q3_test name)
  cmake_parse_arguments(T "" "LABEL" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE q3testsupport GTest::gtest_main ${T_LIBS})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS ${T_LABEL} TIMEOUT 900)
endfunction()

q3_test(bsp_file_test LABEL unit SOURCES bsp_file_test.cpp)
q3_test(bsp_fuzz_test LABEL unit SOURCES bsp_fuzz_test.cpp)
set_tests_properties(bsp_fuzz_test PROPERTIES ENVIRONMENT "GTEST_FILTER=BspFuzz.*")
add_test(NAME bsp_fuzz_corpus_test COMMAND bsp_fuzz_test --gtest_filter=BspFuzzCorpus.*)
set_tests_properties(bsp_fuzz_corpus_test PROPERTIES LABELS corpus TIMEOUT 900)
q3_test(bsp_corpus_test LABEL corpus SOURCES bsp_corpus_test.cpp)
