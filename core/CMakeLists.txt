# flapsim_core: the solver, a shared library (installed as flapsim::core, cmake/install.cmake). Eigen,
# SuiteSparse (CHOLMOD), Spectra, OpenMP, and header-only toml++ and nlohmann_json for case files and
# outputs. No GL, no ImGui, no window. Its headers use Eigen, toml++ and nlohmann_json: those are public.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(spectra REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# Debian 12's SuiteSparse 5.12 ships neither a CMake package nor a .pc file for CHOLMOD.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_library(SUITESPARSECONFIG_LIBRARY suitesparseconfig REQUIRED)

file(GLOB_RECURSE FLAPSIM_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(flapsim_core SHARED ${FLAPSIM_CORE_SOURCES})
add_library(flapsim::core ALIAS flapsim_core)
set_target_properties(flapsim_core PROPERTIES EXPORT_NAME core VERSION ${PROJECT_VERSION}
                                              SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_include_directories(flapsim_core
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/flapsim>
  PRIVATE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(flapsim_core
  PUBLIC Eigen3::Eigen tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json
  PRIVATE Spectra::Spectra OpenMP::OpenMP_CXX ${CHOLMOD_LIBRARY} ${SUITESPARSECONFIG_LIBRARY} ${CMAKE_DL_LIBS})
# Calls inside the library bind inside it (as they did when it was static): no interposition to allow for.
target_compile_options(flapsim_core PRIVATE -fno-semantic-interposition)
target_compile_definitions(flapsim_core PUBLIC FLAPSIM_VERSION="${PROJECT_VERSION}")

# The data directory relative to the library's (core/io/shipped_data.cpp): "../share/flapsim" for the
# default layout. Relative, so the same holds in the build tree and in any installed or moved prefix.
file(RELATIVE_PATH FLAPSIM_DATA_FROM_LIBDIR ${CMAKE_INSTALL_FULL_LIBDIR} ${CMAKE_INSTALL_FULL_DATADIR}/flapsim)
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/io/shipped_data.cpp PROPERTIES
  COMPILE_DEFINITIONS FLAPSIM_DATA_FROM_LIBDIR="${FLAPSIM_DATA_FROM_LIBDIR}")

# The tree code's kernels select between computed values (the Gaussian's series and closed form); without
# trapping math GCC may compute both and blend, which is what vectorises them. No result changes: only the
# floating-point exception flags could, and nothing reads them.
set_source_files_properties(aero/particles/tree_sum.cpp PROPERTIES COMPILE_OPTIONS -fno-trapping-math)
