# The SPH solver: a library (physics, neighbour search, boundaries, output) and its CLI.
file(GLOB SPH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(slope_sph STATIC ${SPH_SOURCES})
target_include_directories(slope_sph PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(slope_sph PUBLIC slope_scene slope_srm slope_reference nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX
                      PRIVATE ${HDF5_C_LIBRARIES})
target_include_directories(slope_sph PRIVATE ${HDF5_C_INCLUDE_DIRS})
target_compile_options(slope_sph PRIVATE ${SLOPE_WARNINGS})
# The pair loops (templates, compiled where they are included) vectorise only when sqrt need
# not set errno and the kernel's branches may be evaluated both: neither flag changes a result
# (no reassociation, no contraction).
target_compile_options(slope_sph PUBLIC -fno-math-errno -fno-trapping-math)

# MPI (optional, top-level SLOPE_WITH_MPI): slope-sph fos spreads its SRF runs over the ranks.
if(SLOPE_HAVE_MPI)
  target_compile_definitions(slope_sph PRIVATE SLOPE_HAVE_MPI)
  target_link_libraries(slope_sph PRIVATE MPI::MPI_CXX)
  message(STATUS "slope-sph: MPI ${MPI_CXX_VERSION} (factor-of-safety searches over MPI ranks)")
else()
  message(STATUS "slope-sph: without MPI (serial programs only)")
endif()

add_executable(slope-sph app/main.cpp)
target_link_libraries(slope-sph PRIVATE slope_sph CLI11::CLI11)
target_compile_options(slope-sph PRIVATE ${SLOPE_WARNINGS})

# Unit tests (GoogleTest), one binary: sph/tests/.
if(BUILD_TESTING OR NOT DEFINED BUILD_TESTING)
  add_subdirectory(tests)
endif()
