# Verification suite: unit tests (GoogleTest) and verification cases, run by ctest.
# Labels: quick (CI), full (paper resolution and resolution studies), study (the GCI studies of
# the former SPH variants), bench, perf.
find_package(GTest REQUIRED)
include(GoogleTest)

set(SLOPE_SCENES ${CMAKE_CURRENT_SOURCE_DIR}/scenes)
set(SLOPE_RECORDS ${CMAKE_BINARY_DIR}/records)

# Unit tests (label unit) live next to the sources they test, one binary per module:
# sph/tests (sph_unit_tests), scene/tests (scene_unit_tests), strength_reduction/tests.

# Verification cases: each binary prints the figures it measured and writes JSON records.
function(slope_case name)
  add_executable(${name} cases/${name}.cpp cases/record.cpp)
  target_link_libraries(${name} PRIVATE slope_sph slope_reference GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cases)
  target_compile_definitions(${name} PRIVATE SLOPE_SCENES="${SLOPE_SCENES}"
                             SLOPE_RECORDS="${SLOPE_RECORDS}")
  target_compile_options(${name} PRIVATE ${SLOPE_WARNINGS})
endfunction()

slope_case(case_gravity_column)
add_test(NAME gravity_column COMMAND case_gravity_column --gtest_filter=-*Full*)
set_tests_properties(gravity_column PROPERTIES LABELS "quick;verification" TIMEOUT 900)
add_test(NAME gravity_column_full COMMAND case_gravity_column --gtest_filter=*Full*)
set_tests_properties(gravity_column_full PROPERTIES LABELS "full;verification" TIMEOUT 3600)

slope_case(case_slope_collapse)
add_test(NAME slope_collapse COMMAND case_slope_collapse --gtest_filter=-*Full*)
set_tests_properties(slope_collapse PROPERTIES LABELS "quick;verification" TIMEOUT 1200)
add_test(NAME slope_collapse_full COMMAND case_slope_collapse --gtest_filter=*Full*)
set_tests_properties(slope_collapse_full PROPERTIES LABELS "full;verification" TIMEOUT 7200)

slope_case(case_fos)
target_link_libraries(case_fos PRIVATE slope_lem)
if(TARGET slope-fem)
  target_compile_definitions(case_fos PRIVATE SLOPE_FEM_BIN="$<TARGET_FILE:slope-fem>")
  add_dependencies(case_fos slope-fem)
endif()
add_test(NAME factor_of_safety COMMAND case_fos --gtest_filter=-*Full*)
set_tests_properties(factor_of_safety PROPERTIES LABELS "quick;verification" TIMEOUT 1500)
add_test(NAME factor_of_safety_full COMMAND case_fos --gtest_filter=*Full*)
set_tests_properties(factor_of_safety_full PROPERTIES LABELS "full;verification" TIMEOUT 7200)

# Command-line behaviour: bad input exits 2 with a one-line message and writes nothing.
add_test(NAME cli_bad_input
         COMMAND ${CMAKE_COMMAND} -DSLOPE_SPH=$<TARGET_FILE:slope-sph> -DSCENES=${SLOPE_SCENES}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_bad_input
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cases/cli_bad_input.cmake)
set_tests_properties(cli_bad_input PROPERTIES LABELS "quick;cli")

# Checkpoint and resume: `slope-sph run` killed with SIGKILL, resumed, stopped with SIGTERM
# (exit 143), resumed again, ends bit for bit like an uninterrupted run (final state and every
# snapshot of fields.h5); the killed run's fields.h5 opens with h5py. About 20 s.
add_test(NAME checkpoint_resume
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cases/checkpoint_resume.py $<TARGET_FILE:slope-sph>
                 ${SLOPE_SCENES}/gravity_column.toml ${CMAKE_CURRENT_BINARY_DIR}/checkpoint_resume
                 --set "sph.dx = 0.08" --set "sph.end_time = 2.0" --set "sph.output_interval = 0.1"
                 --set "sph.checkpoint_interval = 0.2")
set_tests_properties(checkpoint_resume PROPERTIES LABELS "quick;cli" TIMEOUT 300)
# The same on a plastic scene: the failure tracker's events (before and after the checkpoint)
# come out the same.
add_test(NAME checkpoint_resume_plastic
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cases/checkpoint_resume.py $<TARGET_FILE:slope-sph>
                 ${SLOPE_SCENES}/slope_one_crack.toml ${CMAKE_CURRENT_BINARY_DIR}/checkpoint_resume_plastic
                 --set "sph.dx = 0.16" --set "sph.end_time = 5.0" --set "strength_reduction.srf = 4.0"
                 --set "sph.checkpoint_interval = 0.2")
