// Plain interface of the deal.II elastoplastic solver of the FEM reference.
//
// This header owns what the command line and the strength-reduction driver need to know about
// one FEM solve of a scene at a given strength reduction factor (SRF): its inputs and results.
// The deal.II program itself (class StrengthReductionSolver) lives in
// strength_reduction_solver.h and the files of its stages (setup.cc, assembly.cc,
// nonlinear_solve.cc, postprocessing.cc), so that nothing else includes deal.II.
#pragma once

#include "scene.h"

#include <array>
#include <atomic>
#include <memory>
#include <string>
#include <vector>

namespace slope::fem {

// One step of adaptive refinement (fem.refinement = "adaptive"): the centres of the active cells
// flagged for refinement and for coarsening, as deal.II's GridRefinement flagged them (before
// the smoothing of Triangulation::execute_coarsening_and_refinement, which is deterministic).
struct RefinementStep {
  std::vector<Vec2> refine, coarsen;
};

// The mesh of a solve as a recipe: the structured mesh of mesh.h with these steps applied in
// order, each to the active cells its centres name. Every solve rebuilds its mesh from it, so
// the SRF runs of a cycle share one mesh and each restarts from the unstressed state.
using RefinementRecipe = std::vector<RefinementStep>;

struct SolveOptions {
  std::string vtu_path;      // where to write the solution; empty: no output
  bool failure_surface = false;  // extract the plastic-strain band centreline
  bool verbose = true;           // progress per load step
  bool timing = false;           // print deal.II's TimerOutput summary (setup, assembly,
                                 // residual, solve, output) at the end of the solve
  RefinementRecipe refinement;   // empty: the structured mesh (fem.refinement = "uniform")
  bool mark_refinement = false;  // estimate the error of the final iterate and return the
                                 // next RefinementStep (SolveResult::next_refinement)
  bool quiet = false;            // print nothing (the mesh and load-step lines): several
                                 // solves at once, whose caller prints a line per solve
  // Checked at every Newton iteration: once set, the solve stops and returns with
  // SolveResult::cancelled (the look-ahead search's runs it no longer needs, srf_lookahead.h).
  const std::atomic<bool>* cancel = nullptr;
};

// Relative L2 errors of the gravity-column stresses at the Gauss points, against the exact
// solution of reference_solutions/reference_solutions.h (slope::exact::GravityColumn), or, in a
// layered scene, the exact layered column (postprocessing.cc: sigma_yy = -|g| int_y^top rho,
// sigma_xx = K0 of the point's material times sigma_yy); and the vertical stress at the base.
struct ColumnErrors {
  bool evaluated = false;
  double sigma_yy_rel_l2 = 0.0;
  double sigma_xx_rel_l2 = 0.0;
  double k0 = 0.0;  // of the reference material (Scene::material)
  // sigma_yy at the base: the JxW-weighted mean over the Gauss points of the cells on the base
  // of sigma_yy,q - rho_q |g| (y_q - y_base) (exact where sigma_yy is linear in y in those
  // cells with the slope of their own unit weight), and the exact -sum rho_i |g| t_i.
  double base_sigma_yy = 0.0;
  double base_sigma_yy_exact = 0.0;
};

struct SolveResult {
  double srf = 1.0;
  bool converged = false;
  int iterations = 0;            // Newton iterations over all load steps
  int initial_stiffness_steps = 0;  // of those, iterations that fell back to the initial
                                    // (elastic) stiffness because the line search along the
                                    // consistent-tangent direction found no decrease of |R|
  int load_steps_done = 0;       // converged load steps (increments)
  int load_step_cuts = 0;        // increments restarted at half size (fem.load_step_cuts)
  // Newton's method per load step: after each iteration, the relative residual
  // |R| / (lambda |F_ext|) and the Gauss points the return mapping put on the yield surface
  // (plastic or apex). Where that set no longer changes, a consistent tangent converges
  // quadratically (summary.json's newton_history; FemNewton test).
  std::vector<std::vector<std::array<double, 2>>> newton_history;
  double lambda_converged = 0.0; // fraction of gravity of the last converged increment
  // fem.path = "arc_length" only (path empty otherwise): the signal that decided ("converged",
  // "limit_point", "iteration_ceiling", "non_finite_residual", "path_step_ceiling"), the largest
  // load factor on the converged path, the converged path steps and the restarts at half dl.
  std::string path;
  std::string path_signal;
  std::string path_limit;       // limit_point: "turned" (d lambda < 0) or "flat" (stiffness below 1e-3)
  double lambda_max = 0.0;
  int path_steps = 0;
  int path_cuts = 0;
  int path_divergences = 0;     // of those cuts, correctors stopped at |R| > 10 |F_ext|
  double path_stiffness = 1.0;  // current stiffness parameter of the last path step
  double final_residual = 0.0;   // relative residual of the last iteration
  std::array<double, 2> feature_displacement{0.0, 0.0};
  double feature_displacement_norm = 0.0;
  double max_plastic_strain = 0.0;
  int plastic_points = 0;        // Gauss points with accumulated plastic strain > 0
  double wall_time = 0.0;        // s
  bool cancelled = false;        // stopped by SolveOptions::cancel: no result
  std::vector<Vec2> failure_surface;  // plastic band centreline (if asked for)
  ColumnErrors column;
  // Mesh figures.
  unsigned int n_cells = 0;
  unsigned int n_dofs = 0;
  unsigned int n_constrained_dofs = 0;  // centre nodes of Q8 cells, walls, hanging nodes
  unsigned int n_hanging_node_dofs = 0; // of those, constrained by hanging nodes
  double element_size = 0.0;
  // How it ran: MPI ranks (1: the serial program), the linear solver, the solution file written
  // (options.vtu_path; on N > 1 ranks the .pvtu record beside it, with one .vtu per rank).
  unsigned int mpi_ranks = 1;
  unsigned int threads = 1;      // of the assembly (deal.II's MultithreadInfo), per rank
  std::string linear_solver;
  std::string vtu_file;
  // options.mark_refinement: the Kelly estimate of the final displacement, sqrt(sum_K eta_K^2),
  // and the cells it flags (fem.refine_fraction, fem.coarsen_fraction, fem.max_cells).
  double estimated_error = 0.0;
  RefinementStep next_refinement;
};

// Solves the scene under its own weight with strength c/srf, tan(phi)/srf, applying gravity in
// scene.fem.load_steps increments with Newton's method from the unstressed state.
//
// With one MPI rank (a plain `slope-fem` run) it is the serial program (deal.II Triangulation,
// UMFPACK); under `mpirun -n N`, N > 1, every rank must call it with the same arguments: the
// mesh is distributed (parallel::distributed::Triangulation, PETSc, MUMPS) and every rank gets
// the same SolveResult.
SolveResult solve_at_srf(const Scene& scene, double srf, const SolveOptions& options);

// The threads of the assembly per rank (deal.II's MultithreadInfo::set_thread_limit): 0 leaves
// deal.II's default (the cores of the machine, or DEAL_II_NUM_THREADS); under mpirun every rank
// runs on one thread whatever is asked. The results do not depend on it (assembly.cc).
void set_assembly_threads(unsigned int n);

// MPI (with PETSc and p4est) for the lifetime of the program: deal.II's
// Utilities::MPI::MPI_InitFinalize, kept behind this plain interface so that main.cc does not
// include deal.II. A plain run is a one-rank MPI job (Open MPI singleton initialisation).
class MpiSession {
public:
  MpiSession(int& argc, char**& argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  static unsigned int rank();  // in MPI_COMM_WORLD
  static unsigned int size();

private:
  struct Impl;
  std::unique_ptr<Impl> impl;
};

}  // namespace slope::fem
