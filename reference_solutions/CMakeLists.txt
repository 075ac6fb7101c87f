# Exact and closed-form reference solutions (gravity column, K0, infinite slope), used by both
# solvers' verification, the tests, the benchmarks and (through slope-exact) the report.
add_library(slope_reference STATIC reference_solutions.cpp)
target_include_directories(slope_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(slope_reference PUBLIC slope_scene)
target_compile_options(slope_reference PRIVATE ${SLOPE_WARNINGS})
set_target_properties(slope_reference PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_executable(slope-exact app/slope_exact.cpp)
target_link_libraries(slope-exact PRIVATE slope_reference CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_options(slope-exact PRIVATE ${SLOPE_WARNINGS})
