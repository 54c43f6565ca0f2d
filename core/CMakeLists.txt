# flapsim_core: the solver. Eigen, SuiteSparse (CHOLMOD), Spectra, OpenMP, and header-only toml++ and
# nlohmann_json for case files and outputs. No GL, no ImGui, no window.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(spectra REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)

# Debian 12's SuiteSparse 5.12 ships neither a CMake package nor a .pc file for CHOLMOD.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_library(SUITESPARSECONFIG_LIBRARY suitesparseconfig REQUIRED)

file(GLOB_RECURSE FLAPSIM_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(flapsim_core STATIC ${FLAPSIM_CORE_SOURCES})
target_include_directories(flapsim_core PUBLIC ${PROJECT_SOURCE_DIR} ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(flapsim_core
  PUBLIC Eigen3::Eigen Spectra::Spectra tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json
         OpenMP::OpenMP_CXX ${CHOLMOD_LIBRARY} ${SUITESPARSECONFIG_LIBRARY})
target_compile_definitions(flapsim_core PUBLIC FLAPSIM_SOURCE_ASSETS="${FLAPSIM_SOURCE_ASSETS}"
                                               FLAPSIM_VERSION="${PROJECT_VERSION}")

# The tree code's kernels select between computed values (the Gaussian's series and closed form); without
# trapping math GCC may compute both and blend, which is what vectorises them. No result changes: only the
# floating-point exception flags could, and nothing reads them.
set_source_files_properties(aero/particles/tree_sum.cpp PROPERTIES COMPILE_OPTIONS -fno-trapping-math)
