# Unit tests of the scene module (scene/), one GoogleTest binary: every scene/tests/test_*.cpp.
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB SCENE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(scene_unit_tests ${SCENE_TEST_SOURCES})
target_link_libraries(scene_unit_tests PRIVATE slope_scene GTest::gtest GTest::gtest_main)
target_compile_definitions(scene_unit_tests PRIVATE
                           SLOPE_SCENES="${PROJECT_SOURCE_DIR}/verification/scenes")
target_compile_options(scene_unit_tests PRIVATE ${SLOPE_WARNINGS})
# Labels quick and unit: the LABELS keyword twice, since gtest_discover_tests passes a list
# value "quick;unit" on as two words and the tests would get the label quick only (CMake
# issue 17812); ctest appends repeated LABELS.
gtest_discover_tests(scene_unit_tests PROPERTIES LABELS quick LABELS unit DISCOVERY_TIMEOUT 60)
