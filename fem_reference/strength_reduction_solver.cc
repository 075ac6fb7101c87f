// The deal.II program of the FEM reference: a plane-strain elastoplastic solve of a scene under
// its own weight at one strength reduction factor (SRF).
//
// This file owns everything that touches deal.II: the triangulation built from the structured
// mesh (mesh.h), the degrees of freedom and constraints, the quadrature-point history, the
// Newton iterations and the output. The material law at a Gauss point is constitutive.h; the
// choice of SRFs to solve at belongs to the strength-reduction driver, not to this file.
//
// The program follows the shape of deal.II's tutorial step-42 (elastoplastic contact), less its
// contact and adaptivity. It runs serially (one process: Triangulation, SparseMatrix, UMFPACK)
// or, under `mpirun -n N` with N > 1, on a distributed mesh in the pattern of step-40
// (parallel::distributed::Triangulation, PETSc matrices and vectors, MUMPS). One class template,
// StrengthReductionSolver<Algebra>, serves both; the few places that differ (set-up of the
// matrix and vectors, the linear solve, the feature-point evaluation, the output) branch on
// Algebra::distributed, and every reduction goes through MPI collectives, which are the
// identity on one rank, so the serial numbers are those of the serial program:
//
//   run()
//     make_grid()                         mesh.h's quadrilaterals, boundary ids of the walls
//     setup_system()                      DoFs, make_constraints(), sparsity, vectors,
//                                         setup_quadrature_point_history()
//     compute_external_force_norm()       |F_ext| at full gravity, the scale of the tolerance
//     solve_load_steps()                  for lambda = 1/N, ..., 1:
//       solve_newton(lambda)                Newton's method with a line search:
//         assemble_newton_system()            tangent K and residual -R
//         solve_newton_system()               K du = -R (UMFPACK; MUMPS on N > 1 ranks)
//         compute_nonlinear_residual()        -R only, for the line search
//       accept_load_step()                  the trial state becomes the converged one
//       (or reset_trial_state() and half the increment, fem.load_step_cuts)
//     postprocess()                       feature displacement, plastic points,
//                                         compute_column_errors(), extract_failure_surface()
//     output_results()                    solution.vtu (N > 1: .pvtu + one .vtu per rank)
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
//
// Elements: FE_Q(2) with its centre node constrained to the serendipity interpolation of the
// eight others, u_c = -1/4 sum(corners) + 1/2 sum(mid-sides), which is exactly the 8-node
// serendipity quadrilateral that Griffiths & Lane (1999) used. Gauss points per direction:
// degree + 1 (fem.integration = "full", the default: 3x3 for Q8) or degree ("reduced": 2x2 for
// Q8, as Griffiths & Lane). Degree 1 gives bilinear Q4 with 2x2 Gauss points.
// Why full is the default: with 2x2 points the plastic zone's tangent lets spurious modes of
// the Q8 element through, Newton's method stalls well below collapse and the FOS falls with
// the number of load steps (1.363, 1.340, 1.316 for 2, 10, 20 steps on Example 1); with 3x3
// points it is 1.387 for 4 and for 20 steps (docs/fem_reference.md).
//
// Volumetric strain (fem.volumetric_strain). With 3x3 points every Gauss point of a Q8 cell
// imposes its own constraint tr(eps) = 0 once the material flows plastically without dilatancy
// (psi = 0): nine constraints against about six degrees of freedom per cell in a large mesh, so
// the mechanism locks and the limit load is over-estimated (Nagtegaal, Parks & Rice 1974).
// "cell_mean" is the B-bar element of Hughes (1980) with a constant dilatation per cell:
//     eps_bar(u) = eps(u) + (theta_bar(u) - theta(u)) / 3 * 1,   theta = tr eps,
//     theta_bar(u) = (1 / |K|) int_K theta(u) dx,
// used for the strain increment of the return mapping, for B_i in the residual and for both
// sides of the tangent; eps_bar_zz = (theta_bar - theta) / 3 is not zero at a Gauss point, only
// its cell mean is. One constraint per cell (the Q8/P0 pair) removes the locking, but the
// pressure is then constant per cell (an O(h) error in the stress, 5 % in sigma_xx of the
// gravity column at h 0.1). "cell_linear" projects theta onto the linear functions of the cell
// instead (dilatation_projection.h; the Q8/P1 pair, three constraints per cell): linear
// dilatation fields, the gravity column's among them, are reproduced exactly.
#include "atomic_file.h"
#include "constitutive.h"
#include "dilatation_projection.h"
#include "fem_solver.h"
#include "mesh.h"
#include "reference_solutions.h"
#include "strength.h"

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/function.h>
#include <deal.II/base/index_set.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/quadrature_point_data.h>
#include <deal.II/base/timer.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/filtered_iterator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/petsc_solver.h>
#include <deal.II/lac/petsc_sparse_matrix.h>
#include <deal.II/lac/petsc_vector.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/sparse_direct.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/lac/vector.h>
#include <deal.II/numerics/data_out.h>
#include <deal.II/numerics/vector_tools.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <type_traits>
#include <utility>

