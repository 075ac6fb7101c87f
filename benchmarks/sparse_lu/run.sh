#!/bin/sh
# Builds bench_sparse_lu.c against Debian's PETSc and times each LU package, on the Griffiths &
# Lane h 0.5 pattern (44 x 20 cells) and one four times larger (88 x 40): UMFPACK and KLU on one
# thread, MUMPS and SuperLU_DIST with OMP_NUM_THREADS 1 and 2 (Debian builds SuperLU_DIST with
# OpenMP and MUMPS without, so MUMPS's second run checks that nothing under it threads). Run it on
# an idle machine.
#   benchmarks/sparse_lu/run.sh [DIR]    (default: build/benchmarks; the binary goes there)
set -e
here=$(cd "$(dirname "$0")" && pwd)
out=${1:-$here/../../build/benchmarks}
mkdir -p "$out"
mpicc -O2 -o "$out/bench_sparse_lu" "$here/bench_sparse_lu.c" $(pkg-config --cflags --libs petsc)
for size in "44 20" "88 40"; do
  set -- $size
  for package in umfpack klu mumps superlu_dist; do
    for threads in 1 2; do
      case $package in umfpack|klu) [ "$threads" = 2 ] && continue ;; esac
      printf 'threads %s: ' "$threads"
      OMP_NUM_THREADS=$threads "$out/bench_sparse_lu" -nx "$1" -ny "$2" -reps 20 -pc_factor_mat_solver_type $package
    done
  done
done
