// The nonlinear solve of the deal.II program of the FEM reference (strength_reduction_solver.h).
//
// This file owns the scale |F_ext| of the convergence tolerance, the linear solve K du = -R,
// Newton's method with its line search for one load step, and the load stepping with its
// increment cuts, which accepts or resets the trial states of the Gauss points; and the
// arc-length continuation of fem.path = "arc_length".
#include "strength_reduction_solver.h"

#include <deal.II/lac/petsc_solver.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/sparse_direct.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <memory>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace slope::fem {

using namespace dealii;

// |F_ext|: the condensed body-force vector at full gravity, i.e. -R at lambda = 1 with u = 0
// and zero stress. The residual evaluation writes trial states (all elastic and zero here),
// which are reset to the converged (unstressed) ones.
template <class Algebra>
void StrengthReductionSolver<Algebra>::compute_external_force_norm() {
  compute_nonlinear_residual(1.0);
  external_force_norm = system_rhs.l2_norm();
  reset_trial_state();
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
bool StrengthReductionSolver<Algebra>::solve_newton(double load_factor, int step, int n_steps, int max_iterations) {
  if (max_iterations <= 0) max_iterations = scene.fem.max_iterations;
  const double target = scene.fem.tolerance * load_factor * external_force_norm;
  double residual = assemble_newton_system(load_factor, Tangent::consistent);
  int it = 0;
  bool converged = residual <= target;
  std::vector<std::array<double, 2>>& history = result.newton_history.emplace_back();
  while (!converged && it < max_iterations && std::isfinite(residual)) {
    stop_if_cancelled();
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
    const int at_apex = mpi_sum(n_apex, mpi_communicator), on_cone = mpi_sum(n_plastic, mpi_communicator);
    history.push_back({residual / (load_factor * external_force_norm), static_cast<double>(at_apex + on_cone)});
    if (std::getenv("SLOPE_FEM_DEBUG"))  // diagnostics: one line per iteration
      pcout << "    it " << it << " step " << step_length << " |R|/|F| " << residual / (load_factor * external_force_norm)
            << " apex " << at_apex << " plastic " << on_cone << "\n";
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
// last assembly (at u) becomes the converged one. Serial: the increment u - u_n is kept for the
// error indicators of fem.refinement_indicator = "load_increment" and "mechanism" (refinement.cc).
template <class Algebra>
void StrengthReductionSolver<Algebra>::accept_load_step() {
  if constexpr (!Algebra::distributed) {
    load_increment = owned_solution;
    load_increment -= converged_solution;
  }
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

// fem.path = "arc_length": gravity by arc-length continuation in the load factor lambda (Riks'
// normal-plane method on the displacements alone, the "cylindrical" choice of Crisfield); at a
// fixed SRF, serial only. The unknowns of a path step are the displacement u and lambda;
// equilibrium R(u, lambda) = F_int(u) - lambda F_ext = 0 with one constraint per step. From the
// converged state (u_n, lambda_n):
//   predictor: K_t u_F = F_ext with the consistent tangent K_t of the last converged iterate
//     (elastic at the start), d_lambda_0 = s dl / |u_F|, du_0 = d_lambda_0 u_F, where s = +1 on
//     the first step and s = sign(du_{n-1} . u_F) after: the previous step's direction, which
//     carries the path round a limit point (u_F turns over where det K_t changes sign);
//   corrector: Newton's method on the bordered system, one factorisation and two solves,
//     K du_R = -R,  K du_F = F_ext,  d_lambda = -(du_0 . du_R) / (du_0 . du_F),
//     u += du_R + d_lambda du_F,  lambda += d_lambda,
//   so that every iterate stays on the plane du_0 . (u - u_n - du_0) = 0; converged when
//   |R| <= fem.tolerance lambda |F_ext| within fem.max_iterations solves; stopped early
//   (not converged) when |R| > 10 |F_ext| (diverged).
// Step-size control: dl_0 = |u_F(0)| / fem.load_steps (the first step is the first load step of
// "load_steps"); after a converged step dl *= clamp(sqrt(6 / iterations), 1/2, 2); a step that
// does not converge restarts from u_n with dl / 2, at most 10 times in a row.
// End of the path: when a step would pass lambda = 1 (predicted or converged), lambda = 1 is
// solved by load control from u_n (solve_newton(1), at most min(fem.max_iterations, 30)
// iterations); if that fails, a converged point beyond lambda = 1 stands as the end, a
// predicted one is retried with dl / 2.
// Signals (SolveResult::path_signal): "converged" (lambda = 1 reached); "limit_point", a
// converged path step with d_lambda < 0 (the path turned back below 1, path_limit "turned") or a
// current stiffness parameter (d_lambda / |du|) / (d_lambda_1 / |du_1|) below 1e-3 (the path
// went flat, "flat": a perfectly plastic mechanism without a descending branch), lambda_max the
// largest lambda on it; "iteration_ceiling" (10 halvings of dl in a row did not converge: the
// last resort); "non_finite_residual"; "path_step_ceiling" (500 path steps).
template <class Algebra>
bool StrengthReductionSolver<Algebra>::solve_arc_length() {
  if constexpr (Algebra::distributed) {
    throw std::logic_error("fem.path = \"arc_length\" runs on one MPI rank only");
  } else {
    constexpr int kMaxCuts = 10, kMaxSteps = 500, kFinishIterations = 30;
    constexpr double kDesiredIterations = 6.0, kStiffnessFloor = 1e-3, kDivergence = 10.0;
    result.path = "arc_length";
    // F_ext (condensed): -R at lambda = 1, u = 0, no stress.
    compute_nonlinear_residual(1.0);
    const Vector<double> f_ext = system_rhs;
    reset_trial_state();

    Vector<double> u_f(f_ext.size()), du_r(f_ext.size()), du_f(f_ext.size()), du_0(f_ext.size()),
        du_prev(f_ext.size()), step(f_ext.size());
    SparseDirectUMFPACK tangent;  // factorisation of the tangent of the last converged iterate
    auto factor_and_solve_load = [&](Vector<double>& x) {
      TimerOutput::Scope t(computing_timer, "Solve");
      tangent.initialize(system_matrix);
      x = f_ext;
      tangent.solve(x);
      constraints.distribute(x);
    };
    // predictor tangent at the unstressed state: elastic
    assemble_newton_system(0.0, Tangent::consistent);
    factor_and_solve_load(u_f);
    ++result.iterations;
    double dl = u_f.l2_norm() / scene.fem.load_steps;
    double lambda_n = 0.0;
    int cuts_in_a_row = 0;
    int step_no = 0;
    double first_slope = 1.0;
    auto restart_from_converged = [&]() {
      owned_solution = converged_solution;
      solution = owned_solution;
      reset_trial_state();
    };
    // the end of the path: lambda = 1 by load control from u_n; on success the state is accepted
    auto finish = [&]() {
      restart_from_converged();
      if (!solve_newton(1.0, step_no + 1, step_no + 1, std::min(scene.fem.max_iterations, kFinishIterations))) {
        restart_from_converged();
        return false;
      }
      accept_load_step();
      ++result.load_steps_done;
      result.lambda_converged = 1.0;
      result.lambda_max = 1.0;
      result.path_signal = "converged";
      return true;
    };
    while (true) {
      if (result.path_steps >= kMaxSteps) {
        result.path_signal = "path_step_ceiling";
        return false;
      }
      const double s = result.path_steps == 0 ? 1.0 : (du_prev * u_f >= 0.0 ? 1.0 : -1.0);
      const double d_lambda_0 = s * dl / u_f.l2_norm();
      if (lambda_n + d_lambda_0 >= 1.0) {
        if (finish()) return true;
        dl *= 0.5;
        ++result.path_cuts;
        if (++cuts_in_a_row > kMaxCuts) {
          result.path_signal = "iteration_ceiling";
          return false;
        }
        continue;
      }
      // predictor
      du_0 = u_f;
      du_0 *= d_lambda_0;
      owned_solution = converged_solution;
      owned_solution += du_0;
      solution = owned_solution;
      double lambda = lambda_n + d_lambda_0;
      const double du0_norm2 = du_0 * du_0;
      // corrector
      ++step_no;
      std::vector<std::array<double, 2>>& history = result.newton_history.emplace_back();
      double residual = assemble_newton_system(lambda, Tangent::consistent);
      int it = 0;
      bool converged = residual <= scene.fem.tolerance * std::abs(lambda) * external_force_norm;
      while (!converged && it < scene.fem.max_iterations && std::isfinite(residual) &&
             residual <= kDivergence * external_force_norm) {
        stop_if_cancelled();
        ++it;
        {
          TimerOutput::Scope t(computing_timer, "Solve");
          SparseDirectUMFPACK direct;
          direct.initialize(system_matrix);
          du_r = system_rhs;
          direct.solve(du_r);
          du_f = f_ext;
          direct.solve(du_f);
          constraints.distribute(du_r);
          constraints.distribute(du_f);
        }
        const double denominator = du_0 * du_f;
        if (!(std::abs(denominator) > 1e-14 * std::sqrt(du0_norm2 * (du_f * du_f)))) {
          residual = NAN;  // the load direction is parallel to the constraint plane
          break;
        }
        const double d_lambda = -(du_0 * du_r) / denominator;
        owned_solution += du_r;
        owned_solution.add(d_lambda, du_f);
        solution = owned_solution;
        lambda += d_lambda;
        residual = assemble_newton_system(lambda, Tangent::consistent);
        converged = residual <= scene.fem.tolerance * std::abs(lambda) * external_force_norm;
        const int on_surface = n_apex + n_plastic;
        history.push_back({residual / (std::abs(lambda) * external_force_norm), static_cast<double>(on_surface)});
        if (std::getenv("SLOPE_FEM_DEBUG"))
          pcout << "    arc it " << it << " lambda " << lambda << " |R|/|F| "
                << residual / (std::abs(lambda) * external_force_norm) << " apex " << n_apex << " plastic "
                << n_plastic << "\n";
      }
      result.iterations += it;
      result.final_residual = residual / (std::abs(lambda) * external_force_norm);
      if (options.verbose)
        pcout << "  SRF " << std::fixed << std::setprecision(4) << srf << " path step " << result.path_steps + 1
              << " (lambda " << lambda_n << " -> " << lambda << ", dl " << std::scientific << std::setprecision(3)
              << dl << "): " << (converged ? "converged" : "NOT converged") << " in " << it
              << " iterations, |R|/|F| = " << std::setprecision(2) << result.final_residual << std::defaultfloat
              << std::endl;
      if (!converged) {
        const bool finite = std::isfinite(residual);
        if (residual > kDivergence * external_force_norm) ++result.path_divergences;
        restart_from_converged();
        dl *= 0.5;
        ++result.path_cuts;
        if (++cuts_in_a_row > kMaxCuts) {
          result.path_signal = finite ? "iteration_ceiling" : "non_finite_residual";
          if (!finite) result.final_residual = NAN;
          return false;
        }
        continue;
      }
      if (lambda >= 1.0) {  // the path passed lambda = 1 within this step
        step = owned_solution;  // the converged point beyond lambda = 1
        const double lambda_beyond = lambda;
        if (finish()) return true;
        // lambda = 1 by load control did not converge: the converged point beyond it stands
        owned_solution = step;
        solution = owned_solution;
        assemble_newton_system(lambda_beyond, Tangent::consistent);  // its trial states
        accept_load_step();
        ++result.path_steps;
        result.lambda_converged = lambda_beyond;
        result.lambda_max = std::max(result.lambda_max, lambda_beyond);
        result.path_signal = "converged";
        return true;
      }
      // a converged path step: accept it
      cuts_in_a_row = 0;
      step = owned_solution;
      step -= converged_solution;
      du_prev = step;
      accept_load_step();
      ++result.path_steps;
      const double d_lambda_step = lambda - lambda_n;
      lambda_n = lambda;
      result.lambda_converged = lambda;
      result.lambda_max = std::max(result.lambda_max, lambda);
      if (d_lambda_step < 0.0) {  // the path turned back: a limit point below lambda = 1
        result.path_signal = "limit_point";
        result.path_limit = "turned";
        return false;
      }
      // current stiffness parameter (Bergan): d lambda / |du| against that of the first step
      const double slope = d_lambda_step / du_prev.l2_norm();
      if (result.path_steps == 1) first_slope = slope;
      result.path_stiffness = slope / first_slope;
      if (result.path_stiffness < kStiffnessFloor) {  // the path has gone flat: a limit point
        result.path_signal = "limit_point";
        result.path_limit = "flat";
        return false;
      }
      dl *= std::clamp(std::sqrt(kDesiredIterations / std::max(it, 1)), 0.5, 2.0);
      // tangent of the converged iterate (system_matrix of the last assembly) for the next predictor
      factor_and_solve_load(u_f);
      ++result.iterations;
    }
  }
}

// Explicit instantiations, for both algebras, of the members that run() (setup.cc) calls.
template void StrengthReductionSolver<SerialAlgebra>::compute_external_force_norm();
template bool StrengthReductionSolver<SerialAlgebra>::solve_load_steps();
template bool StrengthReductionSolver<SerialAlgebra>::solve_arc_length();
template void StrengthReductionSolver<DistributedAlgebra>::compute_external_force_norm();
template bool StrengthReductionSolver<DistributedAlgebra>::solve_load_steps();
template bool StrengthReductionSolver<DistributedAlgebra>::solve_arc_length();

}  // namespace slope::fem
