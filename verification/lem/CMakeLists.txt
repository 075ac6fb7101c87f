# Limit-equilibrium cross-check: Bishop's simplified method with a critical-circle search
# (docs/lem.md). Library slope_lem, command slope-lem, tests labelled "quick;lem".
if(NOT TARGET GTest::gtest_main)
  find_package(GTest REQUIRED)
endif()
if(NOT DEFINED SLOPE_SCENES)
  set(SLOPE_SCENES ${PROJECT_SOURCE_DIR}/verification/scenes)
endif()

add_library(slope_lem STATIC bishop.cpp)
target_include_directories(slope_lem PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(slope_lem PUBLIC slope_scene)
target_compile_options(slope_lem PRIVATE ${SLOPE_WARNINGS})

add_executable(slope-lem slope_lem.cpp)
target_link_libraries(slope-lem PRIVATE slope_lem CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_options(slope-lem PRIVATE ${SLOPE_WARNINGS})

add_executable(test_lem test_lem.cpp)
target_link_libraries(test_lem PRIVATE slope_lem GTest::gtest GTest::gtest_main)
target_compile_definitions(test_lem PRIVATE LEM_SCENE_DIR="${SLOPE_SCENES}")
target_compile_options(test_lem PRIVATE ${SLOPE_WARNINGS})
add_test(NAME lem_bishop COMMAND test_lem)

# Command line: exit status and output (cli_check.cmake runs the command and checks both).
add_test(NAME lem_cli_missing_scene
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:slope-lem> -DRC=2 -DREGEX=no_such_scene.toml
                 "-DARGS=${CMAKE_CURRENT_BINARY_DIR}/no_such_scene.toml"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_check.cmake)
add_test(NAME lem_cli_bad_override
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:slope-lem> -DRC=2 "-DREGEX=material.no_such_key: unknown key"
                 "-DARGS=${SLOPE_SCENES}/gravity_column.toml;--set;material.no_such_key=1"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_check.cmake)
# A flat-topped column has no slope: no circle has a driving moment.
add_test(NAME lem_cli_no_slope
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:slope-lem> -DRC=1 "-DREGEX=no admissible slip circle"
                 "-DARGS=${SLOPE_SCENES}/gravity_column.toml"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_check.cmake)
set_tests_properties(lem_bishop lem_cli_missing_scene lem_cli_bad_override lem_cli_no_slope
                     PROPERTIES LABELS "quick;lem")
if(EXISTS ${SLOPE_SCENES}/griffiths_lane_ex1.toml)
  # Bishop & Morgenstern chart 1.380, within 3%: FOS printed in [1.34, 1.42].
  add_test(NAME lem_cli_griffiths_lane
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:slope-lem> -DRC=0
                   "-DREGEX=FOS = 1\\.(3[4-9]|4[0-2])"
                   "-DARGS=${SLOPE_SCENES}/griffiths_lane_ex1.toml;--out;${CMAKE_CURRENT_BINARY_DIR}/griffiths_lane_ex1_lem.json"
                   -DJSON=${CMAKE_CURRENT_BINARY_DIR}/griffiths_lane_ex1_lem.json
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_check.cmake)
  set_tests_properties(lem_cli_griffiths_lane PROPERTIES LABELS "quick;lem")
endif()
