// The deal.II program of the FEM reference: a plane-strain elastoplastic solve of a scene under
// its own weight at one strength reduction factor (SRF).
//
// This header owns the declaration of that program, class StrengthReductionSolver<Algebra>, and
// what its stages share: the quadrature-point history, the two algebras and the MPI reductions.
// It is included only by the five files that define the stages (below), the only ones that
// include deal.II; the command line sees the plain interface of fem_solver.h. The material law
// at a Gauss point is constitutive.h; the choice of SRFs to solve at belongs to the
// strength-reduction driver, not to these files.
//
// The program follows the shape of deal.II's tutorial step-42 (elastoplastic contact), less its
// contact; its adaptivity is of step-6's kind (a refined mesh rebuilt for every solve from a
// recipe, refinement.cc), serial only. It runs serially (one process: Triangulation, SparseMatrix, UMFPACK)
// or, under `mpirun -n N` with N > 1, on a distributed mesh in the pattern of step-40
// (parallel::distributed::Triangulation, PETSc matrices and vectors, MUMPS). One class template,
// StrengthReductionSolver<Algebra>, serves both; the few places that differ (set-up of the
// matrix and vectors, the linear solve, the feature-point evaluation, the output) branch on
// Algebra::distributed, and every reduction goes through MPI collectives, which are the
// identity on one rank, so the serial numbers are those of the serial program:
//
//   run()
//     make_grid()                         mesh.h's quadrilaterals, boundary ids of the walls,
//       refine_mesh()                       the recipe of options.refinement (adaptive only)
//     setup_system()                      DoFs, make_constraints() (hanging nodes included),
//                                         sparsity, vectors,
//                                         setup_quadrature_point_history()
//     compute_external_force_norm()       |F_ext| at full gravity, the scale of the tolerance
//     solve_load_steps()                  for lambda = 1/N, ..., 1 (fem.path = "arc_length":
//                                         solve_arc_length(), continuation in lambda):
//       solve_newton(lambda)                Newton's method with a line search:
//         assemble_newton_system()            tangent K and residual -R
//         solve_newton_system()               K du = -R (UMFPACK; MUMPS on N > 1 ranks)
//         compute_nonlinear_residual()        -R only, for the line search
//       accept_load_step()                  the trial state becomes the converged one
//       (or reset_trial_state() and half the increment, fem.load_step_cuts)
//     postprocess()                       feature displacement, plastic points,
//                                         compute_column_errors(), extract_failure_surface()
//     output_results()                    solution.vtu (N > 1: .pvtu + one .vtu per rank)
//     mark_cells_for_refinement()         options.mark_refinement: estimate_error() (Kelly),
//                                         the cells of the next refinement step
//
// One file per stage, each with the explicit instantiations (both algebras) of its members that
// the other files call:
//   setup.cc            the constructor, make_grid(), setup_system(), make_constraints(),
//                       setup_quadrature_point_history(); run(); solve_at_srf() (fem_solver.h),
//                       which picks the algebra, and MpiSession
//   assembly.cc         integrate_cell(), assemble_newton_system(), compute_nonlinear_residual()
//   nonlinear_solve.cc  compute_external_force_norm(), solve_newton_system(), solve_newton(),
//                       accept_load_step(), reset_trial_state(), solve_load_steps(),
//                       solve_arc_length()
//   postprocessing.cc   postprocess(), feature_displacement(), compute_column_errors(),
//                       extract_failure_surface(), output_results()
//   refinement.cc       refine_mesh(), estimate_error(), mark_cells_for_refinement() (serial)
//
// The problem (small strain, quasi-static, tension positive). Find the displacement u with
// u = 0 on fixed walls and u . n = 0 on free-slip walls such that for all admissible v
//
//     R(u; v) = int_Omega eps(v) : sigma(u) dx - lambda int_Omega v . rho g dx = 0,
//
// where eps(v) = (grad v + grad v^T) / 2 and lambda = n/N is the load factor of load step n of
// N. Gravity is applied in N increments from the unstressed state. The stress sigma(u) at a
// Gauss point comes from the backward-Euler return mapping of constitutive.h applied to the
// strain increment since the last converged load step,
//
//     sigma_tr = sigma_n + D (eps(u) - eps(u_n)),
//     sigma    = sigma_tr                             if f(sigma_tr) <= 0 (elastic),
//     sigma    = sigma_tr - d_lambda D dg/dsigma      on the smooth Drucker-Prager cone,
//     sigma    = k_c / (3 alpha_phi) 1                at the cone's apex,
//
// with f = sqrt(J2) + alpha_phi I1 - k_c, g = sqrt(J2) + alpha_psi I1, strength c/SRF and
// tan(phi)/SRF. Newton's method solves K du = -R with the consistent tangent
//
//     K(du, v) = int_Omega eps(v) : C : eps(du) dx,     C = d sigma_{n+1} / d eps_{n+1}
//
// (constitutive.h gives C on the cone; it is non-symmetric when psi != phi, hence the direct
// solver), followed by a backtracking line search on |R|. The load step converges when
// |R| <= fem.tolerance * lambda * |F_ext| within fem.max_iterations linear solves.
#pragma once

