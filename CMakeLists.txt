cmake_minimum_required(VERSION 3.18)
project(slope_sph LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SLOPE_BUILD_FEM "Build the deal.II FEM reference (fem_reference/)" ON)
option(SLOPE_BUILD_BENCHMARKS "Build the Google Benchmark micro-benchmarks" ON)

set(SLOPE_WARNINGS -Wall -Wextra -Wpedantic -Wshadow)

find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(HDF5 REQUIRED COMPONENTS C)

enable_testing()

add_subdirectory(scene)
add_subdirectory(sph)
if(SLOPE_BUILD_FEM)
  add_subdirectory(fem_reference)
endif()
add_subdirectory(verification)
if(SLOPE_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