set_tests_properties(checkpoint_resume_plastic PROPERTIES LABELS "quick;cli" TIMEOUT 300)

# A run killed at any instant leaves its output whole: the shim kill_at_write.so (LD_PRELOAD)
# sends slope-sph SIGKILL before its Nth call that changes the output directory, at 100 of the
# run's ~450 crash points; fields.h5 (every snapshot it lists), fields.xdmf (every dataset it
# names) and checkpoint.h5 must open whole after each. The checkpoint is written at the end
# only (its wall-time interval is longer than the run), so that every run has the same crash
# points. About 20 s.
add_library(kill_at_write MODULE cases/kill_at_write.c)
target_link_libraries(kill_at_write PRIVATE ${CMAKE_DL_LIBS})
set_target_properties(kill_at_write PROPERTIES PREFIX "" LINKER_LANGUAGE C)
add_test(NAME kill_during_output
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cases/kill_during_output.py $<TARGET_FILE:slope-sph>
                 $<TARGET_FILE:kill_at_write> ${SLOPE_SCENES}/gravity_column.toml
                 ${CMAKE_CURRENT_BINARY_DIR}/kill_during_output 100
                 --set "sph.dx = 0.2" --set "sph.geostatic_time = 0.3" --set "sph.end_time = 0.3"
                 --set "sph.output_interval = 0.1" --set "sph.checkpoint_interval = 1000")
set_tests_properties(kill_during_output PROPERTIES LABELS "quick;cli" TIMEOUT 300)
# A disk that fills up during a run (cases/full_disk.py): the same shim makes every write under
# the output folder fail with ENOSPC from its Nth write on; slope-sph run, slope-sph fos and
# slope-fem run must exit 5 with one line naming the file and "No space left on device", never
# crash, leave every output file readable, and resume once there is space. About 40 s.
if(TARGET slope-fem)
  set(FULL_DISK_FEM $<TARGET_FILE:slope-fem>)
else()
  set(FULL_DISK_FEM -)
endif()
add_test(NAME full_disk
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cases/full_disk.py $<TARGET_FILE:slope-sph>
                 ${FULL_DISK_FEM} $<TARGET_FILE:kill_at_write> ${SLOPE_SCENES} ${CMAKE_CURRENT_BINARY_DIR}/full_disk)
set_tests_properties(full_disk PROPERTIES LABELS "quick;cli" TIMEOUT 600)
# The same for a factor-of-safety search (one SRF run at a time, Griffiths & Lane at dx = 1 m,
# 31 crash points): killed at 16 of them, `fos --resume` replays every run the kill left
# finished and writes the uninterrupted search's fos.json; with --warm-start too. About 20 s each.
# Without the SRF runs' artificial stress: what they test is the resume (fos_resume covers the
# default runs), and with the term the runs near the FOS slide to the cap of 160 periods, which
# makes each search at dx 1.0 some 1.7 times as long (9.4 s against 5.5 s, one machine).
add_test(NAME kill_during_fos
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cases/kill_during_fos.py $<TARGET_FILE:slope-sph>
                 $<TARGET_FILE:kill_at_write> ${SLOPE_SCENES}/griffiths_lane_ex1.toml
                 ${CMAKE_CURRENT_BINARY_DIR}/kill_during_fos 16 --set "sph.dx = 1.0" --artificial-stress 0)
set_tests_properties(kill_during_fos PROPERTIES LABELS "quick;cli" TIMEOUT 300)
add_test(NAME kill_during_fos_warm_start
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cases/kill_during_fos.py $<TARGET_FILE:slope-sph>
                 $<TARGET_FILE:kill_at_write> ${SLOPE_SCENES}/griffiths_lane_ex1.toml
                 ${CMAKE_CURRENT_BINARY_DIR}/kill_during_fos_warm_start 16 --set "sph.dx = 1.0" --warm-start
                 --artificial-stress 0)
set_tests_properties(kill_during_fos_warm_start PROPERTIES LABELS "quick;cli" TIMEOUT 300)

