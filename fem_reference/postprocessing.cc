// The post-processing of the deal.II program of the FEM reference (strength_reduction_solver.h).
//
// This file owns the figures of the result that come from the final iterate (the feature-point
// displacement, the peak plastic strain and the plastic points, the gravity-column errors, the
// failure surface) and the solution file (.vtu; N ranks: .pvtu and one .vtu per rank).
#include "strength_reduction_solver.h"
#include "atomic_file.h"
#include "reference_solutions.h"

#include <deal.II/base/quadrature.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/numerics/data_out.h>
#include <deal.II/numerics/vector_tools_point_value.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace slope::fem {

using namespace dealii;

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

namespace {

// The exact layered gravity column of a scene: the pieces of the vertical line through the
// middle of the polygon's bounding box, from the top down, each with the material of
// Scene::material_at (its changes found by bisection between 4096 samples, to round-off), and
// the weight above a height, sum rho_i |g| t_i over the pieces above it.
struct LayeredColumn {
  std::vector<double> y;        // piece k from y[k] down to y[k + 1]; y[0] the top
  std::vector<double> density;  // of piece k
  double g = 0.0;

  LayeredColumn() = default;
  explicit LayeredColumn(const Scene& scene) : g(std::hypot(scene.gravity[0], scene.gravity[1])) {
    const BoundingBox box = bounding_box(scene.polygon);
    const double x = 0.5 * (box.xmin + box.xmax);
    auto material = [&](double yy) { return scene.material_at({x, yy}); };
    const int n = 4096;
    auto sample = [&](int k) { return box.ymax - (k + 0.5) * (box.ymax - box.ymin) / n; };
    y.push_back(box.ymax);
    int current = material(sample(0));
    for (int k = 1; k < n; ++k) {
      const int next = material(sample(k));
      if (next == current) continue;
      double above = sample(k - 1), below = sample(k);
      for (int it = 0; it < 200 && above - below > 0; ++it) {
        const double mid = 0.5 * (above + below);
        if (mid <= below || mid >= above) break;
        (material(mid) == current ? above : below) = mid;
      }
      y.push_back(below);
      density.push_back(scene.materials[current].density);
      current = next;
    }
    y.push_back(box.ymin);
    density.push_back(scene.materials[current].density);
  }
  // The weight of the column above height yq, per unit area.
  double weight_above(double yq) const {
    double w = 0.0;
    for (size_t k = 0; k < density.size(); ++k) {
      const double hi = y[k], lo = std::max(y[k + 1], yq);
      if (hi > lo) w += density[k] * g * (hi - lo);
    }
    return w;
  }
};

}  // namespace