namespace slope::fem {

using namespace dealii;

namespace {

Mandel to_mandel(const SymmetricTensor<2, 2>& e) { return {e[0][0], e[1][1], 0.0, sqrt2 * e[0][1]}; }

// The history of one Gauss point, kept in a CellDataStorage (one per quadrature point of every
// active cell). `converged_*` is the state at the end of the last converged load step (sigma_n,
// the accumulated equivalent plastic strain); the trial fields are what the last assembly's
// return mapping gave from it for the current iterate, and become the converged state when the
// load step converges. Post-processing and output read the trial fields: at the end of a solve
// they belong to the last iterate, converged or not.
struct PointHistory {
  Mandel converged_stress{};
  double converged_eps_p = 0.0;
  Mandel stress{};     // trial sigma_{n+1}
  double eps_p = 0.0;  // trial accumulated equivalent plastic strain
};

// Per-assembly scratch space of the cell integration (as deal.II's WorkStream scratch data,
// here used serially): FEValues and the Gauss-point strains and Mandel vectors.
struct AssemblyScratch {
  AssemblyScratch(const FiniteElement<2>& fe, const Quadrature<2>& quadrature)
      : fe_values(fe, quadrature,
                  update_values | update_gradients | update_quadrature_points | update_JxW_values),
        eps_now(quadrature.size()),
        eps_old(quadrature.size()),
        B(fe.n_dofs_per_cell()),
        CB(fe.n_dofs_per_cell()),
        div(fe.n_dofs_per_cell() * quadrature.size()),
        div_bar(fe.n_dofs_per_cell() * quadrature.size()),
        theta(quadrature.size()),
        theta_bar(quadrature.size()),
        points(quadrature.size()),
        weights(quadrature.size()),
        dofs(fe.n_dofs_per_cell()),
        cell_rhs(fe.n_dofs_per_cell()) {}
  FEValues<2> fe_values;
  std::vector<SymmetricTensor<2, 2>> eps_now, eps_old;  // eps(u), eps(u_n) at the Gauss points
  std::vector<Mandel> B, CB;                            // eps(phi_i), C eps(phi_j)
  // B-bar only: div phi_i at point q (i * nq + q) and its projection, the increment's dilatation
  // at the points, and the points and weights the projection is built from.
  std::vector<double> div, div_bar, theta, theta_bar;
  std::vector<std::array<double, 2>> points;
  std::vector<double> weights;
  std::vector<types::global_dof_index> dofs;
  Vector<double> cell_rhs;
};

// Which material tangent the Newton matrix is built from.
enum class Tangent {
  consistent,  // C of the return mapping: Newton's method proper
  initial,     // the elastic D: the initial-stiffness iteration of Griffiths & Lane
};

// The linear algebra and triangulation of the two ways the program runs.
// One MPI rank: today's serial program (deal.II Triangulation, SparseMatrix, Vector, UMFPACK).
struct SerialAlgebra {
  static constexpr bool distributed = false;
  using Tria = Triangulation<2>;
  using MatrixType = SparseMatrix<double>;
  using VectorType = Vector<double>;
};
// N > 1 ranks (step-40): every cell of the structured mesh is a coarse cell, i.e. one p4est tree
// (no refinement), partitioned by p4est; PETSc MPI matrices and vectors; MUMPS.
struct DistributedAlgebra {
  static constexpr bool distributed = true;
  using Tria = parallel::distributed::Triangulation<2>;
  using MatrixType = PETScWrappers::MPI::SparseMatrix;
  using VectorType = PETScWrappers::MPI::Vector;
};

template <class Tria>
Tria make_triangulation(const MPI_Comm& communicator) {
  if constexpr (std::is_same_v<Tria, Triangulation<2>>) {
    (void)communicator;
    return Tria();
  } else {
    return Tria(communicator);
  }
}

// MPI reductions and the rank/size of a communicator that are the identity (rank 0 of 1) when MPI
// was not initialised (a plain run, see MpiSession): deal.II 9.4's Utilities::MPI::this_mpi_process
// and n_mpi_processes call MPI unconditionally.
unsigned int mpi_size(const MPI_Comm& c) { return Utilities::MPI::job_supports_mpi() ? Utilities::MPI::n_mpi_processes(c) : 1; }
unsigned int mpi_rank(const MPI_Comm& c) { return Utilities::MPI::job_supports_mpi() ? Utilities::MPI::this_mpi_process(c) : 0; }
template <class T>
T mpi_sum(const T& v, const MPI_Comm& c) { return Utilities::MPI::job_supports_mpi() ? Utilities::MPI::sum(v, c) : v; }
template <class T>
T mpi_max(const T& v, const MPI_Comm& c) { return Utilities::MPI::job_supports_mpi() ? Utilities::MPI::max(v, c) : v; }
template <class T>
T mpi_min(const T& v, const MPI_Comm& c) { return Utilities::MPI::job_supports_mpi() ? Utilities::MPI::min(v, c) : v; }

// In-place MPI_Allreduce of doubles (the identity on one rank).
void all_reduce(std::vector<double>& values, MPI_Op op, const MPI_Comm& communicator) {
  if (values.empty() || !Utilities::MPI::job_supports_mpi()) return;  // plain run: no MPI
  MPI_Allreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), MPI_DOUBLE, op, communicator);
}

template <class Algebra>
class StrengthReductionSolver {
public:
  StrengthReductionSolver(const Scene& scene, double srf, const SolveOptions& options);
  SolveResult run();

private:
  // Set-up.
  void make_grid();
  void setup_system();
  void make_constraints();
  void setup_quadrature_point_history();
  void compute_external_force_norm();

  // The nonlinear solve.
  double assemble_newton_system(double load_factor, Tangent tangent);
  double compute_nonlinear_residual(double load_factor);
  void integrate_cell(const DoFHandler<2>::active_cell_iterator& cell, double load_factor,
                      AssemblyScratch& scratch, FullMatrix<double>* cell_matrix, Tangent tangent);
  void solve_newton_system();
  bool solve_newton(double load_factor, int step, int n_steps);
  bool solve_load_steps();
  void accept_load_step();
  void reset_trial_state();

  // Post-processing and output.
  void postprocess();
  Tensor<1, 2> feature_displacement() const;
  void compute_column_errors();
  void extract_failure_surface();
  void output_results();

  const Scene& scene;
  const double srf;
  const MPI_Comm mpi_communicator;
  const unsigned int n_ranks, this_rank;
  ConditionalOStream pcout;  // std::cout on rank 0
  const SolveOptions options;
  const Elasticity elasticity;
  DruckerPrager dp;
  const bool plastic;
  const bool b_bar;                 // fem.volumetric_strain is "cell_mean" or "cell_linear"
  const DilatationSpace dilatation;  // the space theta is projected onto (B-bar only)
  Tensor<1, 2> body_force;  // rho g, N/m^3

  typename Algebra::Tria triangulation;
  const FESystem<2> fe;
  DoFHandler<2> dof_handler;
  const QGauss<2> quadrature;
  AffineConstraints<double> constraints;
  IndexSet locally_owned_dofs, locally_relevant_dofs;  // all dofs on one rank
  SparsityPattern sparsity_pattern;                     // serial only
  typename Algebra::MatrixType system_matrix;
  // solution: the current iterate u; converged_solution: u_n of the last converged load step
  // (both with ghost entries on N ranks, read on the cells); owned_solution: u, locally owned
  // entries, where u is updated (solution is always a copy of it); line_search_start: u before
  // the line search; system_rhs: -R of the last assembly (condensed); newton_update: du.
  typename Algebra::VectorType solution, converged_solution;
  typename Algebra::VectorType owned_solution, line_search_start, newton_update, system_rhs;
  CellDataStorage<Triangulation<2>::cell_iterator, PointHistory> quadrature_point_history;

