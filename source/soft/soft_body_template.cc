#include <softpack/soft/soft_body_template.h>

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/base/tensor.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/manifold.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/affine_constraints.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace softpack
{
  using namespace dealii;

  SoftBodyTemplate::SoftBodyTemplate(const unsigned int refinements, const unsigned int degree,
                                     const unsigned int boundary_refinements, const unsigned int contact_face_points)
  {
    Triangulation<2> tria;
    GridGenerator::hyper_ball(tria, Point<2>(), 1.0);
    tria.refine_global(refinements);
    if (boundary_refinements > 0)
      {
        // Faces inside the disc become straight from here on (only the boundary stays curved), so
        // a hanging node, placed by its cut cell at the middle of the coarse face, is where the
        // coarse cell's own interpolation puts it: the reference state is exactly unstrained.
        tria.set_all_manifold_ids(numbers::flat_manifold_id);
        tria.set_all_manifold_ids_on_boundary(0);
        for (unsigned int k = 0; k < boundary_refinements; ++k)
          {
            for (const auto &cell : tria.active_cell_iterators())
              for (const unsigned int f : cell->face_indices())
                if (cell->face(f)->at_boundary())
                  // Faces 0 and 1 are normal to the cell's x direction: cut along y to halve them.
                  cell->set_refine_flag(f < 2 ? RefinementCase<2>::cut_y : RefinementCase<2>::cut_x);
            tria.execute_coarsening_and_refinement();
          }
      }

    const FE_Q<2>     fe(degree);
    const MappingQ<2> mapping(degree);
    DoFHandler<2>     dofs(tria);
    dofs.distribute_dofs(fe);
    n_cells_ = tria.n_active_cells();
    n_shape  = fe.n_dofs_per_cell();

    // Free nodes first (in deal.II's order), then the hanging ones.
    AffineConstraints<double> hanging;
    DoFTools::make_hanging_node_constraints(dofs, hanging);
    hanging.close();
    const std::size_t         n_dofs = dofs.n_dofs();
    std::vector<unsigned int> node_of(n_dofs);
    std::vector<types::global_dof_index> hanging_dofs;
    unsigned int              n_free = 0;
    for (types::global_dof_index d = 0; d < n_dofs; ++d)
      if (hanging.is_constrained(d))
        hanging_dofs.push_back(d);
      else
        node_of[d] = n_free++;
    for (std::size_t h = 0; h < hanging_dofs.size(); ++h)
      {
        node_of[hanging_dofs[h]] = n_free + h;
        for (const auto &[master, weight] : *hanging.get_constraint_entries(hanging_dofs[h]))
          {
            hanging_master.push_back(node_of[master]); // masters are free: the constraints are closed
            hanging_weight.push_back(weight);
          }
        hanging_start.push_back(hanging_master.size());
      }

    std::vector<Point<2>> support(n_dofs);
    DoFTools::map_dofs_to_support_points(mapping, dofs, support);
    reference_x.resize(n_free);
    reference_y.resize(n_free);
    for (std::size_t d = 0; d < n_dofs; ++d)
      if (node_of[d] < n_free)
        {
          reference_x[node_of[d]] = support[d][0];
          reference_y[node_of[d]] = support[d][1];
        }
    // The interpolation puts every hanging node where its cells' mapping has it.
    std::vector<double> expanded_x(n_dofs), expanded_y(n_dofs);
    expand(reference_x.data(), reference_y.data(), expanded_x.data(), expanded_y.data());
    for (std::size_t h = 0; h < hanging_dofs.size(); ++h)
      if (std::hypot(expanded_x[n_free + h] - support[hanging_dofs[h]][0],
                     expanded_y[n_free + h] - support[hanging_dofs[h]][1]) > 1e-12)
        throw std::logic_error("SoftBodyTemplate: a hanging node is off its coarse face");

    std::vector<double> expanded_mass(n_dofs, 0.0);
    cell_nodes.resize(n_cells_ * n_shape);
        min_node_distance = 2.0;
    auto fill_rule = [&](Rule &rule, const unsigned int n_1d, const bool lump) {
      const QGauss<2> q(n_1d);
      FEValues<2>     fe_values(mapping, fe, q, update_values | update_gradients | update_JxW_values);
      rule.n_points = q.size();
      rule.weight.resize(n_cells_ * q.size());
      rule.grad_x.resize(n_cells_ * q.size() * n_shape);
      rule.grad_y.resize(n_cells_ * q.size() * n_shape);
      std::vector<types::global_dof_index> local(n_shape);
      std::size_t                          c = 0;
      for (const auto &cell : dofs.active_cell_iterators())
        {
          fe_values.reinit(cell);
          cell->get_dof_indices(local);
          for (unsigned int a = 0; a < n_shape; ++a)
            cell_nodes[c * n_shape + a] = node_of[local[a]];
          for (unsigned int p = 0; p < q.size(); ++p)
            {
              const std::size_t cq = c * q.size() + p;
              rule.weight[cq]      = fe_values.JxW(p);
              for (unsigned int a = 0; a < n_shape; ++a)
                {
                  rule.grad_x[cq * n_shape + a] = fe_values.shape_grad(a, p)[0];
                  rule.grad_y[cq * n_shape + a] = fe_values.shape_grad(a, p)[1];
                  if (lump)
                    expanded_mass[local[a]] += fe_values.shape_value(a, p) * fe_values.JxW(p);
                }
            }
          if (lump)
            for (unsigned int a = 0; a < n_shape; ++a)
              for (unsigned int b = a + 1; b < n_shape; ++b)
                min_node_distance = std::min(min_node_distance, support[local[a]].distance(support[local[b]]));
          ++c;
        }
    };
    fill_rule(full, degree + 1, true);
    fill_rule(reduced, degree, false);
    // Lumped mass of the condensed system: the row sums of Cᵀ M C are Cᵀ (row sums of M), since
    // a hanging node's weights sum to one.
    lumped_mass.assign(n_free, 0.0);
    for (std::size_t d = 0; d < n_dofs; ++d)
      for_each_master(node_of[d], [&](const unsigned int k, const double w) { lumped_mass[k] += w * expanded_mass[d]; });

    // Boundary faces with their quadrature data: the rule of the wall penalty and the perimeter
    // (degree + 2 Gauss points), and the contact rule if one was asked for.
    boundary_node_length.assign(n_nodes(), 0.0);
    auto fill_faces = [&](const unsigned int n_points, BoundaryFaces &bf, const bool node_lengths) {
      const QGauss<1> q_face(n_points);
      FEFaceValues<2> face_values(mapping, fe, q_face,
                                  update_values | update_gradients | update_JxW_values | update_normal_vectors);
      bf.n_points       = q_face.size();
      bf.nodes_per_face = fe.n_dofs_per_face();
      auto on_boundary_node = [&](const types::global_dof_index d) {
        if (node_of[d] >= n_free)
          throw std::logic_error("SoftBodyTemplate: a hanging node on the boundary");
        return node_of[d];
      };
      std::vector<types::global_dof_index> local(n_shape);
      for (const auto &cell : dofs.active_cell_iterators())
        for (const unsigned int face : cell->face_indices())
          if (cell->face(face)->at_boundary())
            {
              face_values.reinit(cell, face);
              cell->get_dof_indices(local);
              for (unsigned int a = 0; a < bf.nodes_per_face; ++a)
                bf.nodes.push_back(on_boundary_node(local[fe.face_to_cell_index(a, face)]));
              for (unsigned int q = 0; q < bf.n_points; ++q)
                {
                  const Tensor<1, 2> n = face_values.normal_vector(q);
                  const Tensor<1, 2> t({-n[1], n[0]}); // anticlockwise along the boundary
                  bf.weight.push_back(face_values.JxW(q));
                  for (unsigned int a = 0; a < bf.nodes_per_face; ++a)
                    {
                      const unsigned int i = fe.face_to_cell_index(a, face);
                      bf.value.push_back(face_values.shape_value(i, q));
                      bf.derivative.push_back(face_values.shape_grad(i, q) * t);
                      if (node_lengths)
                        boundary_node_length[on_boundary_node(local[i])] +=
                          face_values.shape_value(i, q) * face_values.JxW(q);
                    }
                }
              ++bf.n_faces;
            }
      for (std::size_t fq = 0; fq < std::size_t(bf.n_faces) * bf.n_points; ++fq)
        {
          double s = 0;
          for (unsigned int a = 1; a < bf.nodes_per_face; ++a)
            s += std::abs(bf.value[fq * bf.nodes_per_face + a]);
          bf.reach = std::max(bf.reach, s);
        }
    };
    fill_faces(degree + 2, boundary_faces, true);
    if (contact_face_points > 0)
      fill_faces(contact_face_points, contact_faces, false);

    // Boundary nodes, anticlockwise, and their tributary lengths.
    const IndexSet on_boundary = DoFTools::extract_boundary_dofs(dofs);
    for (const auto k : on_boundary)
      boundary_nodes.push_back(node_of[k]);
    std::sort(boundary_nodes.begin(), boundary_nodes.end(), [&](unsigned int a, unsigned int b) {
      return std::atan2(reference_y[a], reference_x[a]) < std::atan2(reference_y[b], reference_x[b]);
    });
    const std::size_t nb = boundary_nodes.size();
    boundary_tributary_length.assign(nb, 0.0);
    for (std::size_t k = 0; k < nb; ++k)
      {
        const unsigned int a = boundary_nodes[k], b = boundary_nodes[(k + 1) % nb];
        const double       l = std::hypot(reference_x[b] - reference_x[a], reference_y[b] - reference_y[a]);
        boundary_tributary_length[k] += 0.5 * l;
        boundary_tributary_length[(k + 1) % nb] += 0.5 * l;
      }
  }

  void SoftBodyTemplate::expand(const double *x, const double *y, double *xe, double *ye) const
  {
    const std::size_t n = n_nodes();
    std::copy(x, x + n, xe);
    std::copy(y, y + n, ye);
    for (std::size_t h = 0; h < n_hanging_nodes(); ++h)
      {
        double hx = 0, hy = 0;
        for (unsigned int j = hanging_start[h]; j < hanging_start[h + 1]; ++j)
          hx += hanging_weight[j] * x[hanging_master[j]], hy += hanging_weight[j] * y[hanging_master[j]];
        xe[n + h] = hx, ye[n + h] = hy;
      }
  }

  void SoftBodyTemplate::condense(const double *fxe, const double *fye, double *fx, double *fy) const
  {
    const std::size_t n = n_nodes();
    std::copy(fxe, fxe + n, fx);
    std::copy(fye, fye + n, fy);
    for (std::size_t h = 0; h < n_hanging_nodes(); ++h)
      for (unsigned int j = hanging_start[h]; j < hanging_start[h + 1]; ++j)
        fx[hanging_master[j]] += hanging_weight[j] * fxe[n + h], fy[hanging_master[j]] += hanging_weight[j] * fye[n + h];
  }
} // namespace softpack