#include "constitutive.h"
#include "dilatation_projection.h"
#include "fem_solver.h"

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/index_set.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/quadrature_point_data.h>
#include <deal.II/base/tensor.h>
#include <deal.II/base/timer.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/petsc_sparse_matrix.h>
#include <deal.II/lac/petsc_vector.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/sparsity_pattern.h>
#include <deal.II/lac/vector.h>

#include <vector>

namespace slope::fem {

// The history of one Gauss point, kept in a CellDataStorage (one per quadrature point of every
// active cell). `converged_*` is the state at the end of the last converged load step (sigma_n,
// the accumulated equivalent plastic strain); the trial fields are what the last assembly's
// return mapping gave from it for the current iterate, and become the converged state when the
// load step converges. Post-processing and output read the trial fields: at the end of a solve
// they belong to the last iterate, converged or not.
//
// `material` is the point's material: the index into Scene::materials (and into the solver's
// MaterialConstants) of Scene::material_at at the point's physical position, set once when the
// history is set up (setup.cc; every solve builds its mesh, adaptive refinement included, and
// its history afresh, so the points of refined cells take it from their own positions). The
// mesh is not aligned to the interfaces between regions: a cell that an interface cuts has
// points of both materials, so the interface is resolved to O(h). 0 in a one-material scene.
struct PointHistory {
  Mandel converged_stress{};
  double converged_eps_p = 0.0;
  Mandel stress{};     // trial sigma_{n+1}
  double eps_p = 0.0;  // trial accumulated equivalent plastic strain
  unsigned int material = 0;
};

// The constants of one material of the scene at the solve's SRF: its elasticity and elastic
// tangent D, its Drucker-Prager constants (strength c/SRF, tan(phi)/SRF: every material is
// reduced by the same factor), whether it is plastic (material.model) and its body force rho g.
struct MaterialConstants {
  Elasticity elasticity;
  MandelMatrix D{};
  DruckerPrager dp;
  bool plastic = false;
  dealii::Tensor<1, 2> body_force;  // N/m^3
};

// Per-assembly scratch space of the cell integration (assembly.cc).
struct AssemblyScratch;
struct AssemblyCopy;

// Which material tangent the Newton matrix is built from.
enum class Tangent {
  consistent,  // C of the return mapping: Newton's method proper
  initial,     // the elastic D: the initial-stiffness iteration of Griffiths & Lane
};

// The linear algebra and triangulation of the two ways the program runs.
// One MPI rank: today's serial program (deal.II Triangulation, SparseMatrix, Vector, UMFPACK).
struct SerialAlgebra {
  static constexpr bool distributed = false;
  using Tria = dealii::Triangulation<2>;
  using MatrixType = dealii::SparseMatrix<double>;
  using VectorType = dealii::Vector<double>;
};
// N > 1 ranks (step-40): every cell of the structured mesh is a coarse cell, i.e. one p4est tree
// (no refinement: fem.refinement = "adaptive" is refused on N > 1 ranks), partitioned by p4est;
// PETSc MPI matrices and vectors; MUMPS.
struct DistributedAlgebra {
  static constexpr bool distributed = true;
  using Tria = dealii::parallel::distributed::Triangulation<2>;
  using MatrixType = dealii::PETScWrappers::MPI::SparseMatrix;
  using VectorType = dealii::PETScWrappers::MPI::Vector;
};

// MPI reductions and the rank/size of a communicator that are the identity (rank 0 of 1) when MPI
// was not initialised (a plain run, see MpiSession): deal.II 9.4's Utilities::MPI::this_mpi_process
// and n_mpi_processes call MPI unconditionally.
namespace mpi = dealii::Utilities::MPI;
inline unsigned int mpi_size(const MPI_Comm& c) { return mpi::job_supports_mpi() ? mpi::n_mpi_processes(c) : 1; }
inline unsigned int mpi_rank(const MPI_Comm& c) { return mpi::job_supports_mpi() ? mpi::this_mpi_process(c) : 0; }
template <class T>
T mpi_sum(const T& v, const MPI_Comm& c) { return mpi::job_supports_mpi() ? mpi::sum(v, c) : v; }
template <class T>
T mpi_max(const T& v, const MPI_Comm& c) { return mpi::job_supports_mpi() ? mpi::max(v, c) : v; }
template <class T>
T mpi_min(const T& v, const MPI_Comm& c) { return mpi::job_supports_mpi() ? mpi::min(v, c) : v; }

// In-place MPI_Allreduce of doubles (the identity on one rank).
inline void all_reduce(std::vector<double>& values, MPI_Op op, const MPI_Comm& communicator) {
  if (values.empty() || !mpi::job_supports_mpi()) return;  // plain run: no MPI
  MPI_Allreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), MPI_DOUBLE, op, communicator);
}

