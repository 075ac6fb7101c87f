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
option(SLOPE_WITH_MPI "Use MPI where found (slope-sph fos over MPI ranks); without it the programs are serial" ON)
option(SLOPE_SANITIZE "Instrument every target with AddressSanitizer and UndefinedBehaviorSanitizer (./test.sh sanitize)" OFF)

# Sanitizers: every error is fatal (-fno-sanitize-recover), so a finding fails its test.
# Programs run under mpiexec keep AddressSanitizer and UndefinedBehaviorSanitizer but not
# LeakSanitizer: OpenMPI's components are unloaded before exit and leave start-up allocations
# whose stacks end in "<unknown module>" frames that no suppression can name
# (docs/verification.md, Sanitizers). Tests that launch MPI take SLOPE_SANITIZE_MPI_ENVIRONMENT.
set(SLOPE_SANITIZE_MPI_ENVIRONMENT "")
if(SLOPE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
  set(SLOPE_SANITIZE_MPI_ENVIRONMENT
      "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1")
endif()

set(SLOPE_WARNINGS -Wall -Wextra -Wpedantic -Wshadow)

find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(HDF5 REQUIRED COMPONENTS C)
set(SLOPE_HAVE_MPI OFF)
if(SLOPE_WITH_MPI)
  find_package(MPI COMPONENTS CXX)
  if(MPI_CXX_FOUND)
    set(SLOPE_HAVE_MPI ON)
  endif()
endif()

enable_testing()

add_subdirectory(scene)
add_subdirectory(reference_solutions)
add_subdirectory(strength_reduction)
add_subdirectory(sph)
if(SLOPE_BUILD_FEM)
  add_subdirectory(fem_reference)
endif()
add_subdirectory(verification)
if(SLOPE_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
add_subdirectory(reports)
