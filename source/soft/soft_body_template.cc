#include <softpack/soft/soft_body_template.h>

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/base/tensor.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace softpack
{
  using namespace dealii;

  SoftBodyTemplate::SoftBodyTemplate(const unsigned int refinements, const unsigned int degree)
  {
    Triangulation<2> tria;
    GridGenerator::hyper_ball(tria, Point<2>(), 1.0);
    tria.refine_global(refinements);

    const FE_Q<2>     fe(degree);
    const MappingQ<2> mapping(degree);
    DoFHandler<2>     dofs(tria);
    dofs.distribute_dofs(fe);
    n_cells_ = tria.n_active_cells();
    n_shape  = fe.n_dofs_per_cell();

    std::vector<Point<2>> support(dofs.n_dofs());
    DoFTools::map_dofs_to_support_points(mapping, dofs, support);
    reference_x.resize(support.size());
    reference_y.resize(support.size());
    for (std::size_t k = 0; k < support.size(); ++k)
      {
        reference_x[k] = support[k][0];
        reference_y[k] = support[k][1];
      }

    cell_nodes.resize(n_cells_ * n_shape);
    lumped_mass.assign(n_nodes(), 0.0);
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
            cell_nodes[c * n_shape + a] = local[a];
          for (unsigned int p = 0; p < q.size(); ++p)
            {
              const std::size_t cq = c * q.size() + p;
              rule.weight[cq]      = fe_values.JxW(p);
              for (unsigned int a = 0; a < n_shape; ++a)
                {
                  rule.grad_x[cq * n_shape + a] = fe_values.shape_grad(a, p)[0];
                  rule.grad_y[cq * n_shape + a] = fe_values.shape_grad(a, p)[1];
                  if (lump)
                    lumped_mass[local[a]] += fe_values.shape_value(a, p) * fe_values.JxW(p);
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

    // Boundary faces with their quadrature data.
    {
      const QGauss<1>   q_face(degree + 2);
      FEFaceValues<2>   face_values(mapping, fe, q_face,
                                    update_values | update_gradients | update_JxW_values | update_normal_vectors);
      auto &bf          = boundary_faces;
      bf.n_points       = q_face.size();
      bf.nodes_per_face = fe.n_dofs_per_face();
      boundary_node_length.assign(n_nodes(), 0.0);
      std::vector<types::global_dof_index> local(n_shape);
      for (const auto &cell : dofs.active_cell_iterators())
        for (const unsigned int face : cell->face_indices())
          if (cell->face(face)->at_boundary())
            {
              face_values.reinit(cell, face);
              cell->get_dof_indices(local);
              for (unsigned int a = 0; a < bf.nodes_per_face; ++a)
                bf.nodes.push_back(local[fe.face_to_cell_index(a, face)]);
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
                      boundary_node_length[local[i]] += face_values.shape_value(i, q) * face_values.JxW(q);
                    }
                }
              ++bf.n_faces;
            }
    }

    // Boundary nodes, anticlockwise, and their tributary lengths.
    const IndexSet on_boundary = DoFTools::extract_boundary_dofs(dofs);
    for (const auto k : on_boundary)
      boundary_nodes.push_back(k);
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
} // namespace softpack