  double external_force_norm = 0.0;  // |F_ext| at full gravity (after condensation)
  int n_apex = 0, n_plastic = 0;     // return types in the last assembly
  TimerOutput computing_timer;
  SolveResult result;
};

template <class Algebra>
StrengthReductionSolver<Algebra>::StrengthReductionSolver(const Scene& scene_, double srf_,
                                                          const SolveOptions& options_)
    : scene(scene_),
      srf(srf_),
      mpi_communicator(MPI_COMM_WORLD),
      n_ranks(mpi_size(mpi_communicator)),
      this_rank(mpi_rank(mpi_communicator)),
      pcout(std::cout, this_rank == 0),
      options(options_),
      elasticity(Elasticity::from_young_poisson(scene_.material.youngs_modulus,
                                                scene_.material.poisson_ratio,
                                                scene_.plane == PlaneMode::stress)),
      plastic(scene_.material.model == MaterialModel::drucker_prager),
      b_bar(scene_.fem.volumetric_strain != FemVolumetricStrain::gauss_point),
      dilatation(scene_.fem.volumetric_strain == FemVolumetricStrain::cell_linear ? DilatationSpace::linear
                                                                                 : DilatationSpace::constant),
      triangulation(make_triangulation<typename Algebra::Tria>(mpi_communicator)),
      fe(FE_Q<2>(scene_.fem.degree), 2),
      dof_handler(triangulation),
      quadrature(scene_.fem.integration == FemIntegration::full ? scene_.fem.degree + 1 : scene_.fem.degree),
      // Sections are always timed; the summary is printed by run() only when options.timing.
      computing_timer(pcout, TimerOutput::never, TimerOutput::wall_times) {
  const DruckerPragerConstants k = drucker_prager_constants(scene.material, srf);
  dp = {k.alpha_phi, k.k_c, k.alpha_psi};
  for (int d = 0; d < 2; ++d) body_force[d] = scene.material.density * scene.gravity[d];
  result.srf = srf;
}

// ---- set-up ---------------------------------------------------------------------------------

// The structured mesh of mesh.h as a deal.II triangulation; boundary id 1 + w on the faces of
// wall w, 0 (traction free) elsewhere, crack faces included.
template <class Algebra>
void StrengthReductionSolver<Algebra>::make_grid() {
  const QuadMesh mesh = build_quad_mesh(scene);
  std::vector<Point<2>> vertices;
  for (const Vec2& v : mesh.vertices) vertices.emplace_back(v[0], v[1]);
  std::vector<CellData<2>> cells(mesh.cells.size());
  for (size_t c = 0; c < mesh.cells.size(); ++c)
    for (unsigned int v = 0; v < 4; ++v) cells[c].vertices[v] = mesh.cells[c][v];
  triangulation.create_triangulation(vertices, cells, SubCellData());

  const double tol = 1e-8 * scene.height();
  for (const auto& face : triangulation.active_face_iterators()) {
    if (!face->at_boundary()) continue;
    const Point<2> a = face->vertex(0), b = face->vertex(1);
    for (size_t w = 0; w < scene.walls.size(); ++w) {
      const Wall& wall = scene.walls[w];
      const Point<2> p(wall.a[0], wall.a[1]), q(wall.b[0], wall.b[1]);
      const Tensor<1, 2> e = q - p;
      auto on_wall = [&](const Point<2>& x) {
        const double t = ((x - p) * e) / e.norm_square();
        const double dist = (x - (p + t * e)).norm();
        return dist <= tol && t >= -1e-9 && t <= 1 + 1e-9;
      };
      if (on_wall(a) && on_wall(b)) face->set_boundary_id(static_cast<types::boundary_id>(1 + w));
    }
  }
  result.element_size = mesh.element_size;
  if (options.verbose)
    pcout << "mesh: " << triangulation.n_global_active_cells() << " cells (" << mesh.columns << " x "
              << mesh.rows << " grid, h = " << mesh.element_size << " m, " << mesh.removed_cells
              << " cut out for cracks, " << mesh.aligned_cracks << " crack(s) aligned)\n";
}

// Degrees of freedom, constraints, the sparsity pattern of the condensed matrix, the vectors and
// the quadrature-point history.
template <class Algebra>
void StrengthReductionSolver<Algebra>::setup_system() {
  dof_handler.distribute_dofs(fe);
  locally_owned_dofs = dof_handler.locally_owned_dofs();
  DoFTools::extract_locally_relevant_dofs(dof_handler, locally_relevant_dofs);
  make_constraints();

  if constexpr (!Algebra::distributed) {
    DynamicSparsityPattern dsp(dof_handler.n_dofs());
    DoFTools::make_sparsity_pattern(dof_handler, dsp, constraints, false);
    sparsity_pattern.copy_from(dsp);
    system_matrix.reinit(sparsity_pattern);
    for (auto* v : {&solution, &converged_solution, &owned_solution, &line_search_start, &newton_update, &system_rhs})
      v->reinit(dof_handler.n_dofs());
  } else {
    // step-40: the rows of the locally owned dofs, their entries from the locally owned cells
    // of every rank.
    DynamicSparsityPattern dsp(locally_relevant_dofs);
    DoFTools::make_sparsity_pattern(dof_handler, dsp, constraints, false);
    SparsityTools::distribute_sparsity_pattern(dsp, locally_owned_dofs, mpi_communicator, locally_relevant_dofs);
    system_matrix.reinit(locally_owned_dofs, locally_owned_dofs, dsp, mpi_communicator);
    for (auto* v : {&solution, &converged_solution})
      v->reinit(locally_owned_dofs, locally_relevant_dofs, mpi_communicator);
    for (auto* v : {&owned_solution, &line_search_start, &newton_update, &system_rhs})
      v->reinit(locally_owned_dofs, mpi_communicator);
  }
  setup_quadrature_point_history();
  result.n_cells = triangulation.n_global_active_cells();
  result.n_dofs = dof_handler.n_dofs();
  unsigned int n_constrained = 0;  // constrained dofs (each counted by its owner)
  for (const types::global_dof_index i : locally_owned_dofs) n_constrained += constraints.is_constrained(i) ? 1 : 0;
  n_constrained = mpi_sum(n_constrained, mpi_communicator);
  result.n_constrained_dofs = n_constrained;
  if (options.verbose)
    pcout << "dofs: " << dof_handler.n_dofs() << " (" << n_constrained << " constrained)\n";
}

