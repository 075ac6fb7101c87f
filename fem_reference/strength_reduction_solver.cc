// The deal.II program of the FEM reference: a plane-strain elastoplastic solve of a scene under
// its own weight at one strength reduction factor.
//
// This file owns everything that touches deal.II: the triangulation built from the structured
// mesh (mesh.h), the degrees of freedom, the Newton iterations and the output. The material law
// at a Gauss point is constitutive.h; the strength-reduction plan is strength_reduction.cc.
//
// Problem (small strain, quasi-static, tension positive): find u with u = 0 on fixed walls and
// u . n = 0 on free-slip walls such that for all admissible v
//     R(u; v) = int_Omega eps(v) : sigma(u) dx - lambda int_Omega v . rho g dx = 0,
// where sigma(u) comes from the Drucker-Prager return mapping of the strain increment since the
// last converged load step, and lambda = 1/N, 2/N, ..., 1 over N load steps.
// Newton's method: K du = -R with the consistent tangent K = int eps(v) : C : eps(du) dx,
// followed by a backtracking line search on |R|.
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
#include "constitutive.h"
#include "fem_solver.h"
#include "mesh.h"
#include "strength.h"

#include <deal.II/base/function.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/sparse_direct.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/vector.h>
#include <deal.II/numerics/data_out.h>
#include <deal.II/numerics/vector_tools.h>

#include <chrono>
#include <cstdlib>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>

namespace slope::fem {

using namespace dealii;

namespace {

Mandel to_mandel(const SymmetricTensor<2, 2>& e) { return {e[0][0], e[1][1], 0.0, sqrt2 * e[0][1]}; }

// Accumulated state at one Gauss point.
struct PointState {
  Mandel stress{};
  double eps_p = 0.0;
};

class StrengthReductionSolver {
public:
  StrengthReductionSolver(const Scene& scene, double srf, const SolveOptions& options);
  SolveResult run();

private:
  void make_grid();
  void setup_system();
  // Assembles -R (into system_rhs) and, if asked, K; returns |R| and updates trial_state.
  double assemble_system(bool with_matrix, double load_factor, bool use_elastic = false);
  bool solve_newton(double load_factor, int step, int n_steps);
  void output_results() const;
  void evaluate_column_errors();
  void extract_failure_surface();
  Tensor<1, 2> feature_displacement() const;

  const Scene& scene;
  const double srf;
  const SolveOptions options;
  const Elasticity elasticity;
  DruckerPrager dp;
  const bool plastic;
  Tensor<1, 2> body_force;  // rho g, N/m^3

