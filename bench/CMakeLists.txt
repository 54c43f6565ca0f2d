# One Google Benchmark executable per bench_*.cpp; run them by hand (they are not tests). See docs/performance.md.
find_package(benchmark REQUIRED)
file(GLOB FLAPSIM_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${FLAPSIM_BENCHES})
  get_filename_component(name ${src} NAME_WE)
  if(name MATCHES "render|video|plot" AND NOT FLAPSIM_WITH_RENDER)
    continue()  # a core-only build has no renderer (nor plots) to measure
  endif()
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE flapsim_core OpenMP::OpenMP_CXX benchmark::benchmark)
  if(FLAPSIM_WITH_RENDER AND name MATCHES "render|video")
    target_link_libraries(${name} PRIVATE flapsim_render)
  endif()
  if(name STREQUAL "bench_plot")
    target_link_libraries(${name} PRIVATE flapsim_plot)
  endif()
endforeach()

# bench_startup spawns the built program and the Python module.
target_compile_definitions(bench_startup PRIVATE FLAPSIM_BINARY="$<TARGET_FILE:flapsim>"
                                                 FLAPSIM_PEER_CASE="${FLAPSIM_BUILD_DATA_DIR}/cases/peer_flap.toml")
add_dependencies(bench_startup flapsim)
if(FLAPSIM_WITH_PYTHON)
  target_compile_definitions(bench_startup PRIVATE FLAPSIM_PYTHON="${FLAPSIM_PYTHON_EXECUTABLE}"
                                                   FLAPSIM_PYTHON_PATH="${PROJECT_BINARY_DIR}/python")
  add_dependencies(bench_startup flapsim_python)
endif()

# bench_sweep spawns the program on the peer case, in one process and under mpirun when built with MPI.
target_compile_definitions(bench_sweep PRIVATE FLAPSIM_BINARY="$<TARGET_FILE:flapsim>"
                                               FLAPSIM_PEER_CASE="${FLAPSIM_BUILD_DATA_DIR}/cases/peer_flap.toml")
if(FLAPSIM_WITH_MPI)
  target_compile_definitions(bench_sweep PRIVATE FLAPSIM_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
add_dependencies(bench_sweep flapsim)