// All constraints are homogeneous and do not change during the solve, so the Newton update
// (and hence every iterate, starting from u = 0) satisfies them:
// - serendipity (degree 2): the centre node of each FE_Q(2) cell follows the eight others,
//   u_c = -1/4 sum(corner values) + 1/2 sum(mid-side values), per component. In FE_Q(2),
//   base shape functions 0-3 sit at the vertices, 4-7 on the lines, 8 at the centre;
// - fixed walls: u = 0;
// - free-slip walls (horizontal or vertical only): u . n = 0, i.e. the normal component zero.
template <class Algebra>
void StrengthReductionSolver<Algebra>::make_constraints() {
  constraints.clear();
  if constexpr (Algebra::distributed) constraints.reinit(locally_relevant_dofs);
  if (scene.fem.degree == 2 && scene.fem.quadratic == FemQuadratic::serendipity) {
    std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
    for (const auto& cell : dof_handler.active_cell_iterators()) {
      if (cell->is_artificial()) continue;  // N ranks: locally owned and ghost cells
      cell->get_dof_indices(dofs);
      for (unsigned int comp = 0; comp < 2; ++comp) {
        types::global_dof_index centre = numbers::invalid_dof_index;
        std::vector<std::pair<types::global_dof_index, double>> entries;
        for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i) {
          const auto [c, base] = fe.system_to_component_index(i);
          if (c != comp) continue;
          if (base == 8) centre = dofs[i];
          else entries.emplace_back(dofs[i], base < 4 ? -0.25 : 0.5);
        }
        constraints.add_line(centre);
        constraints.add_entries(centre, entries);
      }
    }
  }
  for (size_t w = 0; w < scene.walls.size(); ++w) {
    const Wall& wall = scene.walls[w];
    ComponentMask mask(2, true);
    if (wall.type == WallType::free_slip) {
      const bool vertical = std::abs(wall.a[0] - wall.b[0]) <= 1e-12 * scene.height();
      mask = ComponentMask(std::vector<bool>{vertical, !vertical});
    }
    VectorTools::interpolate_boundary_values(dof_handler, static_cast<types::boundary_id>(1 + w),
                                             Functions::ZeroFunction<2>(2), constraints, mask);
  }
  constraints.close();
}

// One PointHistory per Gauss point of every locally owned cell (every cell on one rank),
// unstressed.
template <class Algebra>
void StrengthReductionSolver<Algebra>::setup_quadrature_point_history() {
  for (const auto& cell : triangulation.active_cell_iterators())
    if (cell->is_locally_owned()) quadrature_point_history.initialize(cell, quadrature.size());
}

// |F_ext|: the condensed body-force vector at full gravity, i.e. -R at lambda = 1 with u = 0
// and zero stress. The residual evaluation writes trial states (all elastic and zero here),
// which are reset to the converged (unstressed) ones.
template <class Algebra>
void StrengthReductionSolver<Algebra>::compute_external_force_norm() {
  compute_nonlinear_residual(1.0);
  external_force_norm = system_rhs.l2_norm();
  reset_trial_state();
}

// ---- assembly -------------------------------------------------------------------------------

// The contribution of one cell to -R and, when cell_matrix is given, to K. At each Gauss point
// x_q with weight JxW_q, the return mapping of constitutive.h turns the strain increment
// eps(u) - eps(u_n) and the converged stress sigma_n into sigma_{n+1} and its tangent C; the
// result is stored as the point's trial state, and with the Mandel vectors B_i = eps(phi_i)
// (B-bar eps_bar(phi_i) with fem.volumetric_strain "cell_mean" or "cell_linear")
//     (-R)_i += (lambda phi_i . rho g - B_i . sigma_{n+1}) JxW_q,
//     K_ij   += B_i . (C B_j) JxW_q        (C replaced by D for Tangent::initial).
template <class Algebra>
void StrengthReductionSolver<Algebra>::integrate_cell(const DoFHandler<2>::active_cell_iterator& cell,
                                             double load_factor, AssemblyScratch& scratch,
                                             FullMatrix<double>* cell_matrix, Tangent tangent) {
  const unsigned int dpc = fe.n_dofs_per_cell(), nq = quadrature.size();
  const FEValuesExtractors::Vector displacement(0);
  FEValues<2>& fe_values = scratch.fe_values;
  std::vector<Mandel>& B = scratch.B;
  std::vector<Mandel>& CB = scratch.CB;
  Vector<double>& cell_rhs = scratch.cell_rhs;
  const std::vector<std::shared_ptr<PointHistory>> history = quadrature_point_history.get_data(cell);

  fe_values.reinit(cell);
  fe_values[displacement].get_function_symmetric_gradients(solution, scratch.eps_now);
  fe_values[displacement].get_function_symmetric_gradients(converged_solution, scratch.eps_old);
  cell->get_dof_indices(scratch.dofs);
  cell_rhs = 0;
  if (cell_matrix) *cell_matrix = 0;
  const MandelMatrix D = slope::fem::elastic_tangent(elasticity);

  // B-bar: theta_bar = P theta of the increment's dilatation and of every div phi_i, with the
  // cell's projection P (dilatation_projection.h).
  std::vector<double>& theta_bar = scratch.theta_bar;
  if (b_bar) {
    for (unsigned int q = 0; q < nq; ++q) {
      const Point<2>& x = fe_values.quadrature_point(q);
      scratch.points[q] = {x[0], x[1]};
      scratch.weights[q] = fe_values.JxW(q);
      scratch.theta[q] = trace(scratch.eps_now[q] - scratch.eps_old[q]);
      for (unsigned int i = 0; i < dpc; ++i) scratch.div[i * nq + q] = fe_values[displacement].divergence(i, q);
    }
    const std::vector<double> P = dilatation_projection(scratch.points, scratch.weights, dilatation);
    std::fill(theta_bar.begin(), theta_bar.end(), 0.0);
    for (unsigned int q = 0; q < nq; ++q)
      for (unsigned int r = 0; r < nq; ++r) theta_bar[q] += P[q * nq + r] * scratch.theta[r];
    for (unsigned int i = 0; i < dpc; ++i)
      for (unsigned int q = 0; q < nq; ++q) {
        double d = 0.0;
        for (unsigned int r = 0; r < nq; ++r) d += P[q * nq + r] * scratch.div[i * nq + r];
        scratch.div_bar[i * nq + q] = d;
      }
  }
  // eps_bar = eps + (theta_bar - theta) / 3 on the three normal components (Mandel).
  auto bar = [](Mandel m, double theta, double theta_bar) {
    for (int k = 0; k < 3; ++k) m[k] += (theta_bar - theta) / 3.0;
    return m;
  };
  for (unsigned int q = 0; q < nq; ++q) {
    PointHistory& point = *history[q];
    Mandel d_eps = to_mandel(scratch.eps_now[q] - scratch.eps_old[q]);
    if (b_bar) d_eps = bar(d_eps, scratch.theta[q], theta_bar[q]);
    const ConstitutiveResult r = update_stress(elasticity, dp, plastic, point.converged_stress, d_eps);
    point.stress = r.stress;
    point.eps_p = point.converged_eps_p + r.delta_eps_p;
    n_apex += r.type == ReturnType::apex;
    n_plastic += r.type == ReturnType::smooth_cone;
    const double JxW = fe_values.JxW(q);
    for (unsigned int i = 0; i < dpc; ++i) {
      B[i] = to_mandel(fe_values[displacement].symmetric_gradient(i, q));
      if (b_bar) B[i] = bar(B[i], scratch.div[i * nq + q], scratch.div_bar[i * nq + q]);
    }
    for (unsigned int i = 0; i < dpc; ++i) {
      cell_rhs(i) += (load_factor * (fe_values[displacement].value(i, q) * body_force) -
                      dot(B[i], r.stress)) * JxW;
    }
    if (cell_matrix) {
      for (unsigned int j = 0; j < dpc; ++j) CB[j] = mat_vec(tangent == Tangent::initial ? D : r.tangent, B[j]);
      for (unsigned int i = 0; i < dpc; ++i)
        for (unsigned int j = 0; j < dpc; ++j) (*cell_matrix)(i, j) += dot(B[i], CB[j]) * JxW;
    }
  }
}

