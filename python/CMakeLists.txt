# The Python module (docs/python.md): the package flapsim in build/python/flapsim/ (__init__.py and the
# extension _flapsim, linked against libflapsim_core), so that PYTHONPATH=build/python python3 finds it,
# and installed into P/lib/python3.X/dist-packages/flapsim/. Built for Debian's python3 (python3-numpy is
# for it) unless -DPython3_EXECUTABLE names another interpreter: one ahead of it on PATH (pyenv, a
# virtualenv) may lack NumPy.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module NumPy)
find_package(pybind11 CONFIG REQUIRED)
set(FLAPSIM_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} PARENT_SCOPE)  # the interpreter of tests/ and bench/

file(GLOB FLAPSIM_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pybind11_add_module(flapsim_python MODULE NO_EXTRAS ${FLAPSIM_PYTHON_SOURCES})  # no LTO: its serial-link warning
target_link_libraries(flapsim_python PRIVATE flapsim_core OpenMP::OpenMP_CXX)
set(FLAPSIM_PYTHON_DIR ${PROJECT_BINARY_DIR}/python/flapsim)
set_target_properties(flapsim_python PROPERTIES OUTPUT_NAME _flapsim LIBRARY_OUTPUT_DIRECTORY ${FLAPSIM_PYTHON_DIR})
configure_file(flapsim/__init__.py ${FLAPSIM_PYTHON_DIR}/__init__.py COPYONLY)

set(FLAPSIM_PYTHON_INSTALL_DIR
    ${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages
    CACHE STRING "Where cmake --install puts the flapsim package, relative to the prefix")
flapsim_rpath_to_libdir(module_rpath ${FLAPSIM_PYTHON_INSTALL_DIR}/flapsim)
set_target_properties(flapsim_python PROPERTIES INSTALL_RPATH "${module_rpath}")
install(TARGETS flapsim_python LIBRARY DESTINATION ${FLAPSIM_PYTHON_INSTALL_DIR}/flapsim)
install(FILES flapsim/__init__.py DESTINATION ${FLAPSIM_PYTHON_INSTALL_DIR}/flapsim)
