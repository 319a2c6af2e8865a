#pragma once

#include <array>
#include <cstddef>
#include <vector>

namespace softpack
{
  /**
   * @brief The reference discretisation of a unit disc, shared by every soft body of one
   * resolution: a deal.II mesh of the disc (`GridGenerator::hyper_ball`, curved boundary), FE_Q
   * elements of the chosen degree, and what the force kernel needs per element and quadrature
   * point, computed once with `FEValues`: shape-function gradients and weights for two rules.
   *
   * A body of radius R reuses the data scaled: gradients by 1/R, weights by R², masses by ρR².
   * Per body only the nodal state is stored. Nodes are the FE support points (one per scalar dof).
   *
   * Locking at ν → 0.5 is avoided by selective reduced integration: the volumetric part of the
   * energy (λ/2 (ln J)²) is integrated with the reduced rule (degree points per direction), the
   * rest with the full rule (degree + 1).
   */
  class SoftBodyTemplate
  {
  public:
    SoftBodyTemplate(unsigned int refinements, unsigned int degree);

    std::size_t n_nodes() const { return reference_x.size(); }
    std::size_t n_cells() const { return n_cells_; }
    unsigned int nodes_per_cell() const { return n_shape; }

    /** Node positions on the unit disc. */
    std::vector<double> reference_x, reference_y;

    /** Lumped (row-sum) mass of each node for unit radius and density; sums to π. */
    std::vector<double> lumped_mass;

    /** Boundary nodes in anticlockwise order; segment k joins boundary node k and k+1 (mod n). */
    std::vector<unsigned int> boundary_nodes;
    /** Half the length of the two boundary segments next to each boundary node (unit radius). */
    std::vector<double> boundary_tributary_length;

    /** cell_nodes[c * nodes_per_cell() + a]: node of shape function a on cell c. */
    std::vector<unsigned int> cell_nodes;

    /** One quadrature rule on every cell: weights and reference gradients of the shape functions. */
    struct Rule
    {
      unsigned int        n_points = 0;
      std::vector<double> weight;                // [c * n_points + q]
      std::vector<double> grad_x, grad_y;        // [(c * n_points + q) * nodes_per_cell + a]
    };
    Rule full, reduced;

    /**
     * The boundary faces, for contact integrated along the boundary (not at nodes only: between
     * its nodes a curved face can cross a wall, and does at a corner). Per face and quadrature
     * point: the values of the face's shape functions, their derivatives along the reference
     * boundary (anticlockwise) and the reference weight (unit radius).
     */
    struct BoundaryFaces
    {
      unsigned int n_faces = 0, n_points = 0, nodes_per_face = 0;
      std::vector<unsigned int> nodes;      // [f * nodes_per_face + a]
      std::vector<double>       value;      // [(f * n_points + q) * nodes_per_face + a]
      std::vector<double>       derivative; // d/ds, same layout
      std::vector<double>       weight;     // [f * n_points + q]
    };
    BoundaryFaces boundary_faces;

    /** ∫ N_a ds over the boundary for each node (unit radius): its share of a contact line. */
    std::vector<double> boundary_node_length;

    /** Smallest distance between two nodes of a cell (unit radius), for the time-step estimate. */
    double min_node_distance = 0;

  private:
    std::size_t  n_cells_ = 0;
    unsigned int n_shape  = 0;
  };
} // namespace softpack