// The linear system of one Newton iteration, K du = -R, condensed with the constraints; K from
// the consistent tangent (or the elastic one, see Tangent). Returns |R| (condensed) and leaves
// the trial states of the current iterate in the quadrature-point history.
template <class Algebra>
double StrengthReductionSolver<Algebra>::assemble_newton_system(double load_factor, Tangent tangent) {
  TimerOutput::Scope t(computing_timer, "Assembly");
  AssemblyScratch scratch(fe, quadrature);
  FullMatrix<double> cell_matrix(fe.n_dofs_per_cell(), fe.n_dofs_per_cell());

  system_matrix = 0;
  system_rhs = 0;
  n_apex = n_plastic = 0;
  for (const auto& cell : dof_handler.active_cell_iterators()) {
    if (!cell->is_locally_owned()) continue;
    integrate_cell(cell, load_factor, scratch, &cell_matrix, tangent);
    constraints.distribute_local_to_global(cell_matrix, scratch.cell_rhs, scratch.dofs, system_matrix,
                                           system_rhs);
  }
  system_matrix.compress(VectorOperation::add);
  system_rhs.compress(VectorOperation::add);
  return system_rhs.l2_norm();
}

// -R(u) = lambda F_ext - F_int(u) alone (condensed), for the line search; returns |R| and, like
// assemble_newton_system, leaves the trial states of `solution` in the history.
template <class Algebra>
double StrengthReductionSolver<Algebra>::compute_nonlinear_residual(double load_factor) {
  TimerOutput::Scope t(computing_timer, "Residual");
  AssemblyScratch scratch(fe, quadrature);

  system_rhs = 0;
  n_apex = n_plastic = 0;
  for (const auto& cell : dof_handler.active_cell_iterators()) {
    if (!cell->is_locally_owned()) continue;
    integrate_cell(cell, load_factor, scratch, nullptr, Tangent::consistent);
    constraints.distribute_local_to_global(scratch.cell_rhs, scratch.dofs, system_rhs);
  }
  system_rhs.compress(VectorOperation::add);
  return system_rhs.l2_norm();
}

// newton_update = K^-1 (-R) with a sparse direct solver (K is non-symmetric for non-associated
// flow): UMFPACK on one rank, MUMPS (through PETSc, LU, all ranks) on N ranks; then the
// constrained entries from the constraints.
template <class Algebra>
void StrengthReductionSolver<Algebra>::solve_newton_system() {
  TimerOutput::Scope t(computing_timer, "Solve");
  if constexpr (!Algebra::distributed) {
    SparseDirectUMFPACK direct;
    newton_update = system_rhs;
    direct.initialize(system_matrix);
    direct.solve(newton_update);
  } else {
    SolverControl control;
    PETScWrappers::SparseDirectMUMPS direct(control, mpi_communicator);
    direct.solve(system_matrix, newton_update, system_rhs);
  }
  constraints.distribute(newton_update);
}

// ---- the nonlinear solve ------------------------------------------------------------------------

// Newton iterations for one load step lambda; true when |R| <= tol lambda |F_ext| within
// fem.max_iterations linear solves. Each iteration:
//   1. solve K du = -R with the consistent tangent;
//   2. backtracking line search: the first a in 1, 1/2, ..., 1/32 with
//      |R(u + a du)| < (1 - 1e-4 a) |R(u)|;
//   3. if none: the consistent-tangent direction does not reduce |R| (elastic/plastic
//      switching near the limit state); take one full initial-stiffness step instead,
//      u += D_el^-1 (-R), the iteration Griffiths & Lane's scheme is built on (counted in
//      result.initial_stiffness_steps);
//   4. reassemble K and -R at the new iterate.
template <class Algebra>
bool StrengthReductionSolver<Algebra>::solve_newton(double load_factor, int step, int n_steps) {
  const double target = scene.fem.tolerance * load_factor * external_force_norm;
  double residual = assemble_newton_system(load_factor, Tangent::consistent);
  int it = 0;
  bool converged = residual <= target;
  while (!converged && it < scene.fem.max_iterations && std::isfinite(residual)) {
    ++it;
    solve_newton_system();

    line_search_start = owned_solution;
    double step_length = 0.0;
    for (double a = 1.0; a > 1.0 / 64; a *= 0.5) {
      owned_solution = line_search_start;
      owned_solution.add(a, newton_update);
      solution = owned_solution;
      if (compute_nonlinear_residual(load_factor) < (1.0 - 1e-4 * a) * residual) {
        step_length = a;
        break;
      }
    }
    if (step_length == 0.0) {
      owned_solution = line_search_start;
      solution = owned_solution;
      assemble_newton_system(load_factor, Tangent::initial);
      solve_newton_system();
      owned_solution.add(1.0, newton_update);
      solution = owned_solution;
      ++result.initial_stiffness_steps;
    }
    residual = assemble_newton_system(load_factor, Tangent::consistent);
    converged = residual <= target;
    if (std::getenv("SLOPE_FEM_DEBUG")) {  // diagnostics: one line per iteration
      n_apex = mpi_sum(n_apex, mpi_communicator);
      n_plastic = mpi_sum(n_plastic, mpi_communicator);
      pcout << "    it " << it << " step " << step_length << " |R|/|F| " << residual / (load_factor * external_force_norm)
                << " apex " << n_apex << " plastic " << n_plastic << "\n";
    }
  }
  result.iterations += it;
  result.final_residual = residual / (load_factor * external_force_norm);
  if (options.verbose)
    pcout << "  SRF " << std::fixed << std::setprecision(4) << srf << " load step " << step
              << (scene.fem.load_step_cuts > 0 ? "" : "/" + std::to_string(n_steps))
              << " (lambda " << load_factor << "): " << (converged ? "converged" : "NOT converged") << " in " << it
              << " iterations, |R|/|F| = " << std::scientific << std::setprecision(2)
              << result.final_residual << std::defaultfloat << std::endl;
  return converged;
}

