# One Google Benchmark executable per bench_*.cpp; run them by hand (they are not tests). See docs/performance.md.
find_package(benchmark REQUIRED)
file(GLOB FLAPSIM_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${FLAPSIM_BENCHES})
  get_filename_component(name ${src} NAME_WE)
  if(name MATCHES "render|video" AND NOT FLAPSIM_WITH_RENDER)
    continue()  # a core-only build has no renderer to measure
  endif()
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE flapsim_core benchmark::benchmark)
  if(FLAPSIM_WITH_RENDER AND name MATCHES "render|video")
    target_link_libraries(${name} PRIVATE flapsim_render)
  endif()
endforeach()