# `slope-sph fos --resume` replays the SRF runs of fos_runs.json and writes the same fos.json
# (Griffiths & Lane at dx = 1 m, about 10 s).
add_test(NAME fos_resume
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cases/fos_resume.py $<TARGET_FILE:slope-sph>
                 ${SLOPE_SCENES}/griffiths_lane_ex1.toml ${CMAKE_CURRENT_BINARY_DIR}/fos_resume --set "sph.dx = 1.0")
set_tests_properties(fos_resume PROPERTIES LABELS "quick;cli" TIMEOUT 300)
# The same with --warm-start: the resumed search has no kept states (fos_state_*.bin) and runs the
# needed start again, bit for bit (about 10 s).
add_test(NAME fos_resume_warm_start
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cases/fos_resume.py $<TARGET_FILE:slope-sph>
                 ${SLOPE_SCENES}/griffiths_lane_ex1.toml ${CMAKE_CURRENT_BINARY_DIR}/fos_resume_warm_start
                 --set "sph.dx = 1.0" --warm-start)
set_tests_properties(fos_resume_warm_start PROPERTIES LABELS "quick;cli" TIMEOUT 300)
# A warm-started search (the Tresca vertical cut at dx = 1 m, tolerance 0.01) gives the same
# fos.json with the default --parallel and with --parallel 1: its runs go one at a time
# (docs/fos.md, Where the runs start). About 30 s.
add_test(NAME fos_warm_cores
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cases/fos_warm_cores.py $<TARGET_FILE:slope-sph>
                 ${SLOPE_SCENES}/tresca_vertical_cut.toml ${CMAKE_CURRENT_BINARY_DIR}/fos_warm_cores
                 --set "sph.dx = 1.0")
set_tests_properties(fos_warm_cores PROPERTIES LABELS "quick;cli" TIMEOUT 300)
# `slope-sph fos --fields` writes each SRF run's final state (checked against the run's record)
# and reports/plot_srf_run.py draws its mechanism (Griffiths & Lane at dx = 1 m, about 10 s).
add_test(NAME fos_fields
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cases/fos_fields.py $<TARGET_FILE:slope-sph>
                 ${SLOPE_SCENES}/griffiths_lane_ex1.toml ${CMAKE_CURRENT_BINARY_DIR}/fos_fields --set "sph.dx = 1.0"
                 --criterion onset)
set_tests_properties(fos_fields PROPERTIES LABELS "quick;cli" TIMEOUT 300)

# Every SRF run reports as it goes: progress lines and one verdict line each, matching fos.json
# (Griffiths & Lane at dx = 1 m, a few seconds).
add_test(NAME fos_progress
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cases/fos_progress.py $<TARGET_FILE:slope-sph>
                 ${SLOPE_SCENES}/griffiths_lane_ex1.toml ${CMAKE_CURRENT_BINARY_DIR}/fos_progress --set "sph.dx = 1.0")
set_tests_properties(fos_progress PROPERTIES LABELS "quick;cli" TIMEOUT 300)

# The factor-of-safety search over 2 MPI ranks gives the single-process fos.json (Griffiths &
# Lane at dx = 1 m, about 15 s).
if(SLOPE_HAVE_MPI AND MPIEXEC_EXECUTABLE)
  add_test(NAME fos_mpi_two_ranks
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cases/mpi_fos_equal.py ${MPIEXEC_EXECUTABLE}
                   $<TARGET_FILE:slope-sph> ${SLOPE_SCENES}/griffiths_lane_ex1.toml
                   ${CMAKE_CURRENT_BINARY_DIR}/fos_mpi_two_ranks --set "sph.dx = 1.0")
  set_tests_properties(fos_mpi_two_ranks PROPERTIES LABELS "quick;mpi" TIMEOUT 300)
  # With --warm-start the start state goes from the rank that ran it to the other (about 15 s).
  add_test(NAME fos_mpi_two_ranks_warm_start
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cases/mpi_fos_equal.py ${MPIEXEC_EXECUTABLE}
                   $<TARGET_FILE:slope-sph> ${SLOPE_SCENES}/griffiths_lane_ex1.toml
                   ${CMAKE_CURRENT_BINARY_DIR}/fos_mpi_two_ranks_warm_start --set "sph.dx = 1.0" --warm-start)
  set_tests_properties(fos_mpi_two_ranks_warm_start PROPERTIES LABELS "quick;mpi" TIMEOUT 300)
  if(SLOPE_SANITIZE)
    set_tests_properties(fos_mpi_two_ranks fos_mpi_two_ranks_warm_start PROPERTIES
                         ENVIRONMENT "${SLOPE_SANITIZE_MPI_ENVIRONMENT}")
  endif()
