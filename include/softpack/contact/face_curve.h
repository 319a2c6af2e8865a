#pragma once

#include <softpack/soft/soft_body_template.h>

#include <array>
#include <utility>
#include <vector>

namespace softpack
{
  /**
   * @brief A boundary face of a soft body as a curve at any point, not only at its Gauss points:
   * x(ξ) = Σ_a L_a(ξ) x_a, ξ ∈ [0, 1], with L_a the 1-D Lagrange basis on the face's support
   * points (FE_Q's Gauss–Lobatto points, the face's nodes in deal.II's order: the two vertices,
   * then the interior ones), and the closest point of the curve to a given point. For soft–soft
   * contacts along the faces (doc/theory.md, "Soft against soft along the faces"): a Gauss point
   * of one body against the other body's curved faces.
   *
   * Built from the template's contact_faces and checked against them: the basis must reproduce
   * their shape values at the Gauss points (else std::logic_error), and each face's direction
   * (ξ anticlockwise or not) is read from their derivatives along the boundary.
   */
  class FaceCurve
  {
  public:
    explicit FaceCurve(const SoftBodyTemplate::BoundaryFaces &faces);

    unsigned int nodes_per_face() const { return m; }

    /** Values, first and second ξ-derivatives of the face's shape functions at @p xi. */
    void shape(double xi, double *value, double *d1, double *d2) const;

    /** +1 where face @p f's ξ runs anticlockwise along the boundary, −1 where it runs clockwise. */
    double orientation(const unsigned int f) const { return direction[f]; }

    /**
     * The face that shares end @p end (0: ξ = 0, 1: ξ = 1) of face @p f, and which of its ends
     * that is: at a vertex the boundary's inside is behind both faces' normals.
     */
    std::pair<unsigned int, unsigned int> neighbour(const unsigned int f, const unsigned int end) const
    {
      return next[2 * f + end];
    }

    /** dx/dξ of face @p f at its end @p end (0 or 1), the face's nodes at (@p x, @p y)[@p nodes[a]]. */
    std::array<double, 2> end_tangent(const double *x, const double *y, const unsigned int *nodes, unsigned int end) const;

    /**
     * A bound on the distance of the face's curve from its chord x_0 x_1: the curve less the chord
     * is Σ_a L_a(ξ) (x_a − chord(ξ_a)); for Q2 that is N_2(ξ) (x_2 − (x_0 + x_1)/2) with
     * 0 ≤ N_2 ≤ 1, else at most 2 max_a |x_a − chord(ξ_a)| (2 bounds the Lebesgue constant of
     * the Gauss–Lobatto points up to degree 4). So |p − curve| ≥ |p − chord| − bulge.
     */
    double bulge(const double *x, const double *y, const unsigned int *nodes) const;

    struct Closest
    {
      double xi;        // the curve's parameter there
      double x, y;      // the point
      double tx, ty;    // dx/dξ there
      double distance2; // squared distance to the given point
    };

    /**
     * The point of the curve through the nodes (@p x[@p nodes[a]], @p y[@p nodes[a]]) closest to
     * (@p px, @p py): Newton on |x(ξ) − p|² from the chord's foot, ξ kept in [0, 1] (an end
     * when the foot is beyond it). Fixed work per call (3 steps): the same bits on any thread.
     */
    Closest closest(const double *x, const double *y, const unsigned int *nodes, double px, double py) const;

  private:
    /** closest() for Q2 faces, on the face's polynomial coefficients. */
    Closest closest_q2(const double *x, const double *y, const unsigned int *nodes, double px, double py) const;

    unsigned int        m = 0;
    std::vector<double> support;   // ξ of each face node
    std::vector<double> inverse_gap; // [a m + b]: 1/(ξ_a − ξ_b)
    std::vector<double> direction; // per face
    std::vector<std::pair<unsigned int, unsigned int>> next; // [2 f + end]: (face, its end) at that vertex
    std::vector<double> d_end;     // [end * m + a]: dL_a/dξ at ξ = end
  };
} // namespace softpack
