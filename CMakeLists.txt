cmake_minimum_required(VERSION 3.25)
project(flapsim VERSION 0.1.0 LANGUAGES CXX)

# Build types: Release (default), Debug, RelWithDebInfo and Asan (AddressSanitizer + UBSan).
option(FLAPSIM_WITH_RENDER "Build the OpenGL renderer and the figure/render/view commands (needs OSMesa, ImGui, FFmpeg)" ON)
option(FLAPSIM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(FLAPSIM_BUILD_BENCHMARKS "Build the Google Benchmark executables" ON)
option(FLAPSIM_WITH_PYTHON "Build the Python module (needs pybind11, NumPy and the Python headers)" ON)
# libFuzzer targets in tests/fuzz/ (clang; with the Asan build type, the sanitizer tree of scripts/sanitize)
option(FLAPSIM_FUZZERS "Build the libFuzzer targets (clang only); every source gets coverage instrumentation" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Debug, Release, RelWithDebInfo or Asan" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Never -ffast-math. -ffp-contract=off keeps reference numbers from drifting with the compiler;
# -fno-math-errno lets sqrt vectorise without changing any result.
add_compile_options(-Wall -Wextra -ffp-contract=off -fno-math-errno)
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")
set(CMAKE_CXX_FLAGS_ASAN "-O1 -gline-tables-only -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined")
set(CMAKE_EXE_LINKER_FLAGS_ASAN "-fsanitize=address,undefined")
set(CMAKE_SHARED_LINKER_FLAGS_ASAN "-fsanitize=address,undefined")

if(FLAPSIM_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "FLAPSIM_FUZZERS needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# The build tree holds the core library and the data where an installed prefix does, for the data is found
# relative to the library (core/io/shipped_data.hpp): build/lib/ and build/share/flapsim, a link to assets/.
# The program itself stays at the top: build/flapsim.
include(GNUInstallDirs)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR})
set(FLAPSIM_BUILD_DATA_DIR ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_DATADIR}/flapsim)
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_DATADIR})
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/assets ${FLAPSIM_BUILD_DATA_DIR} SYMBOLIC)

find_package(OpenMP REQUIRED COMPONENTS CXX)  # the core's Biot-Savart sums; the app, tests and benchmarks set threads
add_subdirectory(core)
if(FLAPSIM_WITH_RENDER AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/render/CMakeLists.txt)
  add_subdirectory(render)
else()
  set(FLAPSIM_WITH_RENDER OFF)
endif()
add_subdirectory(app)
include(cmake/install.cmake)
if(FLAPSIM_WITH_PYTHON)
  add_subdirectory(python)
endif()

if(FLAPSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FLAPSIM_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
