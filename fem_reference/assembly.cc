// The assembly of the deal.II program of the FEM reference (strength_reduction_solver.h).
//
// This file owns the integration of one cell (the return mapping at its Gauss points, their
// contributions to the residual and the tangent), the Newton system K du = -R assembled from it
// and the residual alone, for the line search.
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
#include "strength_reduction_solver.h"

#include <deal.II/base/quadrature.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/work_stream.h>
#include <deal.II/grid/filtered_iterator.h>
#include <deal.II/fe/fe_values.h>

#include <algorithm>
#include <array>
#include <memory>
#include <vector>

namespace slope::fem {

using namespace dealii;

namespace {

Mandel to_mandel(const SymmetricTensor<2, 2>& e) { return {e[0][0], e[1][1], 0.0, sqrt2 * e[0][1]}; }

}  // namespace

// The scratch space of one thread's cell integration (deal.II's WorkStream scratch data):
// FEValues and the Gauss-point strains and Mandel vectors; WorkStream copies the sample once
// per thread.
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
  // FEValues is not copyable: a copy builds its own from the same element, points and flags.
  AssemblyScratch(const AssemblyScratch& o)
      : AssemblyScratch(o.fe_values.get_fe(), o.fe_values.get_quadrature()) {}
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
  int n_apex = 0, n_plastic = 0;  // return types of the cell's points (integrate_cell adds)
};

// What one cell hands to the serial copier: its matrix and right-hand side, their dofs and the
// return types of its points.
struct AssemblyCopy {
  explicit AssemblyCopy(unsigned int dpc) : cell_matrix(dpc, dpc), cell_rhs(dpc), dofs(dpc) {}
  FullMatrix<double> cell_matrix;
  Vector<double> cell_rhs;
  std::vector<types::global_dof_index> dofs;
  int n_apex = 0, n_plastic = 0;
};

// The contribution of one cell to -R and, when cell_matrix is given, to K. At each Gauss point
// x_q with weight JxW_q, in the point's material (its elasticity D, strength, model and rho g:
// PointHistory::material), the return mapping of constitutive.h turns the strain increment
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

  scratch.n_apex = scratch.n_plastic = 0;
  fe_values.reinit(cell);
  fe_values[displacement].get_function_symmetric_gradients(solution, scratch.eps_now);
  fe_values[displacement].get_function_symmetric_gradients(converged_solution, scratch.eps_old);
  cell->get_dof_indices(scratch.dofs);
  cell_rhs = 0;
  if (cell_matrix) *cell_matrix = 0;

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
  auto bar = [](Mandel m, double theta_q, double theta_bar_q) {
    for (int k = 0; k < 3; ++k) m[k] += (theta_bar_q - theta_q) / 3.0;
    return m;
  };
  for (unsigned int q = 0; q < nq; ++q) {
    PointHistory& point = *history[q];
    const MaterialConstants& m = materials[point.material];  // 0 in a one-material scene
    Mandel d_eps = to_mandel(scratch.eps_now[q] - scratch.eps_old[q]);
    if (b_bar) d_eps = bar(d_eps, scratch.theta[q], theta_bar[q]);
    const ConstitutiveResult r = update_stress(m.elasticity, m.dp, m.plastic, point.converged_stress, d_eps);
    point.stress = r.stress;
    point.eps_p = point.converged_eps_p + r.delta_eps_p;
    scratch.n_apex += r.type == ReturnType::apex;
    scratch.n_plastic += r.type == ReturnType::smooth_cone;
    const double JxW = fe_values.JxW(q);
    for (unsigned int i = 0; i < dpc; ++i) {
      B[i] = to_mandel(fe_values[displacement].symmetric_gradient(i, q));
      if (b_bar) B[i] = bar(B[i], scratch.div[i * nq + q], scratch.div_bar[i * nq + q]);
    }
    for (unsigned int i = 0; i < dpc; ++i) {
      cell_rhs(i) += (load_factor * (fe_values[displacement].value(i, q) * m.body_force) -
                      dot(B[i], r.stress)) * JxW;
    }
    if (cell_matrix) {
      for (unsigned int j = 0; j < dpc; ++j) CB[j] = mat_vec(tangent == Tangent::initial ? m.D : r.tangent, B[j]);
      for (unsigned int i = 0; i < dpc; ++i)
        for (unsigned int j = 0; j < dpc; ++j) (*cell_matrix)(i, j) += dot(B[i], CB[j]) * JxW;
    }
  }
}