// The end of a converged load step: u_n <- u, and at every Gauss point the trial state of the
// last assembly (at u) becomes the converged one.
template <class Algebra>
void StrengthReductionSolver<Algebra>::accept_load_step() {
  converged_solution = owned_solution;
  for (const auto& cell : triangulation.active_cell_iterators()) {
    if (!cell->is_locally_owned()) continue;
    for (const std::shared_ptr<PointHistory>& point : quadrature_point_history.get_data(cell)) {
      point->converged_stress = point->stress;
      point->converged_eps_p = point->eps_p;
    }
  }
}

// Trial state <- converged state at every Gauss point.
template <class Algebra>
void StrengthReductionSolver<Algebra>::reset_trial_state() {
  for (const auto& cell : triangulation.active_cell_iterators()) {
    if (!cell->is_locally_owned()) continue;
    for (const std::shared_ptr<PointHistory>& point : quadrature_point_history.get_data(cell)) {
      point->stress = point->converged_stress;
      point->eps_p = point->converged_eps_p;
    }
  }
}

// Gravity in scene.fem.load_steps equal increments, lambda = 1/N, 2/N, ..., 1, each solved by
// Newton's method from the last converged state. With fem.load_step_cuts = m > 0 an increment
// that does not converge is restarted from the last converged state at half its size, at most m
// times in a row (smallest increment 1/(N 2^m)); after a converged increment the next one
// doubles again, up to 1/N. The SRF has failed at the first increment that does not converge
// at its smallest size: the slope cannot carry lambda + d_lambda of its weight. True when all
// converged.
template <class Algebra>
bool StrengthReductionSolver<Algebra>::solve_load_steps() {
  const int n_steps = scene.fem.load_steps;
  // lambda in units of the smallest increment, so that without cuts lambda = step / N exactly
  const long long full_step = 1LL << scene.fem.load_step_cuts;
  const long long total = full_step * n_steps;
  long long done = 0;
  long long increment = full_step;
  int step = 0;
  while (done < total) {
    increment = std::min(increment, total - done);
    ++step;
    if (!solve_newton(static_cast<double>(done + increment) / static_cast<double>(total), step, n_steps)) {
      if (increment == 1) return false;
      // restart the increment from u_n at half its size
      owned_solution = converged_solution;
      solution = owned_solution;
      reset_trial_state();
      increment /= 2;
      ++result.load_step_cuts;
      continue;
    }
    done += increment;
    accept_load_step();
    ++result.load_steps_done;
    result.lambda_converged = static_cast<double>(done) / static_cast<double>(total);
    increment = std::min(2 * increment, full_step);
  }
  return true;
}

// ---- post-processing ----------------------------------------------------------------------------