endif()

# Endurance: Griffiths & Lane's slope at its own resolution (dx = 0.5 m), settled by the
# geostatic stage, stepped on 1e6 times undamped; memory (RSS) growth below 4 MiB, stress drift
# below 1 %, no particle moving more than 0.05 dx (verification/endurance/endurance.py). About
# 10-15 minutes on 2 cores. The scene's defaults (alpha 0.1 and the wall's dashpot,
# sph.wall_viscosity_alpha = 1.0): without the wall viscosity a slow oscillation grew on a slope
# at rest over some 1e5 steps, which this test found (docs/sph_method.md, Stability at rest). Only the
# first and the last snapshot are written: HDF5's caches grow over the first ~70 snapshots of a
# run and then stay (docs/verification.md), which is not what this test looks for.
add_test(NAME endurance_settled_slope
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/endurance/endurance.py $<TARGET_FILE:slope-sph>
                 ${SLOPE_SCENES}/griffiths_lane_ex1.toml ${CMAKE_CURRENT_BINARY_DIR}/endurance --steps 1000000
                 --snapshots 0)
set_tests_properties(endurance_settled_slope PROPERTIES LABELS "full;endurance" TIMEOUT 3600)

# Stress test of numerical stability (verification/stability/stability_suite.py): granular
# column collapses and a cohesive slope flowing at 1.5 times its FOS, each asserting that no
# particle crosses a wall, nothing diverges, the energy E_kin + E_pot + E_el never rises above
# its start (1 % of m g H), the deposit comes to rest and is the same on 1 and 2 threads.
# quick: coarse dx (about 2 minutes on 2 cores); full: the columns at dx = 0.002 (a = 0.5, 1,
# 2, 4; both kernels, both corrections, treated and untreated walls) and the slope at dx 0.5.
add_test(NAME stability_quick
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/stability/stability_suite.py
                 $<TARGET_FILE:slope-sph> ${CMAKE_CURRENT_BINARY_DIR}/stability_quick --level quick)
set_tests_properties(stability_quick PROPERTIES LABELS "quick;stability" TIMEOUT 1200)
add_test(NAME stability_full
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/stability/stability_suite.py
                 $<TARGET_FILE:slope-sph> ${CMAKE_CURRENT_BINARY_DIR}/stability_full --level full)
set_tests_properties(stability_full PROPERTIES LABELS "full;stability" TIMEOUT 7200)

# Validation of the collapse against laboratory columns of aluminium rods
# (verification/validation/granular_validation.py, docs/validation.md): the deposit of columns of
# aspect ratio 0.5-4 against the source's power-law fits (compared), completion, rest and the
# surviving top of the a = 0.5 column (judged). quick: the a = 1 column at dx 0.005 (seconds);
# full: the family at dx 0.002 and the resolution study of a = 1 down to dx 0.001 (about 10
# minutes on 2 cores).
add_test(NAME validation_quick
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/validation/granular_validation.py
                 $<TARGET_FILE:slope-sph> ${CMAKE_CURRENT_BINARY_DIR}/validation_quick --level quick --jobs 1)
set_tests_properties(validation_quick PROPERTIES LABELS "quick;validation" TIMEOUT 600)
add_test(NAME validation_full
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/validation/granular_validation.py
                 $<TARGET_FILE:slope-sph> ${CMAKE_CURRENT_BINARY_DIR}/validation_full --level full)
set_tests_properties(validation_full PROPERTIES LABELS "full;validation" TIMEOUT 7200)