  Triangulation<2> triangulation;
  const FESystem<2> fe;
  DoFHandler<2> dof_handler;
  const QGauss<2> quadrature;
  AffineConstraints<double> constraints;
  SparsityPattern sparsity_pattern;
  SparseMatrix<double> system_matrix;
  Vector<double> solution, converged_solution, newton_update, system_rhs;
  std::vector<PointState> converged_state, trial_state;
  double external_force_norm = 0.0;
  int n_apex = 0, n_plastic = 0;     // return types in the last assembly
  int initial_stiffness_steps = 0;   // fall-back iterations taken  // |F_ext| at full gravity (after condensation)
  SolveResult result;
};

StrengthReductionSolver::StrengthReductionSolver(const Scene& scene_, double srf_,
                                                 const SolveOptions& options_)
    : scene(scene_),
      srf(srf_),
      options(options_),
      elasticity(Elasticity::from_young_poisson(scene_.material.youngs_modulus,
                                                scene_.material.poisson_ratio,
                                                scene_.plane == PlaneMode::stress)),
      plastic(scene_.material.model == MaterialModel::drucker_prager),
      fe(FE_Q<2>(scene_.fem.degree), 2),
      dof_handler(triangulation),
      quadrature(scene_.fem.integration == FemIntegration::full ? scene_.fem.degree + 1 : scene_.fem.degree) {
  const DruckerPragerConstants k = drucker_prager_constants(scene.material, srf);
  dp = {k.alpha_phi, k.k_c, k.alpha_psi};
  for (int d = 0; d < 2; ++d) body_force[d] = scene.material.density * scene.gravity[d];
  result.srf = srf;
}

// The structured mesh of mesh.h as a deal.II triangulation; boundary id 1 + w on the faces of
// wall w, 0 (traction free) elsewhere, crack faces included.
void StrengthReductionSolver::make_grid() {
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
    std::cout << "mesh: " << triangulation.n_active_cells() << " cells (" << mesh.columns << " x "
              << mesh.rows << " grid, h = " << mesh.element_size << " m, " << mesh.removed_cells
              << " cut out for cracks, " << mesh.aligned_cracks << " crack(s) aligned)\n";
}

void StrengthReductionSolver::setup_system() {
  dof_handler.distribute_dofs(fe);
  constraints.clear();

  // Serendipity constraint of the centre node (degree 2): in FE_Q(2), base shape functions
  // 0-3 sit at the vertices, 4-7 on the lines, 8 at the centre.
  if (scene.fem.degree == 2) {
    std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
    for (const auto& cell : dof_handler.active_cell_iterators()) {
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
  // Walls: fixed -> both components zero; free slip on a horizontal/vertical wall -> the
  // normal component zero.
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

  DynamicSparsityPattern dsp(dof_handler.n_dofs());
  DoFTools::make_sparsity_pattern(dof_handler, dsp, constraints, false);
  sparsity_pattern.copy_from(dsp);
  system_matrix.reinit(sparsity_pattern);
  solution.reinit(dof_handler.n_dofs());
  converged_solution.reinit(dof_handler.n_dofs());
  newton_update.reinit(dof_handler.n_dofs());
  system_rhs.reinit(dof_handler.n_dofs());
  const size_t n_points = triangulation.n_active_cells() * quadrature.size();
  converged_state.assign(n_points, PointState{});
  trial_state = converged_state;
  result.n_cells = triangulation.n_active_cells();
  result.n_dofs = dof_handler.n_dofs();
  if (options.verbose)
    std::cout << "dofs: " << dof_handler.n_dofs() << " (" << constraints.n_constraints()
              << " constrained)\n";
}

// -R(u) = lambda F_ext - F_int(u) and, if asked, K = dF_int/du, both condensed.
double StrengthReductionSolver::assemble_system(bool with_matrix, double load_factor, bool use_elastic) {
  FEValues<2> fe_values(fe, quadrature,
                        update_values | update_gradients | update_quadrature_points | update_JxW_values);
  const unsigned int dpc = fe.n_dofs_per_cell(), nq = quadrature.size();
  FullMatrix<double> cell_matrix(dpc, dpc);
  Vector<double> cell_rhs(dpc);
  std::vector<types::global_dof_index> dofs(dpc);
  std::vector<SymmetricTensor<2, 2>> eps_now(nq), eps_old(nq);
  std::vector<Mandel> B(dpc), CB(dpc);
  const FEValuesExtractors::Vector displacement(0);
  const MandelMatrix D = slope::fem::elastic_tangent(elasticity);

  if (with_matrix) system_matrix = 0;
  system_rhs = 0;
  n_apex = n_plastic = 0;
  for (const auto& cell : dof_handler.active_cell_iterators()) {
    fe_values.reinit(cell);
    cell->get_dof_indices(dofs);
    fe_values[displacement].get_function_symmetric_gradients(solution, eps_now);
    fe_values[displacement].get_function_symmetric_gradients(converged_solution, eps_old);
    cell_matrix = 0;
    cell_rhs = 0;
    for (unsigned int q = 0; q < nq; ++q) {
      const size_t idx = cell->active_cell_index() * nq + q;
      const ConstitutiveResult r =
          update_stress(elasticity, dp, plastic, converged_state[idx].stress,
                        to_mandel(eps_now[q] - eps_old[q]));
      trial_state[idx] = {r.stress, converged_state[idx].eps_p + r.delta_eps_p};
      n_apex += r.type == ReturnType::apex;
      n_plastic += r.type == ReturnType::smooth_cone;
      const double JxW = fe_values.JxW(q);
      for (unsigned int i = 0; i < dpc; ++i) B[i] = to_mandel(fe_values[displacement].symmetric_gradient(i, q));
      for (unsigned int i = 0; i < dpc; ++i) {
        cell_rhs(i) += (load_factor * (fe_values[displacement].value(i, q) * body_force) -
                        dot(B[i], r.stress)) * JxW;
      }
      if (with_matrix) {
        for (unsigned int j = 0; j < dpc; ++j) CB[j] = mat_vec(use_elastic ? D : r.tangent, B[j]);
        for (unsigned int i = 0; i < dpc; ++i)
          for (unsigned int j = 0; j < dpc; ++j) cell_matrix(i, j) += dot(B[i], CB[j]) * JxW;
      }
    }
    if (with_matrix)
      constraints.distribute_local_to_global(cell_matrix, cell_rhs, dofs, system_matrix, system_rhs);
    else
      constraints.distribute_local_to_global(cell_rhs, dofs, system_rhs);
  }
  return system_rhs.l2_norm();
}

// Newton iterations for one load step lambda; true when |R| <= tol lambda |F_ext| within
// fem.max_iterations linear solves.
bool StrengthReductionSolver::solve_newton(double load_factor, int step, int n_steps) {
  const double target = scene.fem.tolerance * load_factor * external_force_norm;
  SparseDirectUMFPACK direct;
  double residual = assemble_system(true, load_factor);
  int it = 0;
  bool converged = residual <= target;
  while (!converged && it < scene.fem.max_iterations && std::isfinite(residual)) {
    ++it;
    newton_update = system_rhs;
    direct.initialize(system_matrix);
    direct.solve(newton_update);
    constraints.distribute(newton_update);

    // Backtracking line search on |R|: the first step length that reduces it.
    const Vector<double> start = solution;
    double step_length = 0.0;
    for (double a = 1.0; a > 1.0 / 64; a *= 0.5) {
      solution = start;
      solution.add(a, newton_update);
      if (assemble_system(false, load_factor) < (1.0 - 1e-4 * a) * residual) {
        step_length = a;
        break;
      }
    }
    if (step_length == 0.0) {
      // The consistent-tangent direction does not reduce |R| (elastic/plastic switching near
      // the limit state): take one full initial-stiffness step instead, du = D_el^-1 (-R),
      // the iteration Griffiths & Lane's scheme is built on.
      solution = start;
      assemble_system(true, load_factor, true);
      newton_update = system_rhs;
      direct.initialize(system_matrix);
      direct.solve(newton_update);
      constraints.distribute(newton_update);
      solution.add(1.0, newton_update);
      ++initial_stiffness_steps;
    }
    residual = assemble_system(true, load_factor);
    converged = residual <= target;
    if (std::getenv("SLOPE_FEM_DEBUG"))  // diagnostics: one line per iteration
      std::cout << "    it " << it << " step " << step_length << " |R|/|F| " << residual / (load_factor * external_force_norm)
                << " apex " << n_apex << " plastic " << n_plastic << "\n";
  }
  result.iterations += it;
  result.final_residual = residual / (load_factor * external_force_norm);
  if (options.verbose)
    std::cout << "  SRF " << std::fixed << std::setprecision(4) << srf << " load step " << step << "/"
              << n_steps << ": " << (converged ? "converged" : "NOT converged") << " in " << it
              << " iterations, |R|/|F| = " << std::scientific << std::setprecision(2)
              << result.final_residual << std::defaultfloat << std::endl;
  return converged;
}

Tensor<1, 2> StrengthReductionSolver::feature_displacement() const {
  const Point<2> p(scene.feature_point[0], scene.feature_point[1]);
  Vector<double> value(2);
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

// Relative L2 errors at the Gauss points against sigma_yy = rho g_y (y_top - y),
// sigma_xx = K0 sigma_yy.
void StrengthReductionSolver::evaluate_column_errors() {
  FEValues<2> fe_values(fe, quadrature, update_quadrature_points | update_JxW_values);
  double ymax = -INFINITY;
  for (const Vec2& p : scene.polygon) ymax = std::max(ymax, p[1]);
  const double nu = scene.material.poisson_ratio;
  const double k0 = scene.plane == PlaneMode::strain ? nu / (1.0 - nu) : nu;
  double eyy = 0, nyy = 0, exx = 0, nxx = 0;
  for (const auto& cell : dof_handler.active_cell_iterators()) {
    fe_values.reinit(cell);
    for (unsigned int q = 0; q < quadrature.size(); ++q) {
      const Mandel& s = trial_state[cell->active_cell_index() * quadrature.size() + q].stress;
      const double syy = scene.material.density * scene.gravity[1] * (ymax - fe_values.quadrature_point(q)[1]);
      const double sxx = k0 * syy;
      const double w = fe_values.JxW(q);
      eyy += w * (s[1] - syy) * (s[1] - syy);
      nyy += w * syy * syy;
      exx += w * (s[0] - sxx) * (s[0] - sxx);
      nxx += w * sxx * sxx;
    }
  }
  result.column.evaluated = true;
  result.column.k0 = k0;
  result.column.sigma_yy_rel_l2 = std::sqrt(eyy / nyy);
  result.column.sigma_xx_rel_l2 = std::sqrt(exx / nxx);
}

// Centre line of the plastic-strain band: Gauss points binned by x (bins of one element size);
// in each bin whose peak exceeds 10% of the global peak, the eps_p-weighted mean position of
// the points above half the bin's peak.
void StrengthReductionSolver::extract_failure_surface() {
  FEValues<2> fe_values(fe, quadrature, update_quadrature_points);
  struct Sample { Point<2> x; double e; };
  std::vector<Sample> samples;
  double peak = 0, xmin = INFINITY, xmax = -INFINITY;
  for (const auto& cell : dof_handler.active_cell_iterators()) {
    fe_values.reinit(cell);
    for (unsigned int q = 0; q < quadrature.size(); ++q) {
      const Sample s{fe_values.quadrature_point(q),
                     trial_state[cell->active_cell_index() * quadrature.size() + q].eps_p};
      samples.push_back(s);
      peak = std::max(peak, s.e);
      xmin = std::min(xmin, s.x[0]);
      xmax = std::max(xmax, s.x[0]);
    }
  }
  result.failure_surface.clear();
  if (!(peak > 0)) return;
  const double h = result.element_size;
  const int nbins = std::max(1, static_cast<int>(std::ceil((xmax - xmin) / h)));
  std::vector<double> bin_peak(nbins, 0.0);
  auto bin_of = [&](double x) { return std::min(nbins - 1, static_cast<int>((x - xmin) / h)); };
  for (const Sample& s : samples) bin_peak[bin_of(s.x[0])] = std::max(bin_peak[bin_of(s.x[0])], s.e);
  std::vector<double> wx(nbins, 0), wy(nbins, 0), ww(nbins, 0);
  for (const Sample& s : samples) {
    const int b = bin_of(s.x[0]);
    if (bin_peak[b] < 0.1 * peak || s.e < 0.5 * bin_peak[b]) continue;
    wx[b] += s.e * s.x[0];
    wy[b] += s.e * s.x[1];
    ww[b] += s.e;
  }
  for (int b = 0; b < nbins; ++b)
    if (ww[b] > 0) result.failure_surface.push_back({wx[b] / ww[b], wy[b] / ww[b]});
}

void StrengthReductionSolver::output_results() const {
  DataOut<2> data_out;
  data_out.attach_dof_handler(dof_handler);
  const std::vector<std::string> names(2, "displacement");
  const std::vector<DataComponentInterpretation::DataComponentInterpretation> interpretation(
      2, DataComponentInterpretation::component_is_part_of_vector);
  data_out.add_data_vector(solution, names, DataOut<2>::type_dof_data, interpretation);

  // Cell means of the Gauss-point fields.
  const unsigned int nq = quadrature.size();
  const std::vector<std::string> fields{"eps_p", "sigma_xx", "sigma_yy", "sigma_zz", "sigma_xy", "sqrt_J2", "yield_f"};
  std::vector<Vector<double>> data(fields.size(), Vector<double>(triangulation.n_active_cells()));
  for (const auto& cell : triangulation.active_cell_iterators()) {
    const unsigned int c = cell->active_cell_index();
    for (unsigned int q = 0; q < nq; ++q) {
      const PointState& s = trial_state[c * nq + q];
      const double v[] = {s.eps_p, s.stress[0], s.stress[1], s.stress[2], s.stress[3] / sqrt2,
                          std::sqrt(j2(s.stress)), yield_function(dp, s.stress)};
      for (size_t f = 0; f < fields.size(); ++f) data[f][c] += v[f] / nq;
    }
  }
  for (size_t f = 0; f < fields.size(); ++f)
    data_out.add_data_vector(data[f], fields[f], DataOut<2>::type_cell_data);
  data_out.build_patches(scene.fem.degree);
  std::ofstream out(options.vtu_path);
  data_out.write_vtu(out);
}

SolveResult StrengthReductionSolver::run() {
  const auto t0 = std::chrono::steady_clock::now();
  make_grid();
  setup_system();
  // |F_ext|: the condensed body-force vector at full gravity, with zero stress.
  assemble_system(false, 1.0);
  external_force_norm = system_rhs.l2_norm();
  trial_state = converged_state;

  const int n_steps = scene.fem.load_steps;
  bool ok = true;
  for (int step = 1; step <= n_steps && ok; ++step) {
    const double lambda = static_cast<double>(step) / n_steps;
    ok = solve_newton(lambda, step, n_steps);
    if (ok) {
      converged_solution = solution;
      converged_state = trial_state;
      ++result.load_steps_done;
    }
  }
  result.converged = ok;

  const Tensor<1, 2> u = feature_displacement();
  result.feature_displacement = {u[0], u[1]};
  result.feature_displacement_norm = u.norm();
  for (const PointState& s : trial_state) {
    result.max_plastic_strain = std::max(result.max_plastic_strain, s.eps_p);
    result.plastic_points += s.eps_p > 0 ? 1 : 0;
  }
  if (scene.verification == VerificationCase::gravity_column) evaluate_column_errors();
  if (options.failure_surface) extract_failure_surface();
  if (!options.vtu_path.empty()) output_results();
  result.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace

SolveResult solve_at_srf(const Scene& scene, double srf, const SolveOptions& options) {
  StrengthReductionSolver solver(scene, srf, options);
  return solver.run();
}

}  // namespace slope::fem