// Thrown at a Newton iteration once SolveOptions::cancel is set; run() returns the solve as
// cancelled.
struct SolveCancelled {};

template <class Algebra>
class StrengthReductionSolver {
public:
  StrengthReductionSolver(const Scene& scene, double srf, const SolveOptions& options);
  SolveResult run();

private:
  // Set-up (setup.cc).
  void make_grid();
  void setup_system();
  void make_constraints();
  void setup_quadrature_point_history();

  // Assembly (assembly.cc).
  double assemble_newton_system(double load_factor, Tangent tangent);
  double compute_nonlinear_residual(double load_factor);
  void integrate_cell(const dealii::DoFHandler<2>::active_cell_iterator& cell, double load_factor,
                      AssemblyScratch& scratch, dealii::FullMatrix<double>* cell_matrix, Tangent tangent);
  // integrate_cell over the locally owned cells on WorkStream's threads, each cell handed to
  // `copier` serially in the cells' order; sets n_apex and n_plastic.
  template <class Copier>
  void for_each_locally_owned_cell(double load_factor, bool with_matrix, Tangent tangent, const Copier& copier);

  // The nonlinear solve (nonlinear_solve.cc).
  void compute_external_force_norm();
  void solve_newton_system();
  // max_iterations <= 0: fem.max_iterations
  bool solve_newton(double load_factor, int step, int n_steps, int max_iterations = 0);
  bool solve_load_steps();
  bool solve_arc_length();  // fem.path = "arc_length" (serial only)
  void accept_load_step();
  void reset_trial_state();
  void stop_if_cancelled() const {
    if (options.cancel && options.cancel->load(std::memory_order_relaxed)) throw SolveCancelled{};
  }

  // Post-processing and output (postprocessing.cc).
  void postprocess();
  dealii::Tensor<1, 2> feature_displacement() const;
  void compute_column_errors();
  void extract_failure_surface();
  void output_results();

  // Adaptive refinement (refinement.cc; serial only).
  void refine_mesh();
  dealii::Vector<float> estimate_error() const;
  void mark_cells_for_refinement();

  const Scene& scene;
  const double srf;
  const MPI_Comm mpi_communicator;
  const unsigned int n_ranks, this_rank;
  dealii::ConditionalOStream pcout;  // std::cout on rank 0
  const SolveOptions options;
  // One per Scene::materials (PointHistory::material indexes it); layered: more than one, the
  // points' materials set from their positions.
  const std::vector<MaterialConstants> materials;
  const bool layered;
  const bool b_bar;                 // fem.volumetric_strain is "cell_mean" or "cell_linear"
  const DilatationSpace dilatation;  // the space theta is projected onto (B-bar only)

  typename Algebra::Tria triangulation;
  const dealii::FESystem<2> fe;
  dealii::DoFHandler<2> dof_handler;
  const dealii::QGauss<2> quadrature;
  dealii::AffineConstraints<double> constraints;
  dealii::IndexSet locally_owned_dofs, locally_relevant_dofs;  // all dofs on one rank
  dealii::SparsityPattern sparsity_pattern;                     // serial only
  typename Algebra::MatrixType system_matrix;
  // solution: the current iterate u; converged_solution: u_n of the last converged load step
  // (both with ghost entries on N ranks, read on the cells); owned_solution: u, locally owned
  // entries, where u is updated (solution is always a copy of it); line_search_start: u before
  // the line search; system_rhs: -R of the last assembly (condensed); newton_update: du;
  // load_increment: u - u_{n-1} of the last converged load step (serial only, for the error
  // indicators of refinement.cc).
  typename Algebra::VectorType solution, converged_solution, load_increment;
  typename Algebra::VectorType owned_solution, line_search_start, newton_update, system_rhs;
  dealii::CellDataStorage<dealii::Triangulation<2>::cell_iterator, PointHistory> quadrature_point_history;

  double external_force_norm = 0.0;  // |F_ext| at full gravity (after condensation)
  int n_apex = 0, n_plastic = 0;     // return types in the last assembly
  dealii::TimerOutput computing_timer;
  SolveResult result;
};

}  // namespace slope::fem