# Solution verification against known factors of safety (verification/exact_fos/exact_fos.py,
# docs/verification.md, Exact factors of safety): the Tresca vertical cut, whose FOS the
# limit-analysis bounds confine to [1.51008, 1.51104], and two cases with a kinematic bound only
# (an associated phi = 30 vertical cut, an undrained 60 deg slope). quick: SPH at dx 1 and the FEM's
# Q9/P1 at h 1 on the Tresca cut, the phi = 30 cut's Q8 reduced at h 2, the 60 deg slope's adaptive
# FEM one cycle from h 2, each against a stated regression bound on its error; full: the
# three-spacing SPH ladders and the FEM's adaptive searches as the scenes ship them (three cycles
# from h 1; tolerance 0.0025), each passing when its GCI band contains the exact interval (reaches
# down to the bound) and its finest FOS lies within 2 % (SPH) or 1 % (FEM) of it (at most that
# above the bound); the uniform FEM ladders reported. About 90 minutes in all (2026-12-25, run as
# two processes side by side: the SPH ladders 917 s, the FEM's adaptive searches 475 s and its
# uniform ladders 4122 s, each FEM search on one core).
if(SLOPE_BUILD_FEM)
  add_test(NAME exact_fos_quick
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/exact_fos/exact_fos.py --build ${CMAKE_BINARY_DIR}
                   --out ${CMAKE_CURRENT_BINARY_DIR}/exact_fos_quick --level quick --records ${SLOPE_RECORDS})
  set_tests_properties(exact_fos_quick PROPERTIES LABELS "quick;verification" TIMEOUT 900)
  add_test(NAME exact_fos_full
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/exact_fos/exact_fos.py --build ${CMAKE_BINARY_DIR}
                   --out ${CMAKE_CURRENT_BINARY_DIR}/exact_fos_full --level full --records ${SLOPE_RECORDS})
  set_tests_properties(exact_fos_full PROPERTIES LABELS "full;verification" TIMEOUT 14400)
endif()
# The spacings the harness takes for each case and level (the full SPH ladder around each
# scene's dx), checked without running a search.
add_test(NAME exact_fos_ladders COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/exact_fos/test_ladders.py)
set_tests_properties(exact_fos_ladders PROPERTIES LABELS "quick;verification")

# The published benchmark suite (verification/benchmarks/benchmarks.py, docs/benchmarks.md):
# Pruska's 17 slopes (the FOS of RS2, Z-Soil, PLAXIS, GEO FEM and Slide2) and code_aster's
# ssnp006 (Plaxis, Bishop), each run by slope-lem, slope-sph fos and slope-fem fos and compared
# with the published codes' range. A comparison, not a verification: a case's failed verdict is
# reported (table, record), not a test failure; the test fails when a run crashes, a result or
# record is missing, or a solver's passes fall below the measured floor of cases.toml. quick:
# three Pruska cases and ssnp006 (its spacings halved), LEM, SPH dx 1 and FEM h 1 (233 s
# measured on 2 cores with other solvers beside it, docs/benchmarks.md); full: every case with
# three spacings per solver and the GCI.
if(SLOPE_BUILD_FEM)
  add_test(NAME benchmarks_quick
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/benchmarks.py --build ${CMAKE_BINARY_DIR}
                   --out ${CMAKE_CURRENT_BINARY_DIR}/benchmarks_quick --level quick --records ${SLOPE_RECORDS})
  set_tests_properties(benchmarks_quick PROPERTIES LABELS "quick;verification" TIMEOUT 900)
  add_test(NAME benchmarks_full
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/benchmarks.py --build ${CMAKE_BINARY_DIR}
                   --out ${CMAKE_CURRENT_BINARY_DIR}/benchmarks_full --level full --records ${SLOPE_RECORDS})
  set_tests_properties(benchmarks_full PROPERTIES LABELS "full;verification" TIMEOUT 86400)
endif()
# The committed benchmark scenes are the generator's (make_scenes.py --check).
add_test(NAME benchmarks_scenes
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/make_scenes.py --check)
set_tests_properties(benchmarks_scenes PROPERTIES LABELS "quick;verification" TIMEOUT 60)

# Physics fuzz (verification/fuzz/physics_fuzz.py): random scenes within the accepted input
# ranges (geometry, walls, strength, stiffness, dx, kernel, correction, cfl, a release
# velocity), a bounded number of steps each, for a fixed wall-time budget; every run must
# complete or stop with the divergence message (exit 4), never crash, and a completed run must
# leave no particle beyond a wall. quick: 20 s; full: 600 s (fixed seed; the counts printed).
add_test(NAME physics_fuzz_quick
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/physics_fuzz.py
                 $<TARGET_FILE:slope-sph> ${CMAKE_CURRENT_BINARY_DIR}/physics_fuzz_quick --budget 20)
set_tests_properties(physics_fuzz_quick PROPERTIES LABELS "quick;stability;fuzz" TIMEOUT 300)
add_test(NAME physics_fuzz_full
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/physics_fuzz.py
                 $<TARGET_FILE:slope-sph> ${CMAKE_CURRENT_BINARY_DIR}/physics_fuzz_full --budget 600)