// Relative L2 errors of the Gauss-point stresses against the exact gravity column
// (slope::exact::GravityColumn: sigma_yy = -gamma (y_top - y), sigma_xx = K0 sigma_yy), with
// the integrals evaluated by the same quadrature:
//     e_yy = sqrt( sum_q (sigma_yy,q - sigma_yy(y_q))^2 JxW_q / sum_q sigma_yy(y_q)^2 JxW_q ),
// and e_xx alike. Small strain: y_q is the Gauss point of the undeformed mesh. A layered scene:
// the exact layered column (LayeredColumn: sigma_yy = -(weight above y_q), sigma_xx = K0 of the
// point's material times sigma_yy), exact for horizontal layers between roller sides; a cell an
// interface cuts weighs its points by their own materials, an O(h) error of the column's weight
// (at most |rho_1 - rho_2| |g| h per interface). Also the vertical stress at the base
// (ColumnErrors::base_sigma_yy).
template <class Algebra>
void StrengthReductionSolver<Algebra>::compute_column_errors() {
  const exact::GravityColumn column(scene);
  const LayeredColumn layers = layered ? LayeredColumn(scene) : LayeredColumn{};
  std::vector<double> k0s;
  for (const Material& m : scene.materials) k0s.push_back(exact::k0(m.poisson_ratio, scene.plane));
  const double g = std::hypot(scene.gravity[0], scene.gravity[1]);
  FEValues<2> fe_values(fe, quadrature, update_quadrature_points | update_JxW_values);
  double eyy = 0, nyy = 0, exx = 0, nxx = 0, base = 0, base_w = 0;
  const double tol = 1e-9 * scene.height();
  for (const auto& cell : dof_handler.active_cell_iterators()) {
    if (!cell->is_locally_owned()) continue;
    fe_values.reinit(cell);
    bool on_base = false;
    for (const unsigned int f : cell->face_indices())
      on_base |= cell->face(f)->at_boundary() && std::abs(cell->face(f)->center()[1] - column.base) <= tol &&
                 std::abs(cell->face(f)->vertex(0)[1] - cell->face(f)->vertex(1)[1]) <= tol;
    const std::vector<std::shared_ptr<const PointHistory>> history = std::as_const(quadrature_point_history).get_data(cell);
    for (unsigned int q = 0; q < quadrature.size(); ++q) {
      const Mandel& s = history[q]->stress;
      const double yq = fe_values.quadrature_point(q)[1];
      exact::Stress ref = column.stress(yq);
      if (layered) {
        ref.yy = -layers.weight_above(yq);
        ref.xx = k0s[history[q]->material] * ref.yy;
      }
      const double w = fe_values.JxW(q);
      eyy += w * (s[1] - ref.yy) * (s[1] - ref.yy);
      nyy += w * ref.yy * ref.yy;
      exx += w * (s[0] - ref.xx) * (s[0] - ref.xx);
      nxx += w * ref.xx * ref.xx;
      if (on_base) {
        const double rho = layered ? scene.materials[history[q]->material].density : scene.material.density;
        base += w * (s[1] - rho * g * (yq - column.base));
        base_w += w;
      }
    }
  }
  std::vector<double> sums{eyy, nyy, exx, nxx, base, base_w};
  all_reduce(sums, MPI_SUM, mpi_communicator);
  eyy = sums[0], nyy = sums[1], exx = sums[2], nxx = sums[3];
  result.column.evaluated = true;
  result.column.k0 = column.k0;
  result.column.sigma_yy_rel_l2 = std::sqrt(eyy / nyy);
  result.column.sigma_xx_rel_l2 = std::sqrt(exx / nxx);
  result.column.base_sigma_yy = sums[5] > 0 ? sums[4] / sums[5] : NAN;
  result.column.base_sigma_yy_exact =
      layered ? -layers.weight_above(column.base) : column.stress(column.base).yy;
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
// the stress components, sqrt(J2) and the yield function f at this SRF (each point's own
// material's), and in a layered scene the points' material index. N ranks: each rank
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
  // Layered scenes: the cell mean of the points' material indices (an integer where the cell
  // lies in one region, between two where an interface cuts it).
  Vector<double> material_mean(layered ? triangulation.n_active_cells() : 0);
  for (const auto& cell : triangulation.active_cell_iterators()) {
    if (!cell->is_locally_owned()) continue;
    const unsigned int c = cell->active_cell_index();
    const std::vector<std::shared_ptr<const PointHistory>> history = std::as_const(quadrature_point_history).get_data(cell);
    for (unsigned int q = 0; q < nq; ++q) {
      const PointHistory& s = *history[q];
      const double v[] = {s.eps_p, s.stress[0], s.stress[1], s.stress[2], s.stress[3] / sqrt2,
                          std::sqrt(j2(s.stress)), yield_function(materials[s.material].dp, s.stress)};
      for (size_t f = 0; f < fields.size(); ++f) data[f][c] += v[f] / nq;
      if (layered) material_mean[c] += static_cast<double>(s.material) / nq;
    }
  }
  for (size_t f = 0; f < fields.size(); ++f)
    data_out.add_data_vector(data[f], fields[f], DataOut<2>::type_cell_data);
  if (layered) data_out.add_data_vector(material_mean, "material", DataOut<2>::type_cell_data);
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

// Explicit instantiations, for both algebras, of the members that run() (setup.cc) calls.
template void StrengthReductionSolver<SerialAlgebra>::postprocess();
template void StrengthReductionSolver<SerialAlgebra>::output_results();
template void StrengthReductionSolver<DistributedAlgebra>::postprocess();
template void StrengthReductionSolver<DistributedAlgebra>::output_results();

}  // namespace slope::fem
