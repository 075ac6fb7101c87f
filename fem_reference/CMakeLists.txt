# deal.II elastoplastic FEM strength-reduction reference (issue 5): slope-fem and its tests.
# Only the deal.II program includes deal.II: strength_reduction_solver.h (the class) and the five
# files of its stages (setup, assembly, nonlinear_solve, postprocessing, refinement); the rest is
# plain C++.
find_package(deal.II 9.4 REQUIRED HINTS /usr/share/cmake/deal.II)

# Plain C++ parts: the structured mesher, the search of an adaptive refinement cycle.
add_library(slope_fem_core STATIC mesh.cc refinement_cycles.cc)
target_include_directories(slope_fem_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(slope_fem_core PUBLIC slope_scene slope_srm)
target_compile_options(slope_fem_core PRIVATE ${SLOPE_WARNINGS})

add_executable(slope-fem main.cc setup.cc assembly.cc nonlinear_solve.cc postprocessing.cc refinement.cc)
DEAL_II_SETUP_TARGET(slope-fem)
target_link_libraries(slope-fem slope_fem_core slope_reference nlohmann_json::nlohmann_json CLI11::CLI11)
target_compile_options(slope-fem PRIVATE ${SLOPE_WARNINGS} -Wno-missing-braces)

# ---- tests -------------------------------------------------------------------------------
find_package(GTest REQUIRED)
include(GoogleTest)
# Every test of this folder carries the label "fem". (gtest_discover_tests cannot pass a list as
# one property value, LABELS "quick;fem" would come out as LABELS quick, so "fem" comes from
# the directory and "quick" from each discovered test.)
set_property(DIRECTORY APPEND PROPERTY LABELS fem)

# One Gauss point of the return mapping against hand-computed values (no deal.II).
add_executable(test_fem_return_mapping tests/test_return_mapping.cc)
target_include_directories(test_fem_return_mapping PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_fem_return_mapping PRIVATE GTest::gtest GTest::gtest_main)
target_compile_options(test_fem_return_mapping PRIVATE ${SLOPE_WARNINGS})
gtest_discover_tests(test_fem_return_mapping PROPERTIES LABELS quick DISCOVERY_TIMEOUT 60)

# The dilatation projection of the B-bar elements on hand-made cells (no deal.II).
add_executable(test_fem_dilatation_projection tests/test_dilatation_projection.cc)
target_include_directories(test_fem_dilatation_projection PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_fem_dilatation_projection PRIVATE GTest::gtest GTest::gtest_main)
target_compile_options(test_fem_dilatation_projection PRIVATE ${SLOPE_WARNINGS})
gtest_discover_tests(test_fem_dilatation_projection PROPERTIES LABELS quick DISCOVERY_TIMEOUT 60)

set(SLOPE_FEM_SCENES ${PROJECT_SOURCE_DIR}/verification/scenes)

# The structured mesher on the verification scenes: the cells cover the polygon (no deal.II).
add_executable(test_fem_mesh tests/test_mesh.cc tests/test_refinement_cycles.cc)
target_link_libraries(test_fem_mesh PRIVATE slope_fem_core GTest::gtest GTest::gtest_main)
target_compile_definitions(test_fem_mesh PRIVATE SLOPE_SCENES="${SLOPE_FEM_SCENES}")
target_compile_options(test_fem_mesh PRIVATE ${SLOPE_WARNINGS})
gtest_discover_tests(test_fem_mesh PROPERTIES LABELS quick DISCOVERY_TIMEOUT 60)
set(SLOPE_FEM_WORK ${CMAKE_BINARY_DIR}/fem_test_output)

# Tests that run the slope-fem command line as a child process (tests/fem_cli.h).
function(slope_fem_cli_test name)
  add_executable(${name} tests/${name}.cpp)
  target_link_libraries(${name} PRIVATE nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
  target_compile_options(${name} PRIVATE ${SLOPE_WARNINGS})
  target_compile_definitions(${name} PRIVATE SLOPE_FEM_EXE="$<TARGET_FILE:slope-fem>"
                             SLOPE_FEM_SCENES="${SLOPE_FEM_SCENES}" SLOPE_FEM_WORK="${SLOPE_FEM_WORK}")
  add_dependencies(${name} slope-fem)
endfunction()

# Gravity column, bad input.
slope_fem_cli_test(test_fem_cli)
gtest_discover_tests(test_fem_cli NO_PRETTY_VALUES PROPERTIES LABELS quick TIMEOUT 300 DISCOVERY_TIMEOUT 60)

# Factors of safety against published values: Griffiths & Lane Example 1 (quick), its mesh
# refinement (full).
slope_fem_cli_test(test_fem_fos)
target_include_directories(test_fem_fos PRIVATE ${PROJECT_SOURCE_DIR}/reference_solutions)
add_test(NAME fem_griffiths_lane_fos COMMAND test_fem_fos --gtest_filter=FemFactorOfSafety.*)
set_tests_properties(fem_griffiths_lane_fos PROPERTIES LABELS quick TIMEOUT 300)
add_test(NAME fem_griffiths_lane_refinement COMMAND test_fem_fos --gtest_filter=FemFactorOfSafetyFull.*)
set_tests_properties(fem_griffiths_lane_refinement PROPERTIES LABELS full TIMEOUT 3600)

# Newton's method: quadratic convergence where the yield set stays (Example 1 at SRF 1.2; quick).
slope_fem_cli_test(test_fem_newton)
gtest_discover_tests(test_fem_newton NO_PRETTY_VALUES PROPERTIES LABELS quick TIMEOUT 300 DISCOVERY_TIMEOUT 60)

# Path following (fem.path = "arc_length"): an elastic path to lambda = 1, limit points on the
# Tresca cut, Griffiths & Lane at h 2 m by both paths (quick).
slope_fem_cli_test(test_fem_path)
gtest_discover_tests(test_fem_path NO_PRETTY_VALUES PROPERTIES LABELS quick TIMEOUT 300 DISCOVERY_TIMEOUT 60)

# Adaptive refinement: hanging nodes on the gravity column, one cycle of Griffiths & Lane (quick).
slope_fem_cli_test(test_fem_adaptive)
gtest_discover_tests(test_fem_adaptive NO_PRETTY_VALUES PROPERTIES LABELS quick TIMEOUT 300 DISCOVERY_TIMEOUT 60)

# Materials by region: the two-layer column's base stress, adaptive cells' materials, identical
# materials, an elastic layer, Griffiths & Lane Example 4 at cu2/cu1 = 1.5 (quick).
slope_fem_cli_test(test_fem_layered)
gtest_discover_tests(test_fem_layered NO_PRETTY_VALUES PROPERTIES LABELS quick TIMEOUT 300 DISCOVERY_TIMEOUT 60)

# The distributed mesh (mpirun -n 2) against the serial program: Example 1 (quick), the one-crack
# slope at h = 0.1 m (full). MPIEXEC_EXECUTABLE from FindMPI; without it the tests are not added.
find_package(MPI COMPONENTS C)
if(MPIEXEC_EXECUTABLE)
  slope_fem_cli_test(test_fem_mpi)
  target_compile_definitions(test_fem_mpi PRIVATE SLOPE_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  add_test(NAME fem_mpi_griffiths_lane COMMAND test_fem_mpi --gtest_filter=FemMpi.*)
  set_tests_properties(fem_mpi_griffiths_lane PROPERTIES LABELS quick TIMEOUT 600)
  add_test(NAME fem_mpi_one_crack COMMAND test_fem_mpi --gtest_filter=FemMpiFull.*)
  set_tests_properties(fem_mpi_one_crack PROPERTIES LABELS full TIMEOUT 3600)
  if(SLOPE_SANITIZE)
    set_tests_properties(fem_mpi_griffiths_lane fem_mpi_one_crack PROPERTIES
                         ENVIRONMENT "${SLOPE_SANITIZE_MPI_ENVIRONMENT}")
  endif()
endif()
