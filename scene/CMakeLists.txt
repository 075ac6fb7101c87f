# The scene module: parsing and validation of scene files, shared by both solvers.
add_library(slope_scene STATIC scene_reader.cpp scene_rules.cpp strength.cpp toml_precheck.cpp)
target_include_directories(slope_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(slope_scene PRIVATE tomlplusplus::tomlplusplus)
target_compile_options(slope_scene PRIVATE ${SLOPE_WARNINGS})
set_target_properties(slope_scene PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Unit tests (GoogleTest), one binary: scene/tests/.
if(BUILD_TESTING OR NOT DEFINED BUILD_TESTING)
  add_subdirectory(tests)
endif()
