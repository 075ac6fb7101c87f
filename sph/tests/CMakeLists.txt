# Unit tests of the SPH library (sph/src), one GoogleTest binary: every sph/tests/*/test_*.cpp,
# each in the folder of the sources it tests (sph/tests/neighbours/ for sph/src/neighbours/, ...);
# random_state.h, shared by several, stays here (hence this folder on the include path).
# The field-writer test reads fields.h5 back with the HDF5 C API, hence the HDF5 lines.
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB_RECURSE SPH_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(sph_unit_tests ${SPH_TEST_SOURCES})
target_link_libraries(sph_unit_tests PRIVATE slope_sph slope_reference ${HDF5_C_LIBRARIES}
                      GTest::gtest GTest::gtest_main)
target_include_directories(sph_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                           ${HDF5_C_INCLUDE_DIRS})
target_compile_definitions(sph_unit_tests PRIVATE
                           SLOPE_SCENES="${PROJECT_SOURCE_DIR}/verification/scenes")
target_compile_options(sph_unit_tests PRIVATE ${SLOPE_WARNINGS})
# Labels quick and unit: the LABELS keyword twice, since gtest_discover_tests passes a list
# value "quick;unit" on as two words and the tests would get the label quick only (CMake
# issue 17812); ctest appends repeated LABELS.
gtest_discover_tests(sph_unit_tests PROPERTIES LABELS quick LABELS unit DISCOVERY_TIMEOUT 60)
