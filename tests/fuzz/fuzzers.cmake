# The fuzz targets and their seeds: tests/fuzz/corpus/<target>/ (the bad inputs of the tests) and the
# shipped assets. The moth's wing model becomes one seed at configure time, in fuzz_wing_model.cpp's form
# (its five files joined by "----" lines).
set(FLAPSIM_FUZZ_TARGETS case_parser wing_model kinematics http_request)
set(corpus ${CMAKE_CURRENT_LIST_DIR}/corpus)
set(FLAPSIM_FUZZ_SEEDS_case_parser "${corpus}/case_parser;${PROJECT_SOURCE_DIR}/assets/cases")
set(FLAPSIM_FUZZ_SEEDS_kinematics "${corpus}/kinematics;${PROJECT_SOURCE_DIR}/assets/kinematics")
set(FLAPSIM_FUZZ_SEEDS_http_request "${corpus}/http_request")

set(model_seeds ${CMAKE_BINARY_DIR}/fuzz-seeds/wing_model)
file(MAKE_DIRECTORY ${model_seeds})
set(seed "")
foreach(part materials.toml sections.toml nodes.csv elements.csv outline.csv)
  file(READ ${PROJECT_SOURCE_DIR}/assets/moth/${part} text)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/assets/moth/${part})
  if(seed STREQUAL "")
    set(seed "${text}")
  else()
    string(APPEND seed "\n----\n${text}")
  endif()
endforeach()
file(WRITE ${model_seeds}/moth "${seed}")
set(FLAPSIM_FUZZ_SEEDS_wing_model "${corpus}/wing_model;${model_seeds}")