// Displacement at the scene's feature point (the slope crest). N ranks: the value from the
// lowest rank whose locally owned cells contain the point (or, outside the mesh, that has the
// nearest vertex), summed with zeros from the others so that every rank has it.
template <class Algebra>
Tensor<1, 2> StrengthReductionSolver<Algebra>::feature_displacement() const {
  const Point<2> p(scene.feature_point[0], scene.feature_point[1]);
  Vector<double> value(2);
  if constexpr (Algebra::distributed) {
    const MappingQ1<2> mapping;
    bool found = false;
    for (const auto& cell : dof_handler.active_cell_iterators()) {
      if (!cell->is_locally_owned()) continue;
      try {
        const Point<2> unit = mapping.transform_real_to_unit_cell(cell, p);
        if (!GeometryInfo<2>::is_inside_unit_cell(unit, 1e-10)) continue;
        FEValues<2> fe_values(mapping, fe, Quadrature<2>(GeometryInfo<2>::project_to_unit_cell(unit)), update_values);
        fe_values.reinit(cell);
        std::vector<Vector<double>> values(1, Vector<double>(2));
        fe_values.get_function_values(solution, values);
        value = values[0];
        found = true;
        break;
      } catch (...) {
        continue;  // the mapping cannot invert at p: p is not in this cell
      }
    }
    double best = found ? 0.0 : INFINITY;
    if (!found)  // not inside the mesh (e.g. in a crack slot): the nearest vertex
      for (const auto& cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          for (unsigned int v = 0; v < 4; ++v)
            if (cell->vertex(v).distance(p) < best) {
              best = cell->vertex(v).distance(p);
              for (unsigned int c = 0; c < 2; ++c) value[c] = solution[cell->vertex_dof_index(v, c)];
            }
    const double global_best = mpi_min(best, mpi_communicator);
    const unsigned int source = mpi_min(best == global_best ? this_rank : n_ranks, mpi_communicator);
    std::vector<double> u{this_rank == source ? value[0] : 0.0, this_rank == source ? value[1] : 0.0};
    all_reduce(u, MPI_SUM, mpi_communicator);
    Tensor<1, 2> result_u;
    result_u[0] = u[0];
    result_u[1] = u[1];
    return result_u;
  }
  try {
    VectorTools::point_value(dof_handler, solution, p, value);
  } catch (...) {
    // Not inside the mesh (e.g. in a crack slot): the nearest vertex.
    double best = INFINITY;
    for (const auto& cell : dof_handler.active_cell_iterators())
      for (unsigned int v = 0; v < 4; ++v)
        if (cell->vertex(v).distance(p) < best) {
          best = cell->vertex(v).distance(p);
          for (unsigned int c = 0; c < 2; ++c) value[c] = solution[cell->vertex_dof_index(v, c)];
        }
  }
  Tensor<1, 2> u;
  u[0] = value[0];
  u[1] = value[1];
  return u;
}

// Relative L2 errors of the Gauss-point stresses against the exact gravity column
// (slope::exact::GravityColumn: sigma_yy = -gamma (y_top - y), sigma_xx = K0 sigma_yy), with
// the integrals evaluated by the same quadrature:
//     e_yy = sqrt( sum_q (sigma_yy,q - sigma_yy(y_q))^2 JxW_q / sum_q sigma_yy(y_q)^2 JxW_q ),
// and e_xx alike. Small strain: y_q is the Gauss point of the undeformed mesh.
template <class Algebra>
void StrengthReductionSolver<Algebra>::compute_column_errors() {
  const exact::GravityColumn column(scene);
  FEValues<2> fe_values(fe, quadrature, update_quadrature_points | update_JxW_values);
  double eyy = 0, nyy = 0, exx = 0, nxx = 0;
  for (const auto& cell : dof_handler.active_cell_iterators()) {
    if (!cell->is_locally_owned()) continue;
    fe_values.reinit(cell);
    const std::vector<std::shared_ptr<const PointHistory>> history = std::as_const(quadrature_point_history).get_data(cell);
    for (unsigned int q = 0; q < quadrature.size(); ++q) {
      const Mandel& s = history[q]->stress;
      const exact::Stress ref = column.stress(fe_values.quadrature_point(q)[1]);
      const double w = fe_values.JxW(q);
      eyy += w * (s[1] - ref.yy) * (s[1] - ref.yy);
      nyy += w * ref.yy * ref.yy;
      exx += w * (s[0] - ref.xx) * (s[0] - ref.xx);
      nxx += w * ref.xx * ref.xx;
    }
  }
  std::vector<double> sums{eyy, nyy, exx, nxx};
  all_reduce(sums, MPI_SUM, mpi_communicator);
  eyy = sums[0], nyy = sums[1], exx = sums[2], nxx = sums[3];
  result.column.evaluated = true;
  result.column.k0 = column.k0;
  result.column.sigma_yy_rel_l2 = std::sqrt(eyy / nyy);
  result.column.sigma_xx_rel_l2 = std::sqrt(exx / nxx);
}

// Centre line of the plastic-strain band: Gauss points binned by x (bins of one element size);
// in each bin whose peak exceeds 10% of the global peak, the eps_p-weighted mean position of
// the points above half the bin's peak.
template <class Algebra>
void StrengthReductionSolver<Algebra>::extract_failure_surface() {
  FEValues<2> fe_values(fe, quadrature, update_quadrature_points);
  struct Sample { Point<2> x; double e; };
  std::vector<Sample> samples;
  double peak = 0, xmin = INFINITY, xmax = -INFINITY;
  for (const auto& cell : dof_handler.active_cell_iterators()) {
    if (!cell->is_locally_owned()) continue;
    fe_values.reinit(cell);
    const std::vector<std::shared_ptr<const PointHistory>> history = std::as_const(quadrature_point_history).get_data(cell);
    for (unsigned int q = 0; q < quadrature.size(); ++q) {
      const Sample s{fe_values.quadrature_point(q), history[q]->eps_p};
      samples.push_back(s);
      peak = std::max(peak, s.e);
      xmin = std::min(xmin, s.x[0]);
      xmax = std::max(xmax, s.x[0]);
    }
  }
  // N ranks: each has the samples of its own cells; the bins are reduced over the ranks.
  peak = mpi_max(peak, mpi_communicator);
  xmin = mpi_min(xmin, mpi_communicator);
  xmax = mpi_max(xmax, mpi_communicator);
  result.failure_surface.clear();
  if (!(peak > 0)) return;
  const double h = result.element_size;
  const int nbins = std::max(1, static_cast<int>(std::ceil((xmax - xmin) / h)));
  std::vector<double> bin_peak(nbins, 0.0);
  auto bin_of = [&](double x) { return std::min(nbins - 1, static_cast<int>((x - xmin) / h)); };
  for (const Sample& s : samples) bin_peak[bin_of(s.x[0])] = std::max(bin_peak[bin_of(s.x[0])], s.e);
  all_reduce(bin_peak, MPI_MAX, mpi_communicator);
  std::vector<double> wx(nbins, 0), wy(nbins, 0), ww(nbins, 0);
  for (const Sample& s : samples) {
    const int b = bin_of(s.x[0]);
    if (bin_peak[b] < 0.1 * peak || s.e < 0.5 * bin_peak[b]) continue;
    wx[b] += s.e * s.x[0];
    wy[b] += s.e * s.x[1];
    ww[b] += s.e;
  }
  all_reduce(wx, MPI_SUM, mpi_communicator);
  all_reduce(wy, MPI_SUM, mpi_communicator);
  all_reduce(ww, MPI_SUM, mpi_communicator);
  for (int b = 0; b < nbins; ++b)
    if (ww[b] > 0) result.failure_surface.push_back({wx[b] / ww[b], wy[b] / ww[b]});
}

// The figures of the result that come from the final iterate (converged or not): feature-point
// displacement, peak equivalent plastic strain and the number of plastic Gauss points, the
// gravity-column errors (verification scenes) and the failure surface (if asked for).
template <class Algebra>
void StrengthReductionSolver<Algebra>::postprocess() {
  TimerOutput::Scope t(computing_timer, "Post-processing");
  const Tensor<1, 2> u = feature_displacement();
  result.feature_displacement = {u[0], u[1]};
  result.feature_displacement_norm = u.norm();
  for (const auto& cell : triangulation.active_cell_iterators()) {
    if (!cell->is_locally_owned()) continue;
    for (const std::shared_ptr<const PointHistory>& point : std::as_const(quadrature_point_history).get_data(cell)) {
      result.max_plastic_strain = std::max(result.max_plastic_strain, point->eps_p);
      result.plastic_points += point->eps_p > 0 ? 1 : 0;
    }
  }
  result.max_plastic_strain = mpi_max(result.max_plastic_strain, mpi_communicator);
  result.plastic_points = mpi_sum(result.plastic_points, mpi_communicator);
  if (scene.verification == VerificationCase::gravity_column) compute_column_errors();
  if (options.failure_surface) extract_failure_surface();
}

// options.vtu_path: the displacement (nodal) and cell means of the Gauss-point fields eps_p,
// the stress components, sqrt(J2) and the yield function f at this SRF. N ranks: each rank
// writes its own cells to STEM.RANK.vtu (with a "subdomain" field) and rank 0 writes the record
// STEM.pvtu naming them (what DataOut::write_vtu_with_pvtu_record does, without the counter
// in the names that it would add).
template <class Algebra>
void StrengthReductionSolver<Algebra>::output_results() {
  TimerOutput::Scope t(computing_timer, "Output");
  DataOut<2> data_out;
  data_out.attach_dof_handler(dof_handler);
  const std::vector<std::string> names(2, "displacement");
  const std::vector<DataComponentInterpretation::DataComponentInterpretation> interpretation(
      2, DataComponentInterpretation::component_is_part_of_vector);
  data_out.add_data_vector(solution, names, DataOut<2>::type_dof_data, interpretation);

  const unsigned int nq = quadrature.size();
  const std::vector<std::string> fields{"eps_p", "sigma_xx", "sigma_yy", "sigma_zz", "sigma_xy", "sqrt_J2", "yield_f"};
  std::vector<Vector<double>> data(fields.size(), Vector<double>(triangulation.n_active_cells()));
  for (const auto& cell : triangulation.active_cell_iterators()) {
    if (!cell->is_locally_owned()) continue;
    const unsigned int c = cell->active_cell_index();
    const std::vector<std::shared_ptr<const PointHistory>> history = std::as_const(quadrature_point_history).get_data(cell);
    for (unsigned int q = 0; q < nq; ++q) {
      const PointHistory& s = *history[q];
      const double v[] = {s.eps_p, s.stress[0], s.stress[1], s.stress[2], s.stress[3] / sqrt2,
                          std::sqrt(j2(s.stress)), yield_function(dp, s.stress)};
      for (size_t f = 0; f < fields.size(); ++f) data[f][c] += v[f] / nq;
    }
  }
  for (size_t f = 0; f < fields.size(); ++f)
    data_out.add_data_vector(data[f], fields[f], DataOut<2>::type_cell_data);
  if constexpr (!Algebra::distributed) {
    data_out.build_patches(scene.fem.degree);
    slope::write_file_atomically(options.vtu_path, [&](std::ostream& out) { data_out.write_vtu(out); });
    result.vtu_file = options.vtu_path;
  } else {
    Vector<float> subdomain(triangulation.n_active_cells());
    for (unsigned int i = 0; i < subdomain.size(); ++i) subdomain(i) = static_cast<float>(triangulation.locally_owned_subdomain());
    data_out.add_data_vector(subdomain, "subdomain", DataOut<2>::type_cell_data);
    data_out.set_cell_selection([](const typename Triangulation<2>::cell_iterator& cell) {
      return cell->is_active() && cell->is_locally_owned();
    });
    data_out.build_patches(scene.fem.degree);
    const std::filesystem::path path(options.vtu_path);
    const std::string stem = path.stem().string();
    auto piece = [&](unsigned int rank) { return stem + "." + std::to_string(rank) + ".vtu"; };
    slope::write_file_atomically((path.parent_path() / piece(this_rank)).string(),
                                 [&](std::ostream& out) { data_out.write_vtu(out); });
    const std::filesystem::path record = path.parent_path() / (stem + ".pvtu");
    if (this_rank == 0) {
      std::vector<std::string> pieces;
      for (unsigned int r = 0; r < n_ranks; ++r) pieces.push_back(piece(r));
      slope::write_file_atomically(record.string(),
                                   [&](std::ostream& pvtu) { data_out.write_pvtu_record(pvtu, pieces); });
    }
    result.vtu_file = record.string();
  }
}

template <class Algebra>
SolveResult StrengthReductionSolver<Algebra>::run() {
  const auto t0 = std::chrono::steady_clock::now();
  {
    TimerOutput::Scope t(computing_timer, "Setup");
    make_grid();
    setup_system();
  }
  compute_external_force_norm();
  result.converged = solve_load_steps();
  postprocess();
  if (!options.vtu_path.empty()) output_results();
  result.mpi_ranks = n_ranks;
  result.linear_solver = Algebra::distributed ? "MUMPS (PETSc, distributed)" : "UMFPACK";
  result.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (options.timing) computing_timer.print_summary();
  return result;
}

}  // namespace

