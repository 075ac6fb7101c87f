# deal.II elastoplastic FEM strength-reduction reference (issue 5): slope-fem and its tests.
# Only strength_reduction_solver.cc includes deal.II; everything else is plain C++.
find_package(deal.II 9.4 REQUIRED HINTS /usr/share/cmake/deal.II)

# Plain C++ parts: structured mesher and strength-reduction plan.
add_library(slope_fem_core STATIC mesh.cc strength_reduction.cc)
target_include_directories(slope_fem_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(slope_fem_core PUBLIC slope_scene)
target_compile_options(slope_fem_core PRIVATE ${SLOPE_WARNINGS})

add_executable(slope-fem main.cc strength_reduction_solver.cc)
DEAL_II_SETUP_TARGET(slope-fem)
target_link_libraries(slope-fem slope_fem_core nlohmann_json::nlohmann_json CLI11::CLI11)
target_compile_options(slope-fem PRIVATE ${SLOPE_WARNINGS} -Wno-missing-braces)

# ---- tests -------------------------------------------------------------------------------
add_executable(test_fem_return_mapping tests/test_return_mapping.cc)
target_include_directories(test_fem_return_mapping PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(test_fem_return_mapping PRIVATE ${SLOPE_WARNINGS})

set(SLOPE_FEM_PYTHON /usr/bin/python3)
set(SLOPE_FEM_SCENES ${PROJECT_SOURCE_DIR}/verification/scenes)
set(SLOPE_FEM_TESTS ${CMAKE_CURRENT_SOURCE_DIR}/tests)
set(SLOPE_FEM_WORK ${CMAKE_BINARY_DIR}/fem_test_output)

add_test(NAME fem_return_mapping COMMAND test_fem_return_mapping)
set_tests_properties(fem_return_mapping PROPERTIES LABELS "quick;fem")

add_test(NAME fem_gravity_column
         COMMAND ${SLOPE_FEM_PYTHON} ${SLOPE_FEM_TESTS}/check_gravity_column.py
                 $<TARGET_FILE:slope-fem> ${SLOPE_FEM_SCENES} ${SLOPE_FEM_WORK}/column)
set_tests_properties(fem_gravity_column PROPERTIES LABELS "quick;fem")

add_test(NAME fem_bad_input
         COMMAND ${SLOPE_FEM_PYTHON} ${SLOPE_FEM_TESTS}/check_bad_input.py
                 $<TARGET_FILE:slope-fem> ${SLOPE_FEM_SCENES} ${SLOPE_FEM_WORK}/bad_input)
set_tests_properties(fem_bad_input PROPERTIES LABELS "quick;fem")

add_test(NAME fem_griffiths_lane_fos
         COMMAND ${SLOPE_FEM_PYTHON} ${SLOPE_FEM_TESTS}/check_griffiths_lane.py
                 $<TARGET_FILE:slope-fem> ${SLOPE_FEM_SCENES} ${SLOPE_FEM_WORK}/griffiths_lane)
set_tests_properties(fem_griffiths_lane_fos PROPERTIES LABELS "quick;fem" TIMEOUT 120)

add_test(NAME fem_griffiths_lane_refinement
         COMMAND ${SLOPE_FEM_PYTHON} ${SLOPE_FEM_TESTS}/check_refinement.py
                 $<TARGET_FILE:slope-fem> ${SLOPE_FEM_SCENES} ${SLOPE_FEM_WORK}/refinement)
set_tests_properties(fem_griffiths_lane_refinement PROPERTIES LABELS "full;fem" TIMEOUT 3600)
