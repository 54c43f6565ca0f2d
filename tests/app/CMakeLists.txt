# CLI tests: run the built `flapsim` program as a user would (exit status, stderr, output directory), and
# unit tests of the app's own helpers (progress bar text).
add_executable(flapsim_cli_tests test_cli.cpp test_progress.cpp ${PROJECT_SOURCE_DIR}/app/progress.cpp)
target_link_libraries(flapsim_cli_tests PRIVATE flapsim_core GTest::gtest GTest::gtest_main)
target_compile_definitions(flapsim_cli_tests PRIVATE FLAPSIM_BINARY="$<TARGET_FILE:flapsim>"
                                                     FLAPSIM_CASES_DIR="${PROJECT_SOURCE_DIR}/assets/cases")
add_dependencies(flapsim_cli_tests flapsim)
gtest_discover_tests(flapsim_cli_tests DISCOVERY_TIMEOUT 60)

# `flapsim view`'s server as a client meets it (cpp-httplib's client): the token, bad requests, events that
# restart the run, and a clean stop on SIGTERM.
if(FLAPSIM_WITH_RENDER)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
  add_executable(flapsim_view_tests test_view_server.cpp)
  target_link_libraries(flapsim_view_tests PRIVATE flapsim_core GTest::gtest GTest::gtest_main PkgConfig::HTTPLIB)
  target_compile_definitions(flapsim_view_tests PRIVATE FLAPSIM_BINARY="$<TARGET_FILE:flapsim>")
  add_dependencies(flapsim_view_tests flapsim)
  gtest_discover_tests(flapsim_view_tests DISCOVERY_TIMEOUT 60)
endif()
