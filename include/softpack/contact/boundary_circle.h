#pragma once

#include <softpack/soft/soft_body_template.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace softpack
{
  /** Closest point of segment [a, b] to p: parameter s in [0, 1] and squared distance. */
  inline void closest_on_segment(const double px, const double py, const double ax, const double ay, const double bx,
                                 const double by, double &s, double &d2)
  {
    const double ex = bx - ax, ey = by - ay, l2 = ex * ex + ey * ey;
    s = l2 > 0 ? std::clamp(((px - ax) * ex + (py - ay) * ey) / l2, 0.0, 1.0) : 0.0;
    const double qx = ax + s * ex - px, qy = ay + s * ey - py;
    d2 = qx * qx + qy * qy;
  }

  /**
   * @brief The discrete soft–disc contact geometry, shared by the explicit (MixtureSolver) and the
   * implicit (QuasiStaticSolver) solvers so that both see the same contact: the points of a soft
   * body's boundary polygon inside a circle.
   *
   * Each boundary segment [x_a, x_c] (consecutive `boundary_nodes`, anticlockwise) whose closest
   * point lies within the circle is sampled with a composite midpoint rule of m points,
   * p = w0 x_a + w1 x_c with w1 = (q + ½)/m, w0 = 1 − w1; a point at distance d < r from the centre
   * has the overlap g = r − d and the normal n = (p − c)/d (from the centre out). The penalty per
   * point is k_line ℓ_ref/m, ℓ_ref the segment's reference length (times the body radius), so that
   * a node's share of a flat contact is k_line times its tributary length, as at the walls.
   */
  namespace boundary_circle
  {
    /** Points per boundary segment of the midpoint rule (doc/theory.md, "Soft contacts"). */
    constexpr unsigned int default_points_per_segment = 8;

    struct Point
    {
      std::size_t  a, c;          // the segment's nodes (indices into x, y)
      std::size_t  segment;       // k: the segment from boundary node k to k + 1 (mod n)
      unsigned int q;             // the point's index along the segment, 0..m−1
      double       w0, w1;        // its weights on a and c
      double       x, y;          // its position
      double       nx, ny;        // unit normal from the centre to the point
      double       distance;      // d = |p − c| (> 0)
      double       overlap;       // g = r − d (> 0)
      double       segment_length; // ℓ_ref
    };

    /**
     * Calls @p visit(const Point &) for every point of the boundary of the body whose nodes start
     * at @p first_node in @p x, @p y (template @p tpl, reference radius @p body_radius) that lies
     * strictly inside the circle (cx, cy, r), segment by segment in boundary order.
     */
    template <class Visitor>
    inline void for_each_point_inside(const SoftBodyTemplate &tpl, const double body_radius,
                                      const std::vector<double> &x, const std::vector<double> &y,
                                      const std::size_t first_node, const double cx, const double cy, const double r,
                                      const unsigned int m, Visitor &&visit)
    {
      const std::size_t nb = tpl.boundary_nodes.size();
      Point             p;
      for (std::size_t kb = 0; kb < nb; ++kb)
        {
          const unsigned int ta = tpl.boundary_nodes[kb], tc = tpl.boundary_nodes[(kb + 1) % nb];
          const std::size_t  ka = first_node + ta, kc = first_node + tc;
          // Cheap rejection first: every point of a segment of length L lies within L/2 of an
          // end, so none is within r of the centre if min(d_a, d_c) ≥ r + L/2, which holds when
          // min(d_a², d_c²) ≥ 1.5 r² + 0.75 L² (as r L ≤ (r² + L²)/2): no root, no division.
          const double ax = x[ka] - cx, ay = y[ka] - cy, bx = x[kc] - cx, by = y[kc] - cy;
          const double lx = bx - ax, ly = by - ay;
          if (std::min(ax * ax + ay * ay, bx * bx + by * by) >= 1.5 * r * r + 0.75 * (lx * lx + ly * ly))
            continue;
          double t, d2;
          closest_on_segment(cx, cy, x[ka], y[ka], x[kc], y[kc], t, d2);
          if (d2 >= r * r)
            continue;
          p.a = ka, p.c = kc, p.segment = kb;
          p.segment_length = body_radius * std::hypot(tpl.reference_x[tc] - tpl.reference_x[ta],
                                                      tpl.reference_y[tc] - tpl.reference_y[ta]);
          for (unsigned int q = 0; q < m; ++q)
            {
              const double xi = (q + 0.5) / m, w0 = 1 - xi, w1 = xi;
              const double px = w0 * x[ka] + w1 * x[kc], py = w0 * y[ka] + w1 * y[kc];
              const double dx = px - cx, dy = py - cy, e2 = dx * dx + dy * dy;
              if (e2 >= r * r)
                continue;
              const double d = std::sqrt(e2);
              p.q = q, p.w0 = w0, p.w1 = w1, p.x = px, p.y = py;
              p.nx = dx / d, p.ny = dy / d, p.distance = d, p.overlap = r - d;
              visit(static_cast<const Point &>(p));
            }
        }
    }
  } // namespace boundary_circle
} // namespace softpack
