# libFuzzer targets, one per input parser (docs/testing.md): built with FLAPSIM_FUZZERS=ON (clang). Each is
# also a test of this tree (label fuzz): 15 s from the seeds of fuzzers.cmake through run_fuzzer.cmake, so
# that ctest in the sanitizer tree (scripts/sanitize) runs every seed under ASan and UBSan, then fuzzes.
include(${CMAKE_CURRENT_SOURCE_DIR}/fuzzers.cmake)
foreach(target IN LISTS FLAPSIM_FUZZ_TARGETS)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE flapsim_core)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  add_test(NAME Fuzz.${target}
           COMMAND ${CMAKE_COMMAND} -DFUZZER=$<TARGET_FILE:fuzz_${target}> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/${target}
                   -DSECONDS=15 "-DSEEDS=${FLAPSIM_FUZZ_SEEDS_${target}}" -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.cmake)
  set_tests_properties(Fuzz.${target} PROPERTIES LABELS fuzz TIMEOUT 300)
endforeach()
# All of them and nothing else (scripts/sanitize --fuzz): the core and the targets, none of the suite.
list(TRANSFORM FLAPSIM_FUZZ_TARGETS PREPEND fuzz_ OUTPUT_VARIABLE fuzz_executables)
add_custom_target(fuzzers)
add_dependencies(fuzzers ${fuzz_executables})
# The session's request parsing needs none of the renderer: its two sources, compiled in here.
target_sources(fuzz_http_request PRIVATE ${PROJECT_SOURCE_DIR}/app/view/input_event.cpp
                                         ${PROJECT_SOURCE_DIR}/app/view/request_head.cpp)
target_compile_definitions(fuzz_case_parser PRIVATE FLAPSIM_FUZZ_CASE_DIR="${PROJECT_SOURCE_DIR}/assets/cases")