// The cells of both assemblies run on the threads of deal.II's WorkStream (MultithreadInfo's
// limit, slope-fem --threads): integrate_cell reads the shared iterates and writes only its
// own cell's quadrature-point history and the thread's scratch; the copier adds each cell into
// the global system serially and in the cells' order, so the sums, and hence every result, are
// those of the serial loop bit for bit, on any number of threads.
template <class Algebra>
template <class Copier>
void StrengthReductionSolver<Algebra>::for_each_locally_owned_cell(double load_factor, bool with_matrix,
                                                                   Tangent tangent, const Copier& copier) {
  const auto cells = filter_iterators(dof_handler.active_cell_iterators(), IteratorFilters::LocallyOwnedCell());
  using CellIterator = typename decltype(cells)::IteratorOverIterators;
  auto worker = [&](const CellIterator& it, AssemblyScratch& scratch, AssemblyCopy& copy) {
    const DoFHandler<2>::active_cell_iterator& cell = *it;
    integrate_cell(cell, load_factor, scratch, with_matrix ? &copy.cell_matrix : nullptr, tangent);
    copy.cell_rhs = scratch.cell_rhs;
    copy.dofs = scratch.dofs;
    copy.n_apex = scratch.n_apex;
    copy.n_plastic = scratch.n_plastic;
  };
  n_apex = n_plastic = 0;
  WorkStream::run(cells.begin(), cells.end(), worker,
                  [&](const AssemblyCopy& copy) {
                    n_apex += copy.n_apex;
                    n_plastic += copy.n_plastic;
                    copier(copy);
                  },
                  AssemblyScratch(fe, quadrature), AssemblyCopy(fe.n_dofs_per_cell()));
}

// The linear system of one Newton iteration, K du = -R, condensed with the constraints; K from
// the consistent tangent (or the elastic one, see Tangent). Returns |R| (condensed) and leaves
// the trial states of the current iterate in the quadrature-point history.
template <class Algebra>
double StrengthReductionSolver<Algebra>::assemble_newton_system(double load_factor, Tangent tangent) {
  TimerOutput::Scope t(computing_timer, "Assembly");
  system_matrix = 0;
  system_rhs = 0;
  for_each_locally_owned_cell(load_factor, true, tangent, [&](const AssemblyCopy& c) {
    constraints.distribute_local_to_global(c.cell_matrix, c.cell_rhs, c.dofs, system_matrix, system_rhs);
  });
  system_matrix.compress(VectorOperation::add);
  system_rhs.compress(VectorOperation::add);
  return system_rhs.l2_norm();
}

// -R(u) = lambda F_ext - F_int(u) alone (condensed), for the line search; returns |R| and, like
// assemble_newton_system, leaves the trial states of `solution` in the history.
template <class Algebra>
double StrengthReductionSolver<Algebra>::compute_nonlinear_residual(double load_factor) {
  TimerOutput::Scope t(computing_timer, "Residual");
  system_rhs = 0;
  for_each_locally_owned_cell(load_factor, false, Tangent::consistent, [&](const AssemblyCopy& c) {
    constraints.distribute_local_to_global(c.cell_rhs, c.dofs, system_rhs);
  });
  system_rhs.compress(VectorOperation::add);
  return system_rhs.l2_norm();
}

// Explicit instantiations, for both algebras, of the members that nonlinear_solve.cc calls.
template double StrengthReductionSolver<SerialAlgebra>::assemble_newton_system(double, Tangent);
template double StrengthReductionSolver<SerialAlgebra>::compute_nonlinear_residual(double);
template double StrengthReductionSolver<DistributedAlgebra>::assemble_newton_system(double, Tangent);
template double StrengthReductionSolver<DistributedAlgebra>::compute_nonlinear_residual(double);

}  // namespace slope::fem
