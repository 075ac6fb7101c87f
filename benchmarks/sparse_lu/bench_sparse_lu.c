/* Sparse direct solvers on the FEM's matrix pattern: which LU package factors fastest, and
 * whether a second thread helps (docs/fem_reference.md, Command line, `--threads`).
 *
 * The matrix: the pattern of slope-fem's Q9 element (9 nodes, 2 displacement dofs each) on a
 * structured nx x ny mesh; 44 x 20 is Griffiths & Lane Example 1 at h 0.5 (7298 dofs). Each
 * cell adds an 18 x 18 block B^T B + I + 0.05 B (B uniform in [-0.5, 0.5], fixed seed): positive
 * definite and slightly non-symmetric, as the consistent tangent of a non-associated material
 * is, so that every package runs its unsymmetric LU. The factorisation's cost follows the
 * pattern and the fill, not the values.
 *
 * Each repetition builds a new PETSc LU (symbolic and numeric factorisation, one solve), as
 * slope-fem does at every Newton iteration; the best and mean of -reps repetitions are printed.
 *
 *   bench_sparse_lu [-nx 44] [-ny 20] [-reps 20] -pc_factor_mat_solver_type umfpack|klu|mumps|superlu_dist|petsc
 *
 * Build and run: benchmarks/sparse_lu/run.sh (needs PETSc's development files, which deal.II's
 * Debian package brings). */
#include <petscksp.h>
#include <stdlib.h>
#include <time.h>

static double now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* The Q9 mesh's matrix: nodes on a (2 nx + 1) x (2 ny + 1) lattice, dofs 2 node + component.
   No dof is constrained. A row couples at most 5 x 5 nodes (a vertex shared by four cells):
   50 entries, the preallocation. */
static PetscErrorCode assemble(PetscInt nx, PetscInt ny, Mat *A) {
  const PetscInt NX = 2 * nx + 1, NY = 2 * ny + 1, n = 2 * NX * NY;
  PetscScalar Ke[18 * 18], B[18 * 18];
  PetscInt idx[18];
  PetscFunctionBeginUser;
  PetscCall(MatCreateSeqAIJ(PETSC_COMM_SELF, n, n, 50, NULL, A));
  srand(1);
  for (PetscInt cy = 0; cy < ny; cy++)
    for (PetscInt cx = 0; cx < nx; cx++) {
      int k = 0;
      for (int j = 0; j < 3; j++)
        for (int i = 0; i < 3; i++) {
          const PetscInt node = (2 * cy + j) * NX + 2 * cx + i;
          idx[k++] = 2 * node;
          idx[k++] = 2 * node + 1;
        }
      for (int a = 0; a < 18 * 18; a++) B[a] = (double)rand() / RAND_MAX - 0.5;
      for (int a = 0; a < 18; a++)
        for (int b = 0; b < 18; b++) {
          double s = 0.0;
          for (int c = 0; c < 18; c++) s += B[c * 18 + a] * B[c * 18 + b];
          Ke[a * 18 + b] = s + (a == b ? 1.0 : 0.0) + 0.05 * B[a * 18 + b];
        }
      PetscCall(MatSetValues(*A, 18, idx, 18, idx, Ke, ADD_VALUES));
    }
  PetscCall(MatAssemblyBegin(*A, MAT_FINAL_ASSEMBLY));
  PetscCall(MatAssemblyEnd(*A, MAT_FINAL_ASSEMBLY));
  PetscFunctionReturn(0);
}

int main(int argc, char **argv) {
  PetscInt nx = 44, ny = 20, reps = 20;
  Mat A;
  Vec x, b;
  MatSolverType package = NULL;
  double best = 1e30, total = 0.0;
  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-nx", &nx, NULL));
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-ny", &ny, NULL));
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-reps", &reps, NULL));
  PetscCall(assemble(nx, ny, &A));
  PetscCall(MatCreateVecs(A, &x, &b));
  PetscCall(VecSet(b, 1.0));
  for (PetscInt r = 0; r < reps; r++) {
    KSP ksp;
    PC pc;
    PetscCall(KSPCreate(PETSC_COMM_SELF, &ksp));
    PetscCall(KSPSetOperators(ksp, A, A));
    PetscCall(KSPSetType(ksp, KSPPREONLY));
    PetscCall(KSPGetPC(ksp, &pc));
    PetscCall(PCSetType(pc, PCLU));
    PetscCall(KSPSetFromOptions(ksp));
    const double t0 = now();
    PetscCall(KSPSetUp(ksp));
    PetscCall(KSPSolve(ksp, b, x));
    const double t = now() - t0;
    total += t;
    if (t < best) best = t;
    PetscCall(PCFactorGetMatSolverType(pc, &package));
    if (r + 1 == reps)
      PetscCall(PetscPrintf(PETSC_COMM_SELF, "dofs %d, %s: factorisation and solve best %.4f s, mean %.4f s (%d repetitions)\n",
                            (int)(2 * (2 * nx + 1) * (2 * ny + 1)), package, best, total / (double)reps, (int)reps));
    PetscCall(KSPDestroy(&ksp));
  }
  PetscCall(MatDestroy(&A));
  PetscCall(VecDestroy(&x));
  PetscCall(VecDestroy(&b));
  PetscCall(PetscFinalize());
  return 0;
}
