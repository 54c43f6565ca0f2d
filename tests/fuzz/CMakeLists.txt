# libFuzzer targets, one per input parser (docs/testing.md): built with FLAPSIM_FUZZERS=ON (clang), run by
# the main tree's ctest (label fuzz) through run_fuzzer.cmake with the seeds of fuzzers.cmake.
include(${CMAKE_CURRENT_SOURCE_DIR}/fuzzers.cmake)
foreach(target IN LISTS FLAPSIM_FUZZ_TARGETS)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE flapsim_core)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
# The session's request parsing needs none of the renderer: its two sources, compiled in here.
target_sources(fuzz_http_request PRIVATE ${PROJECT_SOURCE_DIR}/app/view/input_event.cpp
                                         ${PROJECT_SOURCE_DIR}/app/view/request_head.cpp)
target_compile_definitions(fuzz_case_parser PRIVATE FLAPSIM_FUZZ_CASE_DIR="${PROJECT_SOURCE_DIR}/assets/cases")
