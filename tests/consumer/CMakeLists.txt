# A project outside flapsim's tree built against an installed prefix (tests/install/check_install.cmake):
# find_package(flapsim) and flapsim::core, and flapsim::render when the prefix has it.
cmake_minimum_required(VERSION 3.25)
project(flapsim_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(flapsim 0.1 REQUIRED)
add_executable(run_case run_case.cpp)
target_link_libraries(run_case PRIVATE flapsim::core)

if(TARGET flapsim::render)
  add_executable(encode_image encode_image.cpp)
  target_link_libraries(encode_image PRIVATE flapsim::render)
endif()