set_tests_properties(physics_fuzz_full PROPERTIES LABELS "full;stability;fuzz" TIMEOUT 1200)

# The scene reader under libFuzzer with ASan + UBSan (clang, built by the script): 30 s in the
# quick suite (about 50 s with the build); skipped (77) without clang's libFuzzer runtime.
add_test(NAME fuzz_scene_reader
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run_fuzz.sh ${CMAKE_BINARY_DIR}/fuzz --runs 150000)
set_tests_properties(fuzz_scene_reader PROPERTIES LABELS "quick;fuzz" TIMEOUT 600 SKIP_RETURN_CODE 77)

# Solution verification of the factor of safety (Roache's GCI): the arithmetic on manufactured
# sequences (quick), the band check of a finer resolution on a cheap search (quick), the studies
# of the defaults' SPH and the FEM on both slopes (full: 5587 s measured beside other tests,
# most of it the SPH searches at G&L dx 0.125, one-crack dx 0.025 and the band check at
# dx 0.0125, docs/fos.md) and the same SPH studies of the
# two former variants, reported beside them and not judged (label study: some two hours more on
# 2 cores, kept out of the full label so that it stays within an afternoon).
add_test(NAME gci_arithmetic COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/convergence/test_gci.py)
set_tests_properties(gci_arithmetic PROPERTIES LABELS "quick;verification")
add_test(NAME gci_band_check
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/convergence/test_band_check.py ${CMAKE_BINARY_DIR}
                 ${CMAKE_CURRENT_SOURCE_DIR}/scenes/griffiths_lane_ex1.toml ${CMAKE_BINARY_DIR}/gci_band_check)
set_tests_properties(gci_band_check PROPERTIES LABELS "quick;verification" TIMEOUT 300)
add_test(NAME gci_studies
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/convergence/run_studies.sh ${CMAKE_BINARY_DIR}
                 ${CMAKE_BINARY_DIR}/convergence)
# Both write OUT/work/*_fem: never at the same time (ctest -j).
set_tests_properties(gci_studies PROPERTIES LABELS "full;verification" TIMEOUT 14400
                     RESOURCE_LOCK gci_convergence_folder)
add_test(NAME gci_studies_variants
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/convergence/run_studies.sh ${CMAKE_BINARY_DIR}
                 ${CMAKE_BINARY_DIR}/convergence variants)
set_tests_properties(gci_studies_variants PROPERTIES LABELS "study;verification" TIMEOUT 28800
                     RESOURCE_LOCK gci_convergence_folder)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/lem/CMakeLists.txt)
  add_subdirectory(lem)
endif()

# (After the lem folder, which defines slope-lem.)
# The bad-input contract of slope-sph, slope-fem and slope-lem (docs/input_validation.md): about
# a hundred generated cases, each a ctest named bad_input.All/BadInput.*; exit 2, one stderr
# line FILE: KEY: message, output path untouched, under 5 s.
add_executable(test_bad_input cases/test_bad_input.cpp)
target_link_libraries(test_bad_input PRIVATE GTest::gtest GTest::gtest_main)
target_compile_options(test_bad_input PRIVATE ${SLOPE_WARNINGS})
target_compile_definitions(test_bad_input PRIVATE SLOPE_SCENES="${SLOPE_SCENES}"
                           SLOPE_BAD_INPUT_WORK="${CMAKE_CURRENT_BINARY_DIR}/bad_input"
                           SLOPE_SPH_EXE="$<TARGET_FILE:slope-sph>")
add_dependencies(test_bad_input slope-sph)
if(TARGET slope-fem)
  target_compile_definitions(test_bad_input PRIVATE SLOPE_FEM_EXE="$<TARGET_FILE:slope-fem>")
  add_dependencies(test_bad_input slope-fem)
endif()
target_compile_definitions(test_bad_input PRIVATE SLOPE_LEM_EXE="$<TARGET_FILE:slope-lem>")
add_dependencies(test_bad_input slope-lem)
# LABELS twice: gtest_discover_tests passes "quick;cli" on as two words (CMake issue 17812).
gtest_discover_tests(test_bad_input TEST_PREFIX "bad_input." NO_PRETTY_VALUES PROPERTIES LABELS quick LABELS cli TIMEOUT 60
                     DISCOVERY_TIMEOUT 60)
