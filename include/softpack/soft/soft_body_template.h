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
   *
   * With @p boundary_refinements > 0 the cells on the boundary are cut along the boundary that
   * many more times (anisotropic refinement: each cut doubles the boundary faces and leaves the
   * interior as it is), so contacts meet a finely resolved boundary on a coarse interior. Where
   * a cut cell meets an uncut one, the extra nodes on their shared face hang: their positions are
   * the interpolation of the coarse face's nodes (deal.II's hanging-node constraints). The
   * bodies store the free nodes only; a kernel that walks the cells expands a body's positions
   * to every node of its cells (expand()) and condenses the forces on the hanging nodes back to
   * the free ones they follow (condense(): the transpose of the interpolation).
   */
  class SoftBodyTemplate
  {
  public:
    /**
     * @p contact_face_points > 0 also fills contact_faces: the boundary faces with that many Gauss
     * points each, for contacts integrated along the faces (Soft bodies/Contact quadrature points).
     */
    SoftBodyTemplate(unsigned int refinements, unsigned int degree, unsigned int boundary_refinements = 0,
                     unsigned int contact_face_points = 0);

    /** The free nodes: the state of a body. */
    std::size_t n_nodes() const { return reference_x.size(); }
    /** The free nodes and, after them, the hanging ones: the nodes cell_nodes refers to. */
    std::size_t n_expanded_nodes() const { return n_nodes() + n_hanging_nodes(); }
    std::size_t n_hanging_nodes() const { return hanging_start.size() - 1; }
    bool        has_hanging_nodes() const { return n_hanging_nodes() > 0; }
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

    /**
     * Hanging node h (node n_nodes() + h of the expanded numbering) is the sum of
     * hanging_weight[j] × free node hanging_master[j] over j in [hanging_start[h], hanging_start[h + 1]).
     */
    std::vector<unsigned int> hanging_start{0}, hanging_master;
    std::vector<double>       hanging_weight;

    /**
     * Calls @p f(free node, weight) for each free node that node @p k of the expanded numbering
     * follows: itself with weight 1, or a hanging node's masters with their weights.
     */
    template <typename F>
    void for_each_master(const unsigned int k, F &&f) const
    {
      if (k < n_nodes())
        return f(k, 1.0);
      const unsigned int h = k - n_nodes();
      for (unsigned int j = hanging_start[h]; j < hanging_start[h + 1]; ++j)
        f(hanging_master[j], hanging_weight[j]);
    }

    /** Writes the n_expanded_nodes() positions of a body from its n_nodes() free ones. */
    void expand(const double *x, const double *y, double *x_expanded, double *y_expanded) const;
    /** Writes the forces on a body's free nodes from those on its expanded nodes (overwrites). */
    void condense(const double *fx_expanded, const double *fy_expanded, double *fx, double *fy) const;

    /** cell_nodes[c * nodes_per_cell() + a]: node (expanded numbering) of shape function a on cell c. */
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
      // max over the points of Σ_{a>0} |N_a|: every point p = Σ N_a x_a of a face lies within
      // reach · max_a |x_a − x_0| of its node 0 (since Σ N_a = 1), whatever the face's shape.
      double reach = 0;
    };
    BoundaryFaces boundary_faces;
    /** The same faces with the contact rule (empty unless the constructor was given its points). */
    BoundaryFaces contact_faces;

    /** ∫ N_a ds over the boundary for each node (unit radius): its share of a contact line. */
    std::vector<double> boundary_node_length;

    /** Smallest distance between two nodes of a cell (unit radius), for the time-step estimate. */
    double min_node_distance = 0;

  private:
    std::size_t  n_cells_ = 0;
    unsigned int n_shape  = 0;
  };
} // namespace softpack