SolveResult solve_at_srf(const Scene& scene, double srf, const SolveOptions& options) {
  if (mpi_size(MPI_COMM_WORLD) == 1) {
    StrengthReductionSolver<SerialAlgebra> solver(scene, srf, options);
    return solver.run();
  }
  StrengthReductionSolver<DistributedAlgebra> solver(scene, srf, options);
  return solver.run();
}

struct MpiSession::Impl {
  Impl(int& argc, char**& argv) : init(argc, argv) {}
  Utilities::MPI::MPI_InitFinalize init;
};

// MPI is initialised only when an MPI launcher started the process (Open MPI's mpirun/mpiexec set
// OMPI_COMM_WORLD_SIZE, MPICH's Hydra PMI_SIZE, PMIx launchers PMIX_RANK), or when
// SLOPE_FEM_MPI=1 forces it. A plain `slope-fem` run then stays the serial program without MPI:
// Open MPI's singleton initialisation (it spawns an orted helper) and PETSc's would add about
// 0.5-1 s to every start. deal.II's Utilities::MPI functions answer rank 0 of 1 without MPI.
MpiSession::MpiSession(int& argc, char**& argv) {
  const char* forced = std::getenv("SLOPE_FEM_MPI");
  const bool launched = std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE") || std::getenv("PMIX_RANK");
  if (launched || (forced && std::string(forced) == "1")) impl = std::make_unique<Impl>(argc, argv);
}
MpiSession::~MpiSession() = default;
unsigned int MpiSession::rank() { return mpi_rank(MPI_COMM_WORLD); }
unsigned int MpiSession::size() { return mpi_size(MPI_COMM_WORLD); }

}  // namespace slope::fem
